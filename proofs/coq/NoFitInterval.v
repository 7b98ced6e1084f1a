(* The 1D no-fit interval lemma (§1.2 of docs/math.md), over the rationals Q.
   The interval [a, a+w] and the moving interval [b+t, b+t+v] (w, v > 0) have overlapping
   INTERIORS (a common point strictly inside both: touching is not overlap) iff
   t ∈ (a−b−v, a−b+w), the open no-fit interval. Its product form is the NFP of two boxes.
   Supports: packoracle::nfp (the per-axis reasoning behind box NFPs and the exactness of
   touching placements) and packoracle::interiors_overlap. *)
From Coq Require Import QArith Lqa.
Local Open Scope Q_scope.

Definition interiors_meet (a w c v : Q) : Prop :=
  exists p, a < p /\ p < a + w /\ c < p /\ p < c + v.

Theorem no_fit_interval : forall a w b v t, 0 < w -> 0 < v ->
  (interiors_meet a w (b + t) v <-> a - b - v < t /\ t < a - b + w).
Proof.
  intros a w b v t Hw Hv. unfold interiors_meet. split.
  - intros [p (H1 & H2 & H3 & H4)]. split; lra.
  - intros [H1 H2].
    (* witness: the midpoint of (max(a, b+t), min(a+w, b+t+v)) *)
    destruct (Qlt_le_dec a (b + t)) as [Ha | Ha];
    destruct (Qlt_le_dec (a + w) (b + t + v)) as [Hb | Hb].
    + exists (((b + t) + (a + w)) * (1#2)). repeat split; lra.
    + exists (((b + t) + (b + t + v)) * (1#2)). repeat split; lra.
    + exists ((a + (a + w)) * (1#2)). repeat split; lra.
    + exists ((a + (b + t + v)) * (1#2)). repeat split; lra.
Qed.

(* Touching endpoints are not overlap: t = a−b+w (B's left end on A's right end). *)
Corollary touching_is_not_overlap : forall a w b v, 0 < w -> 0 < v ->
  ~ interiors_meet a w (b + (a - b + w)) v.
Proof.
  intros a w b v Hw Hv H. apply (no_fit_interval a w b v (a - b + w) Hw Hv) in H. lra.
Qed.

(* The 2D box NFP: the interiors of [ax,ax+w]x[ay,ay+h] and ([bx,bx+u]x[by,by+v]) + t meet iff
   t lies in the OPEN box (ax−bx−u, ax−bx+w) x (ay−by−v, ay−by+h) (cf. proofs/smt/nfp_boxes.smt2). *)
Definition boxes_overlap (ax ay w h bx by' u v tx ty : Q) : Prop :=
  exists px py, (ax < px /\ px < ax + w /\ bx + tx < px /\ px < bx + tx + u) /\
                (ay < py /\ py < ay + h /\ by' + ty < py /\ py < by' + ty + v).

Theorem box_nfp : forall ax ay w h bx by' u v tx ty, 0 < w -> 0 < h -> 0 < u -> 0 < v ->
  (boxes_overlap ax ay w h bx by' u v tx ty <->
   (ax - bx - u < tx /\ tx < ax - bx + w) /\ (ay - by' - v < ty /\ ty < ay - by' + h)).
Proof.
  intros ax ay w h bx by' u v tx ty Hw Hh Hu Hv.
  rewrite <- (no_fit_interval ax w bx u tx Hw Hu), <- (no_fit_interval ay h by' v ty Hh Hv).
  unfold boxes_overlap, interiors_meet. split.
  - intros [px [py [Hx Hy]]]. split; [exists px | exists py]; tauto.
  - intros [[px Hx] [py Hy]]. exists px, py. tauto.
Qed.

Print Assumptions no_fit_interval.
Print Assumptions touching_is_not_overlap.
Print Assumptions box_nfp.
