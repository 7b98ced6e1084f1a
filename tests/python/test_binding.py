"""Tests of the binding itself (issue #9 item 5) against hand-derived exact values."""
import decimal
import json
import os
import pickle
import subprocess
import threading
import time
from fractions import Fraction as F

import pytest

import packoracle as po
import exact_ref as ref

FIXTURES = os.environ.get("PACKORACLE_FIXTURES", os.path.join(os.path.dirname(__file__), "..", "fixtures"))
CLI2D = os.path.join(FIXTURES, "cli2d")
SQ = [(0, 0), (1, 0), (1, 1), (0, 1)]
TENTH64 = F(3602879701896397, 36028797018963968)  # the binary64 value of 0.1 (hand-derived: round(2^55/10)/2^55)


def square(s, at=(0, 0)):
    x, y = at
    return po.Polygon([(x, y), (x + s, y), (x + s, y + s), (x, y + s)])


def is_exact(v):
    return type(v) is F


# --- numbers -------------------------------------------------------------------------------------
def test_number_inputs_are_exact():
    assert po.exact(0.1) == TENTH64
    assert TENTH64 == F(*(0.1).as_integer_ratio())  # second derivation of the constant
    assert po.exact("0.1") == F(1, 10)
    assert po.exact("3/7") == F(3, 7)
    assert po.exact(F(-6, 4)) == F(-3, 2)
    assert po.exact(decimal.Decimal("0.1")) == F(1, 10)
    assert po.exact(12) == 12 and is_exact(po.exact(12))
    assert po.exact("-12.5e-3") == F(-1, 80)
    # binary32 / binary64 models (values from docs/formats.md)
    assert po.exact("0.3", "binary32") == F(5033165, 16777216)
    assert po.exact("0.1", "binary64") == TENTH64


def test_float_square_gives_its_binary64_value():
    a = po.Polygon([(0, 0), (0.1, 0), (0.1, 0.1), (0, 0.1)])
    assert a.outer[1] == (TENTH64, 0)
    assert a.area == TENTH64 * TENTH64 and is_exact(a.area)
    n = po.nfp(a, {"outer": [[0, 0], ["0.1", 0], ["0.1", "0.1"], [0, "0.1"]]})
    (c,) = n.closure
    assert sorted(c.outer) == sorted([(-F(1, 10), -F(1, 10)), (TENTH64, -F(1, 10)), (TENTH64, TENTH64), (-F(1, 10), TENTH64)])


def test_bad_numbers_are_typed_errors():
    for bad in ["x", "1/0", "nan", "0x10"]:
        with pytest.raises(po.NumberError) as e:
            po.exact(bad)
        assert e.value.code == "bad_number"
    with pytest.raises(po.NumberError) as e:
        po.Polygon([(0, 0), (float("nan"), 0), (1, 1)])
    assert e.value.code == "bad_number"
    with pytest.raises(po.NumberError) as e:
        po.exact(10 ** 16)
    assert e.value.code == "number_too_large"
    with pytest.raises(TypeError):
        po.exact(True)


# --- nfp / ifp / feasible --------------------------------------------------------------------------
def test_nfp_of_two_unit_squares_is_the_2x2_square():
    n = po.nfp(SQ, SQ)
    assert len(n.closure) == 1 and not n.crack_edges and not n.crack_points
    c = n.closure[0]
    assert c.outer == [(-1, -1), (1, -1), (1, 1), (-1, 1)] and c.holes == []
    assert all(is_exact(x) for v in c.outer for x in v)
    assert c.area == 4
    assert n.overlaps((0, 0)) and n.overlaps((F(99, 100), 0))
    assert not n.overlaps((1, 0)) and not n.overlaps((1, 1)) and not n.overlaps((2, 0))


def test_nfp_slot_crack_from_the_cli_fixture_files():
    n = po.nfp(os.path.join(CLI2D, "slot_fixed.json"), os.path.join(CLI2D, "slot_moving.json"))
    tenth3 = F(3, 10)
    assert n.closure[0].outer == [(-tenth3, -tenth3), (F(9, 10), -tenth3), (F(9, 10), F(9, 10)), (-tenth3, F(9, 10))]
    assert [(s.a, s.b) for s in n.crack_edges] == [((tenth3, tenth3), (tenth3, F(9, 10)))]
    assert not n.overlaps((tenth3, F(1, 2)))          # on the crack: the square touches both walls
    assert n.overlaps((tenth3 + F(1, 10**9), F(1, 2)))


def test_ifp_exact_fit_is_a_point():
    r = po.ifp(os.path.join(CLI2D, "l_sheet.json"), os.path.join(CLI2D, "l_part_translated.json"))
    assert r.faces == [] and r.edges == [] and r.points == [(-1, -2)]
    assert r.contains((-1, -2)) and not r.contains((-1, F(-19, 10)))
    assert not po.ifp(SQ, square(2))  # does not fit: empty region


def test_feasible_pocket_decimal_and_binary64():
    res = po.feasible(os.path.join(CLI2D, "pocket_problem.json"))
    assert res.feasible.points == [(F(3, 10), F(1, 10))] and res.bottom_left == (F(3, 10), F(1, 10))
    assert res.dimension == 0 and res.exact and res.decided
    res64 = po.feasible(os.path.join(CLI2D, "pocket_problem.json"), numbers="binary64")
    assert res64.feasible.empty() and res64.bottom_left is None


def test_feasible_keywords_equal_document():
    doc = {"sheet": {"outer": [[0, 0], [3, 0], [3, 1], [0, 1]]}, "moving": {"outer": SQ}}
    a = po.feasible(doc)
    b = po.feasible(sheet=[(0, 0), (3, 0), (3, 1), (0, 1)], moving=po.Polygon(SQ))
    assert a.feasible.edges == b.feasible.edges == [po.Segment((0, 0), (2, 0))]
    assert a.bottom_left == (0, 0) and a.dimension == 1


# --- certify -------------------------------------------------------------------------------------
def pair_layout(offset):
    return po.Layout(sheet=square(10, (-5, -5)), items=[po.Item("a", SQ), po.Item("b", SQ)],
                     placements=[po.Placement("a"), po.Placement("b", offset)])


def test_certify_touching_pair_is_feasible():
    r = po.certify(pair_layout((1, 0)))
    assert r.verdict == po.Verdict.feasible
    assert r.overlapping_pairs == 0 and r.touching_pairs == 1 and r.violations == []
    assert r.metrics.placed_area == 2 and r.metrics.container_area == 100 and r.metrics.utilization == F(1, 50)


def test_certify_overlapping_pair_has_a_verified_witness():
    r = po.certify(pair_layout((F(1, 2), F(1, 3))))
    assert r.verdict == po.Verdict.infeasible and r.overlapping_pairs == 1
    (v,) = r.violations
    assert isinstance(v, po.OverlapViolation) and v.kind == "overlap" and v.items == [0, 1]
    assert v.area == F(1, 2) * F(2, 3)  # hand-derived: the overlap is [1/2,1] x [1/3,1]
    w = v.witness
    assert all(is_exact(x) for x in w)
    a, b = ref.of(([tuple(p) for p in SQ], [])), ref.translated(ref.of((SQ, [])), (F(1, 2), F(1, 3)))
    assert ref.locate(w, a) == "inside" and ref.locate(w, b) == "inside"
    assert r.checks.overlap == po.CheckStatus.fail


def test_certify_dict_layout_file_and_cli_agree_byte_for_byte(tmp_path):
    layout = pair_layout((F(1, 2), 0))
    p = tmp_path / "pair.json"
    p.write_text(po.document_text(layout))
    r_obj = po.certify(layout)
    r_file = po.certify(str(p))
    assert r_obj.verdict == r_file.verdict == po.Verdict.infeasible
    assert r_file.layout_name == "pair"
    cli = os.environ.get("PACKORACLE_CLI")
    if cli:
        out = subprocess.run([cli, "certify", str(p)], capture_output=True, text=True)
        assert out.returncode == 1
        assert out.stdout == r_file.to_json()


def test_certify_options_and_frahan_layouts():
    r = po.certify(pair_layout((1, 0)), touching="forbidden")
    assert r.verdict == po.Verdict.infeasible and isinstance(r.violations[0], po.TouchingViolation)
    r = po.certify(pair_layout((F(3, 2), 0)), spacing="1/2")
    assert r.verdict == po.Verdict.feasible and r.options.spacing == F(1, 2)
    r = po.certify(pair_layout((F(3, 2), 0)), spacing=0.6)
    assert r.verdict == po.Verdict.infeasible and r.options.spacing == F(*(0.6).as_integer_ratio())
    frahan = os.path.join(FIXTURES, "certify2d", "frahan_mini.json")
    reports = po.certify_all(frahan)
    assert len(reports) >= 1
    if len(reports) > 1:
        with pytest.raises(po.InvalidArgument):
            po.certify(frahan)


# --- errors --------------------------------------------------------------------------------------
def test_typed_errors_with_code_item_vertex():
    bow = [(0, 0), (3, 3), (3, 0), (0, 2)]
    with pytest.raises(po.ShapeError) as e:
        po.nfp(SQ, bow)
    assert e.value.code == "self_intersection" and e.value.item == 1 and isinstance(e.value, po.InvalidInput)
    with pytest.raises(po.ShapeError) as e:
        po.ifp(bow, SQ)
    assert e.value.item == -1
    with pytest.raises(po.DocumentError) as e:
        po.nfp({"outer": SQ, "colour": "red"}, SQ)
    assert e.value.code == "unknown_key"
    with pytest.raises(po.IoError) as e:
        po.nfp("/nonexistent/shape.json", SQ)
    assert e.value.code == "io_error"
    with pytest.raises(po.NumberError) as e:
        po.nfp({"outer": [[0, 0], [1, "1e"], [0, 1]]}, SQ)
    assert e.value.code == "bad_number" and e.value.vertex == 1 and e.value.item == 0
    with pytest.raises(po.DocumentError) as e:
        po.feasible({"sheet": {"outer": SQ}})
    assert e.value.code == "missing_key"
    with pytest.raises(po.InvalidArgument):
        po.feasible(sheet=SQ, moving=SQ, clearance=-1)
    with pytest.raises(po.InvalidArgument):
        po.nfp(SQ, SQ, numbers="binary16")
    assert issubclass(po.ResourceLimit, po.Undecided) and not issubclass(po.Undecided, po.InvalidInput)


# --- objects, GIL --------------------------------------------------------------------------------
def test_polygon_object_roundtrips():
    p = po.Polygon([(0, 0), (0, 4), (4, 4), (4, 0)], [[(1, 1), (2, 1), (2, 2), (1, 2)]])
    assert sorted(p.outer) == [(0, 0), (0, 4), (4, 0), (4, 4)] and ref.signed_area2(p.outer) > 0  # CCW
    assert ref.signed_area2(p.holes[0]) < 0  # CW
    assert p.area == 15
    assert pickle.loads(pickle.dumps(p)) == p
    assert po.Polygon(**{k: v for k, v in p.to_doc().items()}) == p
    assert json.loads(po.document_text(p)) == {"outer": [list(v) for v in p.outer], "holes": [[list(v) for v in p.holes[0]]]}


def test_gil_is_released_during_kernels():
    # A big NFP takes a while; another Python thread must make progress during the call. A star
    # (radius 1000 / 750 alternating: non-convex, so no convex fast path; ~0.4 s on an idle machine).
    import math
    ring = [(round((1000 - 250 * (k % 2)) * math.cos(2 * math.pi * k / 80)),
             round((1000 - 250 * (k % 2)) * math.sin(2 * math.pi * k / 80))) for k in range(80)]
    a = po.Polygon(ring)
    ticks = [0]
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            ticks[0] += 1

    t = threading.Thread(target=spin)
    t.start()
    try:
        time.sleep(0.05)
        t0 = time.perf_counter()
        before = ticks[0]
        po.nfp(a, a)
        during = ticks[0] - before
        elapsed = time.perf_counter() - t0
    finally:
        stop.set()
        t.join()
    assert elapsed > 0.05, "kernel too fast to observe (%.3f s)" % elapsed
    assert during > 1000, "the other thread was blocked: GIL held (%d ticks in %.3f s)" % (during, elapsed)


def test_2d_documents_equal_the_cli_byte_for_byte():
    cli = os.environ.get("PACKORACLE_CLI")
    if not cli:
        pytest.skip("PACKORACLE_CLI not set")
    f = lambda n: os.path.join(CLI2D, n)
    cases = [(["nfp", f("slot_fixed.json"), f("slot_moving.json")], po.nfp(f("slot_fixed.json"), f("slot_moving.json"))),
             (["ifp", f("l_sheet.json"), f("l_part_translated.json")], po.ifp(f("l_sheet.json"), f("l_part_translated.json"))),
             (["feasible", f("corridor_problem.json")], po.feasible(f("corridor_problem.json"))),
             (["feasible", f("pocket_problem.json"), "--numbers", "binary64"],
              po.feasible(f("pocket_problem.json"), numbers="binary64"))]
    for args, result in cases:
        out = subprocess.run([cli] + args, capture_output=True, text=True)
        assert out.stdout == result.to_json(), args
