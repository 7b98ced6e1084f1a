(* Bottom-left scanning (§1.5 of docs/math.md): sorting the candidate positions in (y, then x)
   lexicographic order and returning the FIRST one that passes the (decidable) verification
   yields the lexicographic minimum of all candidates that pass; None iff none passes.
   Proved for an abstract total preorder, then instantiated with points of Q x Q in the (y, x)
   order of packoracle's bottom_left_less (include/packoracle/shape.hpp), sorted with the
   standard library's merge sort.
   Supports: packoracle::feasible_set's bottom_left (scan of the vertex candidates of F) and the
   bottom-left nester's placement loop. *)
From Coq Require Import List Sorting.Sorted Sorting.Mergesort Sorting.Permutation Orders QArith.
Import ListNotations.

Section Scan.
  Variable A : Type.
  Variable le : A -> A -> Prop.
  Hypothesis le_trans : forall x y z, le x y -> le y z -> le x z.
  Variable pass : A -> bool.

  Fixpoint first_pass (l : list A) : option A :=
    match l with
    | [] => None
    | x :: r => if pass x then Some x else first_pass r
    end.

  Lemma first_pass_none : forall l, first_pass l = None <-> (forall d, In d l -> pass d = false).
  Proof.
    induction l as [| x r IH]; simpl.
    - split; [intros _ d [] | reflexivity].
    - destruct (pass x) eqn:Hx; split.
      + discriminate.
      + intros H. specialize (H x (or_introl eq_refl)). congruence.
      + intros H d [<- | Hd]; [exact Hx | apply IH; assumption].
      + intros H. apply IH. intros d Hd. apply H. right; exact Hd.
  Qed.

  Theorem first_pass_is_min : forall l c, Sorted le l -> first_pass l = Some c ->
    In c l /\ pass c = true /\ (forall d, In d l -> pass d = true -> le c d \/ c = d).
  Proof.
    intros l c Hs. apply Sorted_StronglySorted in Hs; [| exact le_trans].
    induction Hs as [| x r Hr IH Hall]; simpl; [discriminate |].
    destruct (pass x) eqn:Hx.
    - intros [= <-]. split; [left; reflexivity | split; [exact Hx |]].
      intros d [<- | Hd] _; [right; reflexivity | left].
      rewrite Forall_forall in Hall. apply Hall, Hd.
    - intros Hc. destruct (IH Hc) as (Hin & Hp & Hmin). split; [right; exact Hin | split; [exact Hp |]].
      intros d [<- | Hd] Hpd; [congruence | apply Hmin; assumption].
  Qed.
End Scan.

(* Points (x, y) of Q x Q in the (y, then x) order. *)
Definition lex_le (p q : Q * Q) : Prop :=
  (snd p < snd q)%Q \/ (snd p == snd q /\ fst p <= fst q)%Q.

Lemma lex_le_trans : forall p q r, lex_le p q -> lex_le q r -> lex_le p r.
Proof.
  unfold lex_le. intros p q r [H1 | [H1 H1']] [H2 | [H2 H2']].
  - left. apply Qlt_trans with (snd q); assumption.
  - left. rewrite <- H2. exact H1.
  - left. rewrite H1. exact H2.
  - right. split; [rewrite H1; exact H2 | apply Qle_trans with (fst q); assumption].
Qed.

Module LexOrder <: TotalLeBool.
  Definition t := (Q * Q)%type.
  Definition leb (p q : t) : bool :=
    if Qeq_bool (snd p) (snd q) then Qle_bool (fst p) (fst q) else Qle_bool (snd p) (snd q).
  Lemma leb_spec : forall p q, leb p q = true <-> lex_le p q.
  Proof.
    intros p q. unfold leb, lex_le. destruct (Qeq_bool (snd p) (snd q)) eqn:E.
    - apply Qeq_bool_iff in E. rewrite Qle_bool_iff. split.
      + intros H. right. split; assumption.
      + intros [H | [_ H]]; [rewrite E in H; apply Qlt_irrefl in H; contradiction | exact H].
    - assert (Hne : ~ (snd p == snd q)%Q) by (intros H; apply Qeq_bool_iff in H; congruence).
      rewrite Qle_bool_iff. split.
      + intros H. left. apply Qle_lteq in H. destruct H as [H | H]; [exact H | contradiction].
      + intros [H | [H _]]; [apply Qlt_le_weak, H | contradiction].
  Qed.
  Definition leb_total : forall p q, leb p q = true \/ leb q p = true.
  Proof.
    intros p q. rewrite !leb_spec. unfold lex_le.
    destruct (Q_dec (snd p) (snd q)) as [[H | H] | H].
    - left; left; exact H.
    - right; left; exact H.
    - destruct (Qlt_le_dec (fst p) (fst q)) as [H' | H'].
      + left; right; split; [exact H | apply Qlt_le_weak, H'].
      + right; right; split; [symmetry; exact H | exact H'].
  Qed.
End LexOrder.

Module LexSort := Sort LexOrder.

Lemma sorted_weaken : forall (A : Type) (R1 R2 : A -> A -> Prop) l,
  (forall x y, R1 x y -> R2 x y) -> Sorted R1 l -> Sorted R2 l.
Proof.
  intros A R1 R2 l Himp Hs. induction Hs as [| x r Hr IH Hhd]; constructor; [exact IH |].
  destruct Hhd; constructor. apply Himp; assumption.
Qed.

(* The scanner: sort the candidates bottom-left first, return the first that passes. *)
Definition scan (pass : Q * Q -> bool) (candidates : list (Q * Q)) : option (Q * Q) :=
  first_pass _ pass (LexSort.sort candidates).

Theorem scan_is_lex_min : forall pass candidates c,
  scan pass candidates = Some c ->
  In c candidates /\ pass c = true /\
  (forall d, In d candidates -> pass d = true -> lex_le c d).
Proof.
  intros pass l c H. unfold scan in H.
  assert (Hs : Sorted lex_le (LexSort.sort l)).
  { apply sorted_weaken with (R1 := fun x y => is_true (LexOrder.leb x y)).
    - intros x y Hxy. apply LexOrder.leb_spec, Hxy.
    - apply LexSort.Sorted_sort. }
  destruct (first_pass_is_min _ lex_le lex_le_trans pass _ c Hs H) as (Hin & Hp & Hmin).
  pose proof (LexSort.Permuted_sort l) as Hperm.
  split; [apply (Permutation_in c (Permutation_sym Hperm)), Hin | split; [exact Hp |]].
  intros d Hd Hpd. destruct (Hmin d (Permutation_in d Hperm Hd) Hpd) as [Hle | <-]; [exact Hle |].
  right. split; [reflexivity | apply Qle_refl].
Qed.

Theorem scan_none : forall pass candidates,
  scan pass candidates = None <-> (forall d, In d candidates -> pass d = false).
Proof.
  intros pass l. unfold scan. rewrite first_pass_none.
  pose proof (LexSort.Permuted_sort l) as Hperm. split.
  - intros H d Hd. apply H, (Permutation_in d Hperm Hd).
  - intros H d Hd. apply H, (Permutation_in d (Permutation_sym Hperm) Hd).
Qed.

Print Assumptions scan_is_lex_min.
Print Assumptions scan_none.
