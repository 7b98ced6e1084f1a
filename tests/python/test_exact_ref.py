"""The independent reference (exact_ref.py) on hand-derived cases, so the oracle is not vacuous."""
from fractions import Fraction as F

import exact_ref as ref

SQ = ([(0, 0), (1, 0), (1, 1), (0, 1)], [])


def sq(x, y, s=1):
    return ref.normalized(([(x, y), (x + s, y), (x + s, y + s), (x, y + s)], []))


def test_overlap_touch_disjoint():
    a = ref.normalized(SQ)
    assert ref.interiors_overlap(a, sq(F(1, 2), F(1, 2)))
    assert ref.interiors_overlap(a, a)                       # identical: overlap with no crossing
    assert not ref.interiors_overlap(a, sq(1, 0)) and ref.touches(a, sq(1, 0))   # edge contact
    assert not ref.interiors_overlap(a, sq(1, 1)) and ref.touches(a, sq(1, 1))   # corner contact
    assert not ref.intersects(a, sq(2, 0))
    assert ref.interiors_overlap(sq(0, 0, 10), sq(4, 4))      # strictly inside, boundaries apart
    tiny = F(1, 2 ** 60)
    assert ref.interiors_overlap(a, sq(1 - tiny, 0))          # a sliver of width 2^-60


def test_holes_exact_fit_and_within():
    frame = ref.normalized(([(0, 0), (4, 0), (4, 4), (0, 4)], [[(1, 1), (3, 1), (3, 3), (1, 3)]]))
    plug = sq(1, 1, 2)
    assert not ref.interiors_overlap(frame, plug) and ref.touches(frame, plug)   # fills the hole
    assert ref.interiors_overlap(frame, sq(F(1, 2), F(1, 2), 2))
    assert ref.within(sq(0, 0, 1), frame) and not ref.within(plug, frame)
    assert not ref.within(sq(0, 0, 4), frame)                  # covers the hole
    assert ref.within(sq(0, 0, 1), sq(0, 0, 1)) and not ref.within(sq(0, 0, 2), sq(0, 0, 1))
    assert ref.locate((2, 2), frame) == "outside" and ref.locate((1, 2), frame) == "boundary"
