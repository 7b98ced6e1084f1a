; expect: unsat
; Lemma (rotation enclosure radius, issue #14 item 1; docs/certify2d.md §3).
;   R = [[cos θ, −sin θ], [sin θ, cos θ]] (true rotation), M = [[c, −s], [s, c]] (midpoint map),
;   δc = cos θ − c, δs = sin θ − s with |δc| ≤ h_c, |δs| ≤ h_s (the enclosure half-widths).
;   For every point p = (x, y): |R p − M p|² = (δc·x − δs·y)² + (δs·x + δc·y)²
;       ≤ ((h_c + h_s)·(|x| + |y|))².
;   (2) (rotation_bound_at_vertices.smt2) the maximum of the bound over a polygon is at a vertex.
; Supports: packoracle::certify::place (src/certify2d/rotation.cpp), PlacedShape::radius.
; The old bound (3/2)(h_c|x| + h_s|y|) is refuted by rotation_old_bound_counterexample.smt2.
; Encoding: the negation of each statement; unsat means it holds for all reals. |x| is a
; variable ax with ax ≥ x, ax ≥ −x, ax ∈ {x, −x}.
(set-logic QF_NRA)
(declare-const dc Real) (declare-const ds Real) (declare-const hc Real) (declare-const hs Real)
(declare-const x Real) (declare-const y Real) (declare-const ax Real) (declare-const ay Real)
(assert (and (<= (- hc) dc) (<= dc hc) (<= (- hs) ds) (<= ds hs)))
(assert (and (>= ax x) (>= ax (- x)) (or (= ax x) (= ax (- x)))))
(assert (and (>= ay y) (>= ay (- y)) (or (= ay y) (= ay (- y)))))
(define-fun ex () Real (- (* dc x) (* ds y)))
(define-fun ey () Real (+ (* ds x) (* dc y)))
(define-fun b () Real (* (+ hc hs) (+ ax ay)))
(assert (> (+ (* ex ex) (* ey ey)) (* b b)))
(check-sat)
