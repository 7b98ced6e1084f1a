; expect: unsat
; Lemma (translation invariance of overlap), §1.2 of docs/math.md.
;   For ARBITRARY point sets A, B ⊆ R² (uninterpreted predicates: no convexity, holes or
;   polygonality assumed) and translations s, u:
;       int(A + s) ∩ int(B + u) ≠ ∅   ⇔   int A ∩ int(B + (u − s)) ≠ ∅,
;   "int" the topological interior (∃ε-box). So overlap depends only on the relative translation
;   u − s: the NFP of a pair is computed once with A at the origin and translated with A
;   (NFP(A + s, B) = NFP(A, B) + s), and a placed layout may be checked in any common frame.
;   Two blocks (separated by (reset); both must be unsat):
;   block 1: int(A + s) = int(A) + s for an arbitrary set A;
;   block 2: for arbitrary sets I, J: (I + s) ∩ (J + u) ≠ ∅ ⇔ I ∩ (J + (u − s)) ≠ ∅;
;   applied to I = int A, J = int B (with block 1 for B too) they give the lemma.
; Supports: packoracle::nfp and packoracle::feasible_set (obstacles at their final positions are
;   handled by translating the NFP), packoracle::interiors_overlap.
; Encoding: negations; quantifiers + uninterpreted predicates + LRA (UFLRA). In block 2 the
;   translated points are named by equalities so that quantifier instantiation needs no
;   arithmetic inversion (cvc5 1.0.3 answers unknown otherwise).
(set-logic UFLRA)
(declare-fun inA (Real Real) Bool)
(declare-const sx Real) (declare-const sy Real) (declare-const px Real) (declare-const py Real)
; q ∈ int(A + o) ⇔ ∃ε>0 ∀d (|dx|,|dy| < ε ⇒ q + d − o ∈ A)
(define-fun intT ((x Real) (y Real) (ox Real) (oy Real)) Bool
  (exists ((e Real)) (and (> e 0)
    (forall ((dx Real) (dy Real))
      (=> (and (< (- e) dx) (< dx e) (< (- e) dy) (< dy e)) (inA (- (+ x dx) ox) (- (+ y dy) oy)))))))
(assert (not (= (intT px py sx sy) (intT (- px sx) (- py sy) 0 0))))
(check-sat)
(reset)
(set-logic UFLRA)
(declare-fun I (Real Real) Bool)
(declare-fun J (Real Real) Bool)
(declare-const sx Real) (declare-const sy Real) (declare-const ux Real) (declare-const uy Real)
; (I + o) ∩ (J + v) ≠ ∅
(define-fun meet ((ox Real) (oy Real) (vx Real) (vy Real)) Bool
  (exists ((x Real) (y Real) (ax Real) (ay Real) (bx Real) (by Real))
    (and (= (+ ax ox) x) (= (+ ay oy) y) (= (+ bx vx) x) (= (+ by vy) y) (I ax ay) (J bx by))))
(assert (not (= (meet sx sy ux uy) (meet 0 0 (- ux sx) (- uy sy)))))
(check-sat)
