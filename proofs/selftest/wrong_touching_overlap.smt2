; expect: unsat
; selftest-reason: expected unsat, (z3|cvc5) answered sat
; NEGATIVE SELF-TEST (deliberately WRONG lemma): "two unit squares that touch along an edge have
;   overlapping interiors", i.e. it claims the no-fit interval is CLOSED. It is false (touching
;   is not overlap), so the solvers answer sat and proofs/run_proofs.sh must report failure.
;   CTest runs it with WILL_FAIL: the suite proves the driver can fail.
(set-logic LRA)
(declare-const tx Real)
; B = [tx, tx+1] x [0,1] against A = [0,1] x [0,1]; claim: 0 <= tx <= 1 implies interiors meet
(define-fun overlap () Bool
  (exists ((px Real) (py Real)) (and (< 0 px) (< px 1) (< 0 py) (< py 1) (< tx px) (< px (+ tx 1)))))
(assert (not (=> (and (<= (- 1) tx) (<= tx 1)) overlap)))
(check-sat)
