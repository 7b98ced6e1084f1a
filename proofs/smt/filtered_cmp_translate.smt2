; expect: unsat
; cvc5-options: --incremental
; Lemma (filtered kernel, docs/filtered_kernel.md §3, §5, issue #14): comparison and translation
; with input error. Exact a, b with images x_a, x_b, |a − x_a| ≤ e_a, |b − x_b| ≤ e_b:
;  (1) d = fl(x_a − x_b), |(x_a − x_b) − d| ≤ u·|d|, B ≥ e_a + e_b + u·|d|: d > B ⇒ a > b, d < −B ⇒ a < b;
;  (2) s = fl(x_a + x_b), |(x_a + x_b) − s| ≤ u·|s|: |(a + b) − s| ≤ e_a + e_b + u·|s|
;      (the bound fk::translate stores for a translated image);
;  (3) m = fl(fl(x_a + x_b)/2) with the halving exact: |(a + b)/2 − m| ≤ (e_a + e_b)/2 + u·|m|
;      (fk::midpoint).
(set-logic QF_LRA)
(declare-const a Real) (declare-const b Real) (declare-const xa Real) (declare-const xb Real)
(declare-const ea Real) (declare-const eb Real) (declare-const d Real) (declare-const B Real)
(declare-const s Real) (declare-const m Real)
(define-fun u () Real (/ 1.0 9007199254740992.0))
(define-fun absr ((x Real)) Real (ite (>= x 0) x (- x)))
(assert (and (>= ea 0) (>= eb 0)))
(assert (<= (absr (- a xa)) ea))
(assert (<= (absr (- b xb)) eb))
(push 1)
(assert (<= (absr (- (- xa xb) d)) (* u (absr d))))
(assert (>= B (+ ea eb (* u (absr d)))))
(assert (or (and (> d B) (<= a b)) (and (< d (- B)) (>= a b))))
(check-sat)
(pop 1)
(push 1)
(assert (<= (absr (- (+ xa xb) s)) (* u (absr s))))
(assert (> (absr (- (+ a b) s)) (+ ea eb (* u (absr s)))))
(check-sat)
(pop 1)
(push 1)
(assert (<= (absr (- (+ xa xb) s)) (* u (absr s))))
(assert (= m (/ s 2)))
(assert (> (absr (- (/ (+ a b) 2) m)) (+ (/ (+ ea eb) 2) (* u (absr m)))))
(check-sat)
(pop 1)
