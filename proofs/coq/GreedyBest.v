(* Greedy multi-start keeps the best run by a TOTAL order, ties broken by the first run
   (design of the reference nester; §1.5 of docs/math.md, bottom-left placement runs).
   keep_best folds over the runs and replaces the incumbent only by a STRICTLY better run.
   Result: it is an element of the list, at least as good as every element, and strictly better
   than every element before it (so among equally good runs the FIRST is returned: the output
   does not depend on how runs with equal scores are scheduled, given the list order).
   Proved for an abstract total preorder given as a boolean "at most as good as" test, then
   instantiated with a concrete score on Z x Z (more items placed, then shorter used length).
   Supports: the multi-start driver of the bottom-left nester (packoracle::bottom_left runs). *)
From Coq Require Import List ZArith Lia Bool.
Import ListNotations.

Section Best.
  Variable A : Type.
  (* worse_eq x y = true: x is at most as good as y *)
  Variable worse_eq : A -> A -> bool.
  Hypothesis total : forall x y, worse_eq x y = true \/ worse_eq y x = true.
  Hypothesis trans : forall x y z, worse_eq x y = true -> worse_eq y z = true -> worse_eq x z = true.

  Lemma refl : forall x, worse_eq x x = true.
  Proof. intros x. destruct (total x x); assumption. Qed.

  Definition step (acc x : A) : A := if worse_eq x acc then acc else x.
  Definition keep_best (first : A) (rest : list A) : A := fold_left step rest first.

  Lemma keep_best_inv : forall l acc p1 p2,
    (forall y, In y p1 -> worse_eq acc y = false) ->
    (forall y, In y (p1 ++ acc :: p2) -> worse_eq y acc = true) ->
    exists q1 q2, p1 ++ acc :: (p2 ++ l) = q1 ++ keep_best acc l :: q2 /\
      (forall y, In y q1 -> worse_eq (keep_best acc l) y = false) /\
      (forall y, In y (p1 ++ acc :: (p2 ++ l)) -> worse_eq y (keep_best acc l) = true).
  Proof.
    induction l as [| x l IH]; intros acc p1 p2 Hstrict Hle.
    - exists p1, p2. unfold keep_best; simpl. rewrite app_nil_r. split; [reflexivity | split; assumption].
    - destruct (worse_eq x acc) eqn:Hx;
        [ assert (E : keep_best acc (x :: l) = keep_best acc l)
            by (unfold keep_best; simpl; unfold step at 2; rewrite Hx; reflexivity)
        | assert (E : keep_best acc (x :: l) = keep_best x l)
            by (unfold keep_best; simpl; unfold step at 2; rewrite Hx; reflexivity) ];
        rewrite E.
      + (* x is not better: keep acc, x joins the suffix *)
        specialize (IH acc p1 (p2 ++ [x]) Hstrict).
        rewrite <- app_assoc in IH. simpl in IH. apply IH.
        intros y Hy. rewrite in_app_iff in Hy. simpl in Hy. rewrite in_app_iff in Hy. simpl in Hy.
        destruct Hy as [Hy | [<- | [Hy | [<- | []]]]]; try (apply Hle; rewrite in_app_iff; simpl; tauto).
        exact Hx.
      + (* x is strictly better: it becomes the incumbent *)
        assert (Hax : worse_eq acc x = true) by (destruct (total x acc); congruence).
        specialize (IH x (p1 ++ acc :: p2) []). simpl in IH. rewrite <- !app_assoc in IH. simpl in IH.
        apply IH.
        * intros y Hy. destruct (worse_eq x y) eqn:Hxy; [| reflexivity].
          assert (worse_eq x acc = true) by (apply trans with y; [exact Hxy | apply Hle, Hy]). congruence.
        * intros y Hy.
          assert (Hy' : In y (p1 ++ acc :: p2) \/ y = x).
          { rewrite !in_app_iff in Hy |- *. simpl in Hy |- *. rewrite ?in_app_iff in Hy. simpl in Hy.
            intuition. }
          destruct Hy' as [Hy' | ->].
          -- apply trans with acc; [apply Hle, Hy' | exact Hax].
          -- apply refl.
  Qed.

  Theorem keep_best_spec : forall first rest,
    let r := keep_best first rest in
    In r (first :: rest) /\
    (forall y, In y (first :: rest) -> worse_eq y r = true) /\
    exists q1 q2, first :: rest = q1 ++ r :: q2 /\ (forall y, In y q1 -> worse_eq r y = false).
  Proof.
    intros first rest r.
    destruct (keep_best_inv rest first [] []) as (q1 & q2 & Heq & Hfirst & Hall).
    - intros y [].
    - intros y [<- | []]. apply refl.
    - simpl in Heq, Hall. split; [| split; [exact Hall | exists q1, q2; split; assumption]].
      rewrite Heq. apply in_or_app. right. left. reflexivity.
  Qed.
End Best.

(* A concrete total order on run scores (placed, length): more placed items is better, then a
   shorter used length. *)
Definition score_worse_eq (r s : Z * Z) : bool :=
  (fst r <? fst s)%Z || ((fst r =? fst s)%Z && (snd s <=? snd r)%Z).

Lemma score_total : forall r s, score_worse_eq r s = true \/ score_worse_eq s r = true.
Proof.
  intros [a b] [c d]. unfold score_worse_eq; simpl.
  rewrite !orb_true_iff, !andb_true_iff, !Z.ltb_lt, !Z.eqb_eq, !Z.leb_le. lia.
Qed.

Lemma score_trans : forall r s u,
  score_worse_eq r s = true -> score_worse_eq s u = true -> score_worse_eq r u = true.
Proof.
  intros [a b] [c d] [e f]. unfold score_worse_eq; simpl.
  rewrite !orb_true_iff, !andb_true_iff, !Z.ltb_lt, !Z.eqb_eq, !Z.leb_le. lia.
Qed.

Corollary multistart_best : forall first rest,
  let r := keep_best _ score_worse_eq first rest in
  In r (first :: rest) /\
  (forall y, In y (first :: rest) -> score_worse_eq y r = true) /\
  exists q1 q2, first :: rest = q1 ++ r :: q2 /\ (forall y, In y q1 -> score_worse_eq r y = false).
Proof. intros. apply keep_best_spec; [exact score_total | exact score_trans]. Qed.

(* A check by computation: scores (3,10), (4,12), (4,11), (4,11): the best is the first (4,11). *)
Example multistart_example :
  keep_best _ score_worse_eq (3, 10)%Z [(4, 12); (4, 11); (4, 11)]%Z = (4, 11)%Z.
Proof. reflexivity. Qed.

Print Assumptions keep_best_spec.
Print Assumptions multistart_best.
