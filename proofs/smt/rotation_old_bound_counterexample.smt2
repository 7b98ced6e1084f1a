; expect: sat
; Counterexample (issue #14 item 1): the former radius |R p − M p| ≤ (3/2)(h_c|x| + h_s|y|) of
; src/certify2d/rotation.cpp is wrong. R − M = [[δc, −δs], [δs, δc]] moves p = (0, y) by
; √(δc² + δs²)·|y| ≥ |δc|·|y|, which the old bound does not see when h_s ≪ h_c. Here h_c = 1,
; h_s = 1/100, p = (0, 1000): the shift is ≥ 1000, the old bound 15. The model prints it.
; Supports: the corrected bound of rotation_displacement_bound.smt2.
(set-option :produce-models true)
(set-logic QF_NRA)
(declare-const dc Real) (declare-const ds Real)
(define-fun hc () Real 1.0)
(define-fun hs () Real 0.01)
(define-fun x () Real 0.0)
(define-fun y () Real 1000.0)
(assert (and (<= (- hc) dc) (<= dc hc) (<= (- hs) ds) (<= ds hs)))
(define-fun ex () Real (- (* dc x) (* ds y)))
(define-fun ey () Real (+ (* ds x) (* dc y)))
(define-fun old () Real (* 1.5 (+ (* hc x) (* hs y))))
(assert (> (+ (* ex ex) (* ey ey)) (* old old)))
(check-sat)
(get-model)
