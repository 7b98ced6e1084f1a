"""Client (b) of issue #9: shapely/GEOS predicates (intersects, touches, overlaps, within) checked
against packoracle.certify's exact verdicts, on pairs from packoracle.strategies (touching pairs,
1-ulp perturbations, exact-width slots, exact fits, large offsets).

Every coordinate handed to GEOS is a binary64 value, so GEOS sees exactly the polygons packoracle
certifies. The exact relation comes from certify (an OverlapViolation with a witness, or a touching
pair; containment from a layout whose sheet is B) and is RE-VERIFIED by the pure-Python reference
exact_ref (witness strictly inside both, overlap/touch/within recomputed): those are assertions.
A GEOS answer that differs is RECORDED (conftest.record), never a failure;
test_geos_minimal_counterexamples shrinks one per predicate; regressions/geos_predicates.json
replays saved ones.
"""
import json
import os
from fractions import Fraction as F

import pytest
from hypothesis import assume, find, given, settings, strategies as st
from shapely.geometry import Polygon as ShapelyPolygon

import packoracle as po
import packoracle.strategies as S
import exact_ref as ref
from conftest import record

PREDICATES = ("intersects", "touches", "overlaps", "within")
REGRESSIONS = os.path.join(os.path.dirname(__file__), "regressions", "geos_predicates.json")


def binary64(poly):
    return all(F(float(x)) == x for ring in [poly.outer] + list(poly.holes) for v in ring for x in v)


def shapely_of(poly):
    fl = lambda r: [(float(x), float(y)) for x, y in r]
    return ShapelyPolygon(fl(poly.outer), [fl(h) for h in poly.holes])


def _box(a, b, pad=1):
    (ax0, ay0), (ax1, ay1) = a.bounding_box()
    (bx0, by0), (bx1, by1) = b.bounding_box()
    x0, y0, x1, y1 = min(ax0, bx0) - pad, min(ay0, by0) - pad, max(ax1, bx1) + pad, max(ay1, by1) + pad
    return po.Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])


def exact_relation(a, b):
    """The exact (intersects, touches, overlaps, within) of A and B from certify, each part
    re-verified by the independent reference."""
    pair = po.Layout(sheet=_box(a, b), items=[po.Item("a", a), po.Item("b", b)],
                     placements=[po.Placement("a"), po.Placement("b")])
    r = po.certify(pair)
    overlaps_v = [v for v in r.violations if isinstance(v, po.OverlapViolation)]
    overlap, touching = bool(overlaps_v), r.touching_pairs > 0 and not overlaps_v
    ra, rb = ref.of(a), ref.of(b)
    assert overlap == ref.interiors_overlap(ra, rb), "certify's overlap verdict is wrong for %r, %r" % (a, b)
    if overlap:
        w = overlaps_v[0].witness
        assert ref.locate(w, ra) == "inside" and ref.locate(w, rb) == "inside", "bad witness %s" % (w,)
        assert overlaps_v[0].area > 0
    assert touching == ref.touches(ra, rb), "certify's touching count is wrong for %r, %r" % (a, b)

    def inside(x, y):  # x ⊆ y from a layout whose sheet is y
        rep = po.certify(po.Layout(sheet=y, items=[po.Item("x", x)], placements=[po.Placement("x")]))
        return rep.verdict == po.Verdict.feasible

    a_in_b, b_in_a = inside(a, b), inside(b, a)
    assert a_in_b == ref.within(ra, rb) and b_in_a == ref.within(rb, ra)
    return {"intersects": overlap or touching, "touches": touching,
            "overlaps": overlap and not a_in_b and not b_in_a, "within": a_in_b}


def geos_relation(a, b):
    """GEOS's answers; a GEOS failure on the (valid) input is the answer "error: <why>"."""
    from shapely.validation import explain_validity
    sa, sb = shapely_of(a), shapely_of(b)
    out = {}
    for k in PREDICATES:
        try:
            out[k] = getattr(sa, k)(sb)
        except Exception as e:  # shapely.errors.PredicateError / TopologicalError
            out[k] = "error: %s (A: %s; B: %s)" % (type(e).__name__, explain_validity(sa), explain_validity(sb))
    return out


def random_pairs():
    return st.tuples(S.lattice_polygons(None), S.lattice_polygons(None))


def nudged_offset_pairs():
    """Large offset first, then 1-ulp nudges of B (coarse ulps near touching contacts)."""
    return S.offset_pairs().flatmap(lambda ab: S.ulp_perturbed(ab[1]).map(lambda b: (ab[0], b)))


pairs = st.one_of(S.touching_pairs().map(lambda t: t[:2]), S.near_touching_pairs(), S.slot_pairs(),
                  S.exact_fit_pairs(), S.offset_pairs(), nudged_offset_pairs(), random_pairs())


def mismatches(a, b):
    e, g = exact_relation(a, b), geos_relation(a, b)
    return {k: (e[k], g[k]) for k in PREDICATES if e[k] != g[k]}


@pytest.mark.property
@given(ab=pairs)
def test_geos_predicates_against_certify(ab):
    a, b = ab
    assume(binary64(a) and binary64(b))
    for pred, (exact, geos) in mismatches(a, b).items():
        record("geos_" + pred, A=repr(a), B=repr(b), exact=exact, geos=geos)


@pytest.mark.property
@pytest.mark.parametrize("pred", PREDICATES)
def test_geos_minimal_counterexamples(pred):
    def bad(ab):
        a, b = ab
        return binary64(a) and binary64(b) and pred in mismatches(a, b)
    try:
        a, b = find(pairs, bad, settings=settings(max_examples=300, database=None, deadline=None))
    except Exception as e:
        if type(e).__name__ != "NoSuchExample":
            raise
        record("geos_minimal", predicate=pred, result="no disagreement in 300 examples")
        return
    exact, geos = mismatches(a, b)[pred]
    record("geos_minimal", predicate=pred, A=repr(a), B=repr(b), exact=exact, geos=geos)
    print("minimal GEOS %s counterexample: A=%r B=%r exact=%s geos=%s" % (pred, a, b, exact, geos))


def load_regressions():
    if not os.path.exists(REGRESSIONS):
        return []
    with open(REGRESSIONS) as f:
        return json.load(f)


@pytest.mark.parametrize("case", load_regressions(), ids=[c["name"] for c in load_regressions()])
def test_geos_regressions(case):
    """Saved counterexamples (expected differences): the exact side is asserted, GEOS's answer is
    compared with the one recorded."""
    a, b = po.shape(case["A"]), po.shape(case["B"])
    assert binary64(a) and binary64(b)
    assert exact_relation(a, b)[case["predicate"]] == case["exact"]
    if "exact_area" in case:  # hand-derived: the sliver triangle with legs 1/16 and 2^-1074
        assert po.intersection_area(a, b) == po.exact(case["exact_area"])
    assert geos_relation(a, b)[case["predicate"]] == case["geos"]
