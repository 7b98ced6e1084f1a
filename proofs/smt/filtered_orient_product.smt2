; expect: unsat
; Lemma (filtered kernel, docs/filtered_kernel.md §3, issue #14): product with input error.
;   For exact reals D1, D2 and images d1, d2 with |D1 − d1| ≤ e1, |D2 − d2| ≤ e2:
;     |D1·D2 − d1·d2| ≤ |d1|·e2 + |d2|·e1 + e1·e2.
; Supports: src/core/filtered_kernel.cpp sign_of (the |d|·e + |d|·e + e·e terms of the bound).
; Encoding: the negation; unsat means the lemma holds for all reals.
(set-logic QF_NRA)
(declare-const D1 Real) (declare-const D2 Real)
(declare-const d1 Real) (declare-const d2 Real)
(declare-const e1 Real) (declare-const e2 Real)
(define-fun absr ((x Real)) Real (ite (>= x 0) x (- x)))
(assert (>= e1 0))
(assert (>= e2 0))
(assert (<= (absr (- D1 d1)) e1))
(assert (<= (absr (- D2 d2)) e2))
(assert (> (absr (- (* D1 D2) (* d1 d2)))
           (+ (* (absr d1) e2) (* (absr d2) e1) (* e1 e2))))
(check-sat)
