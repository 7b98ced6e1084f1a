(* NEGATIVE SELF-TEST: a theorem that compiles with Qed but depends on an axiom imported from a
   library (excluded middle, Coq.Logic.Classical_Prop), with no suspicious keyword in this file:
   only Print Assumptions reveals it, and run_proofs.sh must reject it (CTest WILL_FAIL).
   selftest-reason: Print Assumptions shows axioms *)
From Coq Require Import Classical_Prop.
Theorem excluded_middle_used : forall P : Prop, P \/ ~ P.
Proof. exact classic. Qed.
Print Assumptions excluded_middle_used.
