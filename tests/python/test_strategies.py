"""packoracle.strategies keep their promises (checked by the independent reference), and
certify's verdict on drawn layouts equals the pairwise reference (issue #9 item 3)."""
from fractions import Fraction as F

import pytest
from hypothesis import given

import packoracle as po
import packoracle.strategies as S
import exact_ref as ref


def b64(poly):
    return all(F(float(x)) == x for ring in [poly.outer] + list(poly.holes) for v in ring for x in v)


@pytest.mark.property
@given(S.lattice_polygons(None))
def test_lattice_polygons_are_simple_and_valid(p):
    r = ref.of(p)
    assert ref.signed_area2(r[0]) > 0 and all(ref.signed_area2(h) < 0 for h in r[1])
    assert p.area == (ref.signed_area2(r[0]) + sum(ref.signed_area2(h) for h in r[1])) / 2
    assert all(x.denominator == 1 for v in p.outer for x in v)


@pytest.mark.property
@given(S.touching_pairs())
def test_touching_pairs_touch(t):
    a, b, p = t
    assert ref.touches(ref.of(a), ref.of(b)) and b64(a) and b64(b)


@pytest.mark.property
@given(S.slot_pairs())
def test_slot_pairs_fit_exactly(t):
    u, bar = t
    assert ref.touches(ref.of(u), ref.of(bar)) and b64(u) and b64(bar)


@pytest.mark.property
@given(S.exact_fit_pairs())
def test_exact_fit_pairs(t):
    a, b = t
    ra, rb = ref.of(a), ref.of(b)
    assert ref.touches(ra, rb) if a != b else ref.interiors_overlap(ra, rb)


@pytest.mark.property
@given(S.near_touching_pairs())
def test_near_touching_pairs_are_binary64(t):
    assert b64(t[0]) and b64(t[1])


@pytest.mark.property
@given(S.layouts())
def test_certify_layouts_against_pairwise_reference(layout):
    r = po.certify(layout)
    placed = [ref.translated(ref.of(po.shape(i.shape)), pl.translation) for i, pl in zip(layout.items, layout.placements)]
    n = len(placed)
    overlaps = sum(ref.interiors_overlap(placed[i], placed[j]) for i in range(n) for j in range(i + 1, n))
    touching = sum(ref.touches(placed[i], placed[j]) for i in range(n) for j in range(i + 1, n))
    assert r.overlapping_pairs == overlaps and r.touching_pairs == touching
    assert (r.verdict == po.Verdict.infeasible) == (overlaps > 0)
    for v in r.violations:
        if isinstance(v, po.OverlapViolation):
            i, j = v.items
            assert ref.locate(v.witness, placed[i]) == "inside" and ref.locate(v.witness, placed[j]) == "inside"
