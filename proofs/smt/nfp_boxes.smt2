; expect: unsat
; Lemma (NFP of axis-aligned boxes, symbolic sizes), §1.2 of docs/math.md.
;   A = [ax, ax+w] x [ay, ay+h] (fixed), B = [0, u] x [0, v] (moving, reference point at its
;   lower-left corner), w, h, u, v > 0 symbolic. For every translation t:
;   (1) int A ∩ int(B+t) ≠ ∅  ⇔  ax−u < tx < ax+w ∧ ay−v < ty < ay+h   (the OPEN box)
;   (2) t ∈ A ⊕ (−B) = {a − b : a ∈ A, b ∈ B}  ⇔  ax−u ≤ tx ≤ ax+w ∧ ay−v ≤ ty ≤ ay+h (the CLOSED box)
;   so int NFP is the open box and "touching" (t on the boundary of the closed box) is not overlap.
;   Interiors of boxes are open boxes (strict inequalities): touching is NOT overlap.
; Supports: packoracle::nfp (the overlap locus is int(A ⊕ −B)), and its independent check
;   packoracle::interiors_overlap (include/packoracle/predicates.hpp).
; Encoding: the negation of (1) ∧ (2); unsat means the lemma holds for all real parameters.
(set-logic LRA)
(declare-const ax Real) (declare-const ay Real)
(declare-const w Real) (declare-const h Real) (declare-const u Real) (declare-const v Real)
(declare-const tx Real) (declare-const ty Real)
(assert (and (> w 0) (> h 0) (> u 0) (> v 0)))
; p strictly inside A and strictly inside B + t
(define-fun overlap () Bool
  (exists ((px Real) (py Real))
    (and (< ax px) (< px (+ ax w)) (< ay py) (< py (+ ay h))
         (< tx px) (< px (+ tx u)) (< ty py) (< py (+ ty v)))))
(define-fun open_box () Bool
  (and (< (- ax u) tx) (< tx (+ ax w)) (< (- ay v) ty) (< ty (+ ay h))))
; t = a − b with a ∈ A, b ∈ B (closed sets)
(define-fun in_minkowski () Bool
  (exists ((px Real) (py Real) (qx Real) (qy Real))
    (and (<= ax px) (<= px (+ ax w)) (<= ay py) (<= py (+ ay h))
         (<= 0 qx) (<= qx u) (<= 0 qy) (<= qy v)
         (= tx (- px qx)) (= ty (- py qy)))))
(define-fun closed_box () Bool
  (and (<= (- ax u) tx) (<= tx (+ ax w)) (<= (- ay v) ty) (<= ty (+ ay h))))
(assert (or (not (= overlap open_box)) (not (= in_minkowski closed_box))))
(check-sat)
