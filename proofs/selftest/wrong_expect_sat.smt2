; expect: sat
; selftest-reason: expected sat, (z3|cvc5) answered unsat
; NEGATIVE SELF-TEST: a "counterexample" file whose counterexample does not exist (a point
;   strictly inside [0,1]² and strictly right of x = 1). The solvers answer unsat, the driver
;   must report failure (CTest WILL_FAIL).
(set-option :produce-models true)
(set-logic QF_LRA)
(declare-const x Real) (declare-const y Real)
(assert (and (< 0 x) (< x 1) (< 0 y) (< y 1) (> x 1)))
(check-sat)
(get-model)
