; expect: unsat
; cvc5-options: --nl-rlv=always
; Lemma (the bottom-left point is attained at a vertex: symbolic triangle), §1.5 of docs/math.md.
;   For a triangle with SYMBOLIC vertices v1, v2, v3 (any position, degenerate ones included) and
;   any point p = Σ λ_i v_i of it (λ_i ≥ 0, Σ λ_i = 1), some vertex v_i satisfies v_i ≤_lex p in the
;   (y, then x) order of §1.5. Since every point of a polygon (convex or not, with holes) is a
;   convex combination of hull vertices, which are polygon vertices, the lexicographic minimum of
;   any closed polygon is attained at a vertex; by the same argument on each triangle of a
;   triangulation, the minimum over a closed region (faces, edges, points) is attained at a vertex.
; Supports: packoracle::feasible_set's "bottom_left" (only the vertices of F are candidates) and
;   the bottom_left_less order of include/packoracle/shape.hpp.
; Encoding: negation "p <_lex v_i for every i" is existential, QF_NRA (products λ_i·v_i).
;   The quadrilateral version takes cvc5 1.0.3 about 20 s; lexmin_vertex_halfplanes.smt2 proves
;   a quadrilateral family in linear arithmetic instead.
(set-logic QF_NRA)
(declare-const v1x Real) (declare-const v1y Real) (declare-const v2x Real) (declare-const v2y Real)
(declare-const v3x Real) (declare-const v3y Real)
(declare-const l1 Real) (declare-const l2 Real) (declare-const l3 Real)
(assert (and (>= l1 0) (>= l2 0) (>= l3 0) (= (+ l1 l2 l3) 1)))
(define-fun px () Real (+ (* l1 v1x) (* l2 v2x) (* l3 v3x)))
(define-fun py () Real (+ (* l1 v1y) (* l2 v2y) (* l3 v3y)))
; a <_lex b in the (y, x) order
(define-fun lt ((ax Real) (ay Real) (bx Real) (by Real)) Bool (or (< ay by) (and (= ay by) (< ax bx))))
(assert (lt px py v1x v1y))
(assert (lt px py v2x v2y))
(assert (lt px py v3x v3y))
(check-sat)
