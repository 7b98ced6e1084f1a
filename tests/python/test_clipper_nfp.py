"""Client (a) of issue #9: Clipper's no-fit polygon (pyclipper) checked against packoracle.nfp.

Clipper works on integers: every lattice coordinate is multiplied by SCALE = 2 (probes lie on the
half-lattice). Two ways a user builds NFP(A, B) = A ⊕ (−B) with Clipper:
  * MinkowskiDiff(B, A)            (Clipper 6: poly2 − poly1, the union of the edge parallelograms)
  * MinkowskiSum2(−B, [A...], True) (paths version: also adds A translated by −B[0])
Every probe p is classified three ways: packoracle (nfp.overlaps), Clipper (strictly inside its
result) and the independent pure-Python reference (exact_ref.interiors_overlap of A and B+p). The
test ASSERTS packoracle == reference; a Clipper mismatch is RECORDED (conftest.record) with the
exact probe, never a failure. test_clipper_minimal_counterexamples shrinks one counterexample per
method with hypothesis.find and prints it exactly; regressions/clipper_nfp.json replays them.
"""
import json
import os
from fractions import Fraction as F

import pyclipper as pc
import pytest
from hypothesis import find, given, settings, strategies as st

import packoracle as po
import packoracle.strategies as S
import exact_ref as ref
from conftest import record

SCALE = 2
METHODS = ("MinkowskiDiff", "MinkowskiSum2")
REGRESSIONS = os.path.join(os.path.dirname(__file__), "regressions", "clipper_nfp.json")


def ipath(ring, sign=1):
    return [[int(sign * x * SCALE), int(sign * y * SCALE)] for x, y in ring]


def clipper_nfp(a, b, method):
    """Clipper's NFP(A, B) as a list of integer rings (outers and holes, scaled)."""
    if method == "MinkowskiDiff":
        raw = pc.MinkowskiDiff(ipath(b.outer), ipath(a.outer))
    else:
        raw = pc.MinkowskiSum2(ipath(b.outer, -1), [ipath(a.outer)] + [ipath(h) for h in a.holes], True)
    return [r for r in raw if len(r) >= 3]


def clipper_overlaps(rings, p):
    """Clipper's verdict at p: strictly inside its region (odd number of rings strictly around p,
    and p on no ring) means overlap."""
    q = (int(p[0] * SCALE), int(p[1] * SCALE))
    inside = 0
    for r in rings:
        w = pc.PointInPolygon(q, r)
        if w == -1:
            return False
        inside += w
    return inside % 2 == 1


def clipper_area(rings):
    return sum(F(pc.Area(r)) for r in rings) / (SCALE * SCALE)


def probes(n, a, b):
    """Closure vertices and edge midpoints (touching), crack points (touching), and a half-lattice
    grid over the closure's box (mostly interior / exterior points)."""
    pts = []
    for face in n.closure:
        for ring in [face.outer] + list(face.holes):
            for i, v in enumerate(ring):
                w = ring[(i + 1) % len(ring)]
                pts += [v, ((v[0] + w[0]) / 2, (v[1] + w[1]) / 2)]
    pts += list(n.crack_points) + [((s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2) for s in n.crack_edges]
    xs = [v[0] for f in n.closure for v in f.outer]
    ys = [v[1] for f in n.closure for v in f.outer]
    for i in range(7):
        for j in range(7):
            x = F(round((min(xs) + (max(xs) - min(xs)) * F(i, 6)) * 2), 2)
            y = F(round((min(ys) + (max(ys) - min(ys)) * F(j, 6)) * 2), 2)
            pts.append((x, y))
    return [p for p in dict.fromkeys(pts) if p[0].denominator <= SCALE and p[1].denominator <= SCALE]


def compare(a, b, method, category=None):
    """Checks packoracle against the reference at every probe; returns Clipper's first mismatch
    (p, exact_overlap, clipper_overlap) or None. category: "missed" (Clipper says no overlap where
    there is one), "false" (Clipper says overlap where B+p only touches or is apart), None = any."""
    n = po.nfp(a, b)
    rings = clipper_nfp(a, b, method)
    ra, rb = ref.of(a), ref.of(b)
    first = None
    for p in probes(n, a, b):
        truth = ref.interiors_overlap(ra, ref.translated(rb, p))
        assert n.overlaps(p) == truth, "packoracle wrong at p=%s for A=%r B=%r" % (p, a, b)
        c = clipper_overlaps(rings, p)
        if c != truth and first is None and category in (None, "missed" if truth else "false"):
            first = (p, truth, c)
    return first


def hole_free():
    return S.lattice_polygons(False)


pairs = st.tuples(st.one_of(S.lattice_polygons(None), S.slot_pairs(False).map(lambda t: t[0])),
                  st.one_of(hole_free(), S.slot_pairs(False).map(lambda t: t[1])))


@pytest.mark.property
@pytest.mark.parametrize("method", METHODS)
@given(ab=pairs)
def test_clipper_nfp_against_packoracle(method, ab):
    a, b = ab
    if method == "MinkowskiDiff" and a.holes:
        a = po.Polygon(a.outer)  # MinkowskiDiff takes single paths
    m = compare(a, b, method)
    n_area = sum(f.area for f in po.nfp(a, b).closure)
    c_area = clipper_area(clipper_nfp(a, b, method))
    if m is not None or n_area != c_area:
        record("clipper_nfp", method=method, A=repr(a), B=repr(b), probe=m and [str(m[0][0]), str(m[0][1])],
               exact_overlap=m and m[1], clipper_overlap=m and m[2], exact_area=str(n_area), clipper_area=str(c_area))


def _mismatch(method, category):
    def bad(ab):
        a, b = ab
        if method == "MinkowskiDiff" and a.holes:
            return False
        return compare(a, b, method, category) is not None
    return bad


@pytest.mark.property
@pytest.mark.parametrize("category", ["missed", "false"])
@pytest.mark.parametrize("method", METHODS)
def test_clipper_minimal_counterexamples(method, category):
    """Shrinks a Clipper counterexample (hypothesis.find) and prints it exactly; the exact side of
    it is re-verified by the pure-Python reference inside compare()."""
    try:
        a, b = find(pairs, _mismatch(method, category), settings=settings(max_examples=300, database=None, deadline=None))
    except Exception as e:  # hypothesis.errors.NoSuchExample: no disagreement found
        if type(e).__name__ != "NoSuchExample":
            raise
        record("clipper_nfp_minimal", method=method, category=category, result="no disagreement in 300 examples")
        return
    p, truth, c = compare(a, b, method, category)
    record("clipper_nfp_minimal", method=method, category=category, A=repr(a), B=repr(b), probe="(%s, %s)" % p,
           exact_overlap=truth, clipper_overlap=c)
    print("minimal %s counterexample: A=%r B=%r p=(%s, %s) exact overlap=%s clipper=%s" % (method, a, b, p[0], p[1], truth, c))


def load_regressions():
    if not os.path.exists(REGRESSIONS):
        return []
    with open(REGRESSIONS) as f:
        return json.load(f)


@pytest.mark.parametrize("case", load_regressions(), ids=[c["name"] for c in load_regressions()])
def test_clipper_regressions(case):
    """Saved counterexamples (expected differences): packoracle and the reference must agree on
    the exact answer; Clipper's answer is checked against the one recorded."""
    a = po.shape(case["A"])
    b = po.shape(case["B"])
    p = tuple(po.exact(x) for x in case["probe"])
    truth = ref.interiors_overlap(ref.of(a), ref.translated(ref.of(b), p))
    assert truth == case["exact_overlap"]
    assert po.nfp(a, b).overlaps(p) == truth
    assert clipper_overlaps(clipper_nfp(a, b, case["method"]), p) == case["clipper_overlap"]
