; expect: unsat
; Lemma (the bottom-left point is attained at a vertex: quadrilateral family in half-plane form),
;   §1.5 of docs/math.md.
;   P = {p : n_i·p ≤ a_i, i = 1..4}, normals (2,1), (-1,3), (-1,-1), (1,-2) (fixed; they positively
;   span the plane, so P is bounded; any two are independent), offsets a_i SYMBOLIC (P may be a
;   quadrilateral, a triangle, a segment or a point). If P is non-empty, there is a VERTEX v of P
;   (v ∈ P with two constraints tight) such that no p ∈ P is <_lex v in the (y, then x) order:
;   the lexicographic minimum exists and is a vertex.
; Supports: packoracle::feasible_set's "bottom_left" (vertex candidates only) and the
;   bottom_left_less order of include/packoracle/shape.hpp; lexmin_vertex_triangle.smt2 is the
;   vertex-representation version.
; Encoding: negation "P ≠ ∅ and every vertex is beaten by some point of P"; quantified LRA.
(set-logic LRA)
(declare-const a1 Real) (declare-const a2 Real) (declare-const a3 Real) (declare-const a4 Real)
(define-fun f1 ((x Real) (y Real)) Real (+ (* 2 x) y))
(define-fun f2 ((x Real) (y Real)) Real (+ (- x) (* 3 y)))
(define-fun f3 ((x Real) (y Real)) Real (- (- x) y))
(define-fun f4 ((x Real) (y Real)) Real (- x (* 2 y)))
(define-fun inP ((x Real) (y Real)) Bool
  (and (<= (f1 x y) a1) (<= (f2 x y) a2) (<= (f3 x y) a3) (<= (f4 x y) a4)))
(define-fun vertex ((x Real) (y Real)) Bool
  (and (inP x y)
       (or (and (= (f1 x y) a1) (= (f2 x y) a2)) (and (= (f1 x y) a1) (= (f3 x y) a3))
           (and (= (f1 x y) a1) (= (f4 x y) a4)) (and (= (f2 x y) a2) (= (f3 x y) a3))
           (and (= (f2 x y) a2) (= (f4 x y) a4)) (and (= (f3 x y) a3) (= (f4 x y) a4)))))
(define-fun lt ((ax Real) (ay Real) (bx Real) (by Real)) Bool (or (< ay by) (and (= ay by) (< ax bx))))
(declare-const wx Real) (declare-const wy Real)
(assert (inP wx wy))
(assert (forall ((vx Real) (vy Real))
  (=> (vertex vx vy) (exists ((px Real) (py Real)) (and (inP px py) (lt px py vx vy))))))
(check-sat)
