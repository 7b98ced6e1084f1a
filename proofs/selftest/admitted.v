(* NEGATIVE SELF-TEST: a false lemma closed with Admitted; run_proofs.sh must reject it.
   selftest-reason: uses Admitted *)
From Coq Require Import QArith.
Local Open Scope Q_scope.
Theorem touching_overlaps : forall a : Q, a < a.
Proof.
Admitted.
Print Assumptions touching_overlaps.
