; expect: unsat
; Lemma (IFP of axis-aligned boxes, symbolic sizes), §1.3 of docs/math.md.
;   S = [sx, sx+W] x [sy, sy+H] (sheet), B = [bx, bx+u] x [by, by+v] (moving item), W, H, u, v > 0
;   symbolic, no relation between the sizes assumed. For every translation t:
;       B + t ⊆ S   ⇔   sx−bx ≤ tx ≤ sx+W−u−bx  ∧  sy−by ≤ ty ≤ sy+H−v−by,
;   i.e. IFP(S,B) = {t : B+t ⊆ S} is the CLOSED box above: empty when u > W or v > H, a segment
;   when u = W (a corridor of exactly B's width), a point when B equals S; touching the sheet
;   boundary is allowed (containment of closed sets).
; Supports: packoracle::ifp (exact erosion, lower-dimensional parts kept) and
;   packoracle::feasible_set (the IFP factor of F, §1.4).
; Encoding: negation of the equivalence, containment as ∀p ∈ B: p + t ∈ S; quantified LRA.
(set-logic LRA)
(declare-const sx Real) (declare-const sy Real) (declare-const W Real) (declare-const H Real)
(declare-const bx Real) (declare-const by Real) (declare-const u Real) (declare-const v Real)
(declare-const tx Real) (declare-const ty Real)
(assert (and (> W 0) (> H 0) (> u 0) (> v 0)))
(define-fun contained () Bool
  (forall ((px Real) (py Real))
    (=> (and (<= bx px) (<= px (+ bx u)) (<= by py) (<= py (+ by v)))
        (and (<= sx (+ px tx)) (<= (+ px tx) (+ sx W)) (<= sy (+ py ty)) (<= (+ py ty) (+ sy H))))))
(define-fun ifp_box () Bool
  (and (<= (- sx bx) tx) (<= tx (- (+ sx W) u bx)) (<= (- sy by) ty) (<= ty (- (+ sy H) v by))))
(assert (not (= contained ifp_box)))
(check-sat)
