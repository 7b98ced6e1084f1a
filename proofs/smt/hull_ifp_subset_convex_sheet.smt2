; expect: unsat
; cvc5-options: --nl-rlv=always
; Lemma (hull-vertex IFP ⊆ IFP on a convex sheet), §1.3 of docs/math.md.
;   S = {p : n_j·p ≤ c_j, j = 1..4} with n = (2,-3), (1,4), (-5,1), (-1,-2): a convex sheet in
;   half-plane form (fixed rational normals, symbolic offsets). B: an ARBITRARY item (non-convex,
;   holes allowed) whose convex hull has the symbolic vertices h1, h2, h3; every point q of B is a
;   convex combination Σ λ_i h_i (λ_i ≥ 0, Σ λ_i = 1). If every hull vertex h_i + t lies in S
;   (t is in the "hull-vertex IFP" fast packers compute), then q + t ∈ S for every q ∈ B (t is in
;   the true IFP {t : B + t ⊆ S}).
;   Proof structure: q + t ∉ S means q + t violates some half-plane j; each block (between (reset)s)
;   refutes "all h_i + t satisfy half-plane j, q + t violates it" for one j (4 check-sats, all must
;   be unsat). The converse inclusion, and the inclusion itself on a concave sheet, are false:
;   see hull_ifp_concave_counterexample.smt2.
; Supports: packoracle::ifp with --hull (the approximation that is diffed against the exact IFP)
;   and packoracle::feasible_set.
; Encoding: the negation is existential; the products λ_i·h_i make it quantifier-free NON-linear
;   real arithmetic (QF_NRA: z3 nlsat, cvc5 incremental linearization). Fixed normals and a
;   triangular hull keep cvc5 1.0.3 (built without libpoly) within a few seconds per block; with
;   one symbolic half-plane (symbolic normal, 4 hull vertices) z3 still proves it, cvc5 does not.
; ---- block 1: half-plane (2) x + ((- 3)) y <= c1
(set-logic QF_NRA)
(declare-const tx Real) (declare-const ty Real)
(declare-const h1x Real) (declare-const h1y Real) (declare-const h2x Real) (declare-const h2y Real)
(declare-const h3x Real) (declare-const h3y Real)
(declare-const c1 Real) (declare-const c2 Real) (declare-const c3 Real) (declare-const c4 Real)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real)
(assert (and (>= l1 0) (>= l2 0) (>= l3 0) (= (+ l1 l2 l3) 1)))
; q, a point of B
(define-fun qx () Real (+ (* l1 h1x) (* l2 h2x) (* l3 h3x)))
(define-fun qy () Real (+ (* l1 h1y) (* l2 h2y) (* l3 h3y)))
(define-fun f ((x Real) (y Real)) Real (+ (* 2 x) (* (- 3) y)))
(assert (<= (f (+ h1x tx) (+ h1y ty)) c1))
(assert (<= (f (+ h2x tx) (+ h2y ty)) c1))
(assert (<= (f (+ h3x tx) (+ h3y ty)) c1))
(assert (> (f (+ qx tx) (+ qy ty)) c1))
(check-sat)
(reset)
; ---- block 2: half-plane (1) x + (4) y <= c2
(set-logic QF_NRA)
(declare-const tx Real) (declare-const ty Real)
(declare-const h1x Real) (declare-const h1y Real) (declare-const h2x Real) (declare-const h2y Real)
(declare-const h3x Real) (declare-const h3y Real)
(declare-const c1 Real) (declare-const c2 Real) (declare-const c3 Real) (declare-const c4 Real)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real)
(assert (and (>= l1 0) (>= l2 0) (>= l3 0) (= (+ l1 l2 l3) 1)))
; q, a point of B
(define-fun qx () Real (+ (* l1 h1x) (* l2 h2x) (* l3 h3x)))
(define-fun qy () Real (+ (* l1 h1y) (* l2 h2y) (* l3 h3y)))
(define-fun f ((x Real) (y Real)) Real (+ (* 1 x) (* 4 y)))
(assert (<= (f (+ h1x tx) (+ h1y ty)) c2))
(assert (<= (f (+ h2x tx) (+ h2y ty)) c2))
(assert (<= (f (+ h3x tx) (+ h3y ty)) c2))
(assert (> (f (+ qx tx) (+ qy ty)) c2))
(check-sat)
(reset)
; ---- block 3: half-plane ((- 5)) x + (1) y <= c3
(set-logic QF_NRA)
(declare-const tx Real) (declare-const ty Real)
(declare-const h1x Real) (declare-const h1y Real) (declare-const h2x Real) (declare-const h2y Real)
(declare-const h3x Real) (declare-const h3y Real)
(declare-const c1 Real) (declare-const c2 Real) (declare-const c3 Real) (declare-const c4 Real)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real)
(assert (and (>= l1 0) (>= l2 0) (>= l3 0) (= (+ l1 l2 l3) 1)))
; q, a point of B
(define-fun qx () Real (+ (* l1 h1x) (* l2 h2x) (* l3 h3x)))
(define-fun qy () Real (+ (* l1 h1y) (* l2 h2y) (* l3 h3y)))
(define-fun f ((x Real) (y Real)) Real (+ (* (- 5) x) (* 1 y)))
(assert (<= (f (+ h1x tx) (+ h1y ty)) c3))
(assert (<= (f (+ h2x tx) (+ h2y ty)) c3))
(assert (<= (f (+ h3x tx) (+ h3y ty)) c3))
(assert (> (f (+ qx tx) (+ qy ty)) c3))
(check-sat)
(reset)
; ---- block 4: half-plane ((- 1)) x + ((- 2)) y <= c4
(set-logic QF_NRA)
(declare-const tx Real) (declare-const ty Real)
(declare-const h1x Real) (declare-const h1y Real) (declare-const h2x Real) (declare-const h2y Real)
(declare-const h3x Real) (declare-const h3y Real)
(declare-const c1 Real) (declare-const c2 Real) (declare-const c3 Real) (declare-const c4 Real)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real)
(assert (and (>= l1 0) (>= l2 0) (>= l3 0) (= (+ l1 l2 l3) 1)))
; q, a point of B
(define-fun qx () Real (+ (* l1 h1x) (* l2 h2x) (* l3 h3x)))
(define-fun qy () Real (+ (* l1 h1y) (* l2 h2y) (* l3 h3y)))
(define-fun f ((x Real) (y Real)) Real (+ (* (- 1) x) (* (- 2) y)))
(assert (<= (f (+ h1x tx) (+ h1y ty)) c4))
(assert (<= (f (+ h2x tx) (+ h2y ty)) c4))
(assert (<= (f (+ h3x tx) (+ h3y ty)) c4))
(assert (> (f (+ qx tx) (+ qy ty)) c4))
(check-sat)
