; expect: sat
; Counterexample (hull-vertex IFP ⊄ IFP on a concave sheet), §1.3 of docs/math.md.
;   Data: ../shared/data/frahan2d/synthetic_hull_ifp_concave_counterexample.json (a SYNTHETIC case,
;   see that folder's README). Sheet S: the L-shape (0,0),(10,0),(10,4),(4,4),(4,10),(0,10), i.e.
;   the union of the closed boxes [0,10]x[0,4] and [0,4]x[0,10]. Item B ("diag", convex, so its hull
;   vertices are its vertices): (0,0),(6.2,-6.2),(6.4,-6.0),(0.2,0.2), read exactly (6.2 = 31/5).
;   Translation t = (2,8), the one the data file claims: all four hull vertices of B + t,
;   (2,8),(41/5,9/5),(42/5,2),(11/5,41/5), lie in S, so t is in the hull-vertex IFP; yet a point q
;   strictly inside B + t (all barycentric weights > 0) lies OUTSIDE the closed sheet, so t is not
;   in the true IFP {t : B + t ⊆ S}. sat = the counterexample exists; the model shows q.
; Supports: packoracle::ifp --hull (documents that it is an approximation, not a subset, on
;   concave sheets) and the exact packoracle::ifp / packoracle::feasible_set it is diffed against.
; Encoding: QF_LRA (the vertices are concrete, so λ_i · v_i is linear).
(set-option :produce-models true)
(set-logic QF_LRA)
(define-fun tx () Real 2)
(define-fun ty () Real 8)
(define-fun inS ((x Real) (y Real)) Bool      ; the closed L
  (or (and (<= 0 x) (<= x 10) (<= 0 y) (<= y 4))
      (and (<= 0 x) (<= x 4) (<= 0 y) (<= y 10))))
; hull vertices of B + t
(assert (inS (+ 0 tx) (+ 0 ty)))
(assert (inS (+ (/ 31 5) tx) (+ (- (/ 31 5)) ty)))
(assert (inS (+ (/ 32 5) tx) (+ (- 6) ty)))
(assert (inS (+ (/ 1 5) tx) (+ (/ 1 5) ty)))
; q = t + Σ λ_i v_i with all λ_i > 0: a point of int(B + t)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real) (declare-const l4 Real)
(assert (and (> l1 0) (> l2 0) (> l3 0) (> l4 0) (= (+ l1 l2 l3 l4) 1)))
(declare-const qx Real) (declare-const qy Real)
(assert (= qx (+ tx (* l2 (/ 31 5)) (* l3 (/ 32 5)) (* l4 (/ 1 5)))))
(assert (= qy (+ ty (* l2 (- (/ 31 5))) (* l3 (- 6)) (* l4 (/ 1 5)))))
(assert (not (inS qx qy)))
(check-sat)
(get-model)
