; expect: unsat
; Lemma (cracks: for NON-convex pairs int NFP is not the overlap locus), §1.2 of docs/math.md.
;   A = the U-shape [0,3]x[0,2] with the slot (1,2)x(1,2] cut out (the union of the closed boxes
;   [0,1]x[0,2], [2,3]x[0,2], [0,3]x[0,1]), B = [0,1]x[0,1], t = (1,1): B + t fills the slot
;   exactly, touching both walls and the floor. Then
;       t ∈ int(A ⊕ (−B))   and   int A ∩ int(B + t) = ∅,
;   so t lies on a CRACK: inside the topological interior of the Minkowski set, yet a feasible
;   (touching) placement. This is why packoracle::nfp reports int NFP = int(closure) minus cracks
;   rather than the interior of the closure, and why the convexity step
;   (nfp_convex_convexity.smt2) cannot be dropped. "int" is the topological interior (∃ε-box).
; Supports: packoracle::nfp (the "cracks" output) and packoracle::feasible_set (exact-fit
;   placements that regularized Booleans lose).
; Encoding: negation of the conjunction at the concrete t; quantified LRA; unsat = the lemma holds.
(set-logic LRA)
(define-fun inA ((x Real) (y Real)) Bool
  (or (and (<= 0 x) (<= x 1) (<= 0 y) (<= y 2))
      (and (<= 2 x) (<= x 3) (<= 0 y) (<= y 2))
      (and (<= 0 x) (<= x 3) (<= 0 y) (<= y 1))))
(define-fun inB ((x Real) (y Real)) Bool (and (<= 0 x) (<= x 1) (<= 0 y) (<= y 1)))
(define-fun tx () Real 1)
(define-fun ty () Real 1)
(define-fun intA ((x Real) (y Real)) Bool
  (exists ((e Real)) (and (> e 0)
    (forall ((dx Real) (dy Real))
      (=> (and (< (- e) dx) (< dx e) (< (- e) dy) (< dy e)) (inA (+ x dx) (+ y dy)))))))
(define-fun intBt ((x Real) (y Real)) Bool
  (exists ((e Real)) (and (> e 0)
    (forall ((dx Real) (dy Real))
      (=> (and (< (- e) dx) (< dx e) (< (- e) dy) (< dy e)) (inB (- (+ x dx) tx) (- (+ y dy) ty)))))))
(define-fun overlap () Bool (exists ((x Real) (y Real)) (and (intA x y) (intBt x y))))
(define-fun in_nfp ((qx Real) (qy Real)) Bool
  (exists ((rx Real) (ry Real)) (and (inA (+ qx rx) (+ qy ry)) (inB rx ry))))
(define-fun t_in_int_nfp () Bool
  (exists ((e Real)) (and (> e 0)
    (forall ((dx Real) (dy Real))
      (=> (and (< (- e) dx) (< dx e) (< (- e) dy) (< dy e)) (in_nfp (+ tx dx) (+ ty dy)))))))
(assert (not (and t_in_int_nfp (not overlap))))
(check-sat)
