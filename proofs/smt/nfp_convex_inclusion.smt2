; expect: unsat
; cvc5-options: --cegqi-nested-qe
; Lemma (§1.2, step 2 of 3): D ⊆ int(A ⊕ (−B)): a difference of two strictly interior points
;   is a topologically interior point of the Minkowski difference.
; The setting (shared by nfp_convex_*.smt2): A = {p : nA_i·p ≤ a_i, i = 1..4}, B = {p : nB_j·p ≤ b_j,
;   j = 1..3}: a symbolic convex polygon pair in half-plane form. The normals are fixed rationals
;   (so the problem stays LINEAR), the offsets a_i, b_j are symbolic, and A, B are assumed to have
;   non-empty interior. "int" is the TOPOLOGICAL interior (∃ε-box), so touching (boundaries meet,
;   interiors do not) is not overlap and no strictness shortcut is assumed.
; Together the three files give, for every translation t,
;     int A ∩ int(B+t) ≠ ∅  ⇔  t ∈ D  ⇔  t ∈ int(A ⊕ (−B)) = int NFP(A,B),
;   D = {a − b : a, b strictly inside A, B}: the NFP characterization of §1.2 for convex pairs.
;   (For non-convex pairs the last step fails along cracks; see §1.2 and docs/proofs.md.)
; Supports: packoracle::nfp (int NFP is the overlap locus) and packoracle::interiors_overlap.
; cvc5 needs --cegqi-nested-qe (nested quantifier elimination) on these files.
; Encoding: negation of the inclusion; quantified LRA; unsat = the lemma holds.
(set-logic LRA)
(declare-const a1 Real) (declare-const a2 Real) (declare-const a3 Real) (declare-const a4 Real)
(declare-const b1 Real) (declare-const b2 Real) (declare-const b3 Real)
(declare-const tx Real) (declare-const ty Real)
; A: normals (2,1), (-1,3), (-1,-1), (1,-2) positively span the plane, so A is bounded (convex quad
; or, for some offsets, a triangle: the offsets are free).
(define-fun inA ((x Real) (y Real)) Bool
  (and (<= (+ (* 2 x) y) a1) (<= (+ (- x) (* 3 y)) a2) (<= (- (- x) y) a3) (<= (- x (* 2 y)) a4)))
; B: normals (0,-1), (1,1), (-3,1): a convex triangle.
(define-fun inB ((x Real) (y Real)) Bool
  (and (<= (- y) b1) (<= (+ x y) b2) (<= (+ (* (- 3) x) y) b3)))
; hypothesis: non-empty interiors (witness points strictly inside A and B)
(declare-const pax Real) (declare-const pay Real) (declare-const pbx Real) (declare-const pby Real)
(assert (and (< (+ (* 2 pax) pay) a1) (< (+ (- pax) (* 3 pay)) a2) (< (- (- pax) pay) a3) (< (- pax (* 2 pay)) a4)))
(assert (and (< (- pby) b1) (< (+ pbx pby) b2) (< (+ (* (- 3) pbx) pby) b3)))
; the strict systems
(define-fun sA ((x Real) (y Real)) Bool
  (and (< (+ (* 2 x) y) a1) (< (+ (- x) (* 3 y)) a2) (< (- (- x) y) a3) (< (- x (* 2 y)) a4)))
(define-fun sB ((x Real) (y Real)) Bool
  (and (< (- y) b1) (< (+ x y) b2) (< (+ (* (- 3) x) y) b3)))
; D: t = a − b with a strictly inside A and b strictly inside B (r = b)
(define-fun strict_diff () Bool (exists ((rx Real) (ry Real)) (and (sA (+ tx rx) (+ ty ry)) (sB rx ry))))
; q ∈ A ⊕ (−B) ⇔ ∃ b ∈ B: q + b ∈ A ;  t ∈ int(A ⊕ (−B)) topologically
(define-fun in_nfp ((qx Real) (qy Real)) Bool
  (exists ((rx Real) (ry Real)) (and (inA (+ qx rx) (+ qy ry)) (inB rx ry))))
(define-fun t_in_int_nfp () Bool
  (exists ((e Real)) (and (> e 0)
    (forall ((dx Real) (dy Real))
      (=> (and (< (- e) dx) (< dx e) (< (- e) dy) (< dy e)) (in_nfp (+ tx dx) (+ ty dy)))))))
(assert (and strict_diff (not t_in_int_nfp)))
(check-sat)
