; expect: unsat
; cvc5-options: --incremental
; Lemma (filtered kernel, docs/filtered_kernel.md §3–4, issue #14): the sign step of orient / cross
; / dot, linearised. Exact products P1, P2 and their computed values p1, p2 with
;   |P1 − p1| ≤ A1 + u·|p1| + h,  |P2 − p2| ≤ A2 + u·|p2| + h   (input error A_i by the product
;   lemma, rounding of the product ≤ u·|fl| for round to nearest, h per underflow),
; computed r = fl(p1 ∓ p2) with |(p1 ∓ p2) − r| ≤ u·|r|, and the bound
;   B ≥ A1 + A2 + u·(|p1| + |p2| + |r|) + 2h :
;   r > B ⇒ P1 ∓ P2 > 0   and   r < −B ⇒ P1 ∓ P2 < 0.
; The two check-sats are the negations for "−" (orient, cross) and "+" (dot). u = 2^-53 here, but
; the lemma holds for any u ≥ 0; the absolute values are case splits, so this is linear (QF_LRA).
(set-logic QF_LRA)
(declare-const P1 Real) (declare-const P2 Real) (declare-const p1 Real) (declare-const p2 Real)
(declare-const A1 Real) (declare-const A2 Real) (declare-const h Real)
(declare-const r Real) (declare-const B Real)
(define-fun u () Real (/ 1.0 9007199254740992.0))
(define-fun absr ((x Real)) Real (ite (>= x 0) x (- x)))
(assert (and (>= A1 0) (>= A2 0) (>= h 0)))
(assert (<= (absr (- P1 p1)) (+ A1 (* u (absr p1)) h)))
(assert (<= (absr (- P2 p2)) (+ A2 (* u (absr p2)) h)))
(assert (>= B (+ A1 A2 (* u (+ (absr p1) (absr p2) (absr r))) (* 2 h))))
(push 1)
(assert (<= (absr (- (- p1 p2) r)) (* u (absr r))))
(assert (or (and (> r B) (<= (- P1 P2) 0)) (and (< r (- B)) (>= (- P1 P2) 0))))
(check-sat)
(pop 1)
(push 1)
(assert (<= (absr (- (+ p1 p2) r)) (* u (absr r))))
(assert (or (and (> r B) (<= (+ P1 P2) 0)) (and (< r (- B)) (>= (+ P1 P2) 0))))
(check-sat)
(pop 1)
