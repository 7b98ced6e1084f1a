; expect: unsat
; Lemma (issue #14 item 1; docs/certify2d.md §3): N(x, y) = |x| + |y| is convex on segments:
;   N(λa + (1−λ)b) ≤ λ N(a) + (1−λ) N(b) ≤ max(N(a), N(b))  for λ ∈ [0, 1].
; Hence the rotation radius (h_c + h_s)·N(p) of rotation_displacement_bound.smt2 is maximal over a
; polygon at one of its vertices (every point of a polygon lies on a segment between a vertex
; and a point of an edge, which lies on a segment between two vertices): PlacedShape::radius is
; that maximum over the vertices (src/certify2d/rotation.cpp). The second inequality is
; elementary; the file checks the first (the direct "≤ max" form makes cvc5 1.0.3 slow).
; Encoding: the negation; unsat means the lemma holds for all reals.
(set-logic QF_NRA)
(declare-const l Real) (declare-const x1 Real) (declare-const y1 Real) (declare-const x2 Real) (declare-const y2 Real)
(define-fun absr ((v Real)) Real (ite (>= v 0) v (- v)))
(define-fun n1 ((a Real) (b Real)) Real (+ (absr a) (absr b)))
(assert (and (>= l 0) (<= l 1)))
(define-fun px () Real (+ (* l x1) (* (- 1 l) x2)))
(define-fun py () Real (+ (* l y1) (* (- 1 l) y2)))
(assert (> (n1 px py) (+ (* l (n1 x1 y1)) (* (- 1 l) (n1 x2 y2)))))
(check-sat)
