"""packoracle.nest / settle / stability (issue #9, "the later nest/settle/stability").

Oracles: hand-derived exact values (a strip nest whose bottom-left placements and strip length
follow by hand, a cube dropped by exactly 5/2, static equilibrium of a block: Σ forces = its
weight), the CLI's own stdout (byte identity of to_json()), typed errors for bad input.
"""
import decimal
import json
import os
import subprocess
import sys
import threading
import time
from fractions import Fraction as F

import pytest

import packoracle as po

FIXTURES = os.environ.get("PACKORACLE_FIXTURES", os.path.join(os.path.dirname(__file__), "..", "fixtures"))
NEST = os.path.join(FIXTURES, "nest")
SETTLE = os.path.join(FIXTURES, "settle")
CLI = os.environ.get("PACKORACLE_CLI")


def strip_instance(demand=4):
    # rectangles 5/2 x 1/2 (orientation 0 only) in a strip of height 1, rule xy (min x, then y)
    return {"name": "hand", "strip_height": 1,
            "items": [{"id": 0, "demand": demand, "allowed_orientations": [0.0],
                       "shape": {"type": "rectangle", "data": {"x_min": 0, "y_min": 0, "width": F(5, 2), "height": "0.5"}}}]}


def test_strip_nest_hand_derived():
    # Bottom-left fill with min x first: (0,0), (0,1/2) fill the first column, then (5/2,0), (5/2,1/2).
    # Strip length 5, density 4·(5/4) / (5·1) = 1.
    r = po.nest(strip_instance())
    assert isinstance(r, po.NestResult) and r.kind == po.LayoutKind.strip and r.rule == po.NestRule.xy
    assert [p.translation for p in r.placements] == [(0, 0), (0, F(1, 2)), (F(5, 2), 0), (F(5, 2), F(1, 2))]
    assert all(type(c) is F for p in r.placements for c in p.translation)
    assert r.strip_length == 5 and type(r.strip_length) is F
    assert r.strip_height == 1 and r.density == 1
    assert r.placed_area == 5 and r.complete and r.unplaced == []
    assert r.report.verdict == po.Verdict.feasible
    assert r.placements[0].placed.area == F(5, 4)
    # five parts: the fifth opens a third column, length 15/2, density 25/4 / (15/2) = 5/6
    r5 = po.nest(strip_instance(5))
    assert r5.strip_length == F(15, 2) and r5.density == F(5, 6)


def test_nest_options_echo_and_spacing():
    # spacing 1/2 between parts: columns at x = 0 and 3 (5/2 + 1/2), and only one part per column
    # fits in height 1 (1/2 + 1/2 + 1/2 > 1): four columns, x = 0, 3, 6, 9; length 9 + 5/2 = 23/2
    r = po.nest(strip_instance(), spacing="1/2")
    assert r.options.spacing == F(1, 2)
    assert [p.translation for p in r.placements] == [(0, 0), (3, 0), (6, 0), (9, 0)]
    assert r.strip_length == F(23, 2)


def test_sheet_nest_of_a_layout_object():
    # a typed Layout in: sheet 4 x 2, three 2 x 1 parts, rule yx (min y, then x): (0,0), (2,0), (0,1);
    # utilization 6/8
    lay = po.Layout(items=[po.Item(0, [(0, 0), (2, 0), (2, 1), (0, 1)], demand=3)], placements=[],
                    sheet=[(0, 0), (4, 0), (4, 2), (0, 2)])
    r = po.nest(lay)
    assert r.kind == po.LayoutKind.sheet and r.rule == po.NestRule.yx
    assert [p.translation for p in r.placements] == [(0, 0), (2, 0), (0, 1)]
    assert r.utilization == F(3, 4) and r.strip_length is None
    assert json.loads(r.layout_document())["placements"]  # what `nest -o` writes
    assert po.certify(json.loads(r.layout_document())).verdict == po.Verdict.feasible


@pytest.mark.parametrize("name", sorted(os.listdir(NEST)))
def test_nest_to_json_is_the_cli_stdout(name):
    path = os.path.join(NEST, name)
    r = po.nest(path)
    assert r.report.verdict == po.Verdict.feasible
    with open(path) as f:
        doc = json.load(f, parse_float=decimal.Decimal)  # a Python float is its binary64 value (docs/python.md)
    r_doc = po.nest(doc, source=path)  # the dict read by the same reader: the same document
    assert r_doc.to_json() == r.to_json()
    if not CLI:
        pytest.skip("PACKORACLE_CLI not set")
    out = subprocess.run([CLI, "nest", path, "--quiet"], capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stderr
    assert out.stdout == r.to_json()


def test_nest_typed_errors():
    with pytest.raises(po.InvalidArgument) as e:
        po.nest({"something": 1})
    assert e.value.code == "invalid_argument"
    with pytest.raises(po.IoError):
        po.nest(os.path.join(NEST, "no_such_file.json"))
    with pytest.raises(po.InvalidArgument):
        po.nest(strip_instance(), rule="zz")
    with pytest.raises(po.NumberError):
        po.nest(strip_instance(), spacing="nan")


def test_nest_boundary_mode_tolerance_hand_derived():
    # docs/nest.md §9, the fixture of tests/cli/nest.case.sh: the bar's top edge is recessed 1/10
    # between its feet. By hand: tau = 0.1 (read as 1/10) counts the recess, contact 9 >= kappa·per(B)
    # = 51/20 + sqrt(17)/2 ~ 4.61: placed by the rim rule; tau = 0.05: contact 3, a bottom-left fallback.
    path = os.path.join(NEST, "sheet_recess.frahan.json")
    r = po.nest(path, mode="boundary", tolerance="0.1")
    assert r.options.mode == po.NestMode.boundary and r.options.tolerance == F(1, 10)
    assert r.options.kappa == F(1, 4)
    assert [p.by_boundary for p in r.placements] == [True] and r.stats.boundary_placements == 1
    assert r.report.verdict == po.Verdict.feasible
    r2 = po.nest(path, mode="boundary", tolerance=F(1, 20))
    assert [p.by_boundary for p in r2.placements] == [False] and r2.stats.boundary_fallbacks == 1
    # kappa 0 accepts any contact: the tau = 1/20 contact 3 is now enough
    r3 = po.nest(path, mode="boundary", tolerance="1/20", kappa=0)
    assert [p.by_boundary for p in r3.placements] == [True]
    assert po.nest(path).options.tolerance is None  # not given: not echoed
    if CLI:
        for opts, res in (([], r), (["--tolerance", "0.05"], r2), (["--tolerance", "1/20", "--kappa", "0"], r3)):
            if not opts:
                opts = ["--tolerance", "0.1"]
            out = subprocess.run([CLI, "nest", path, "--mode", "boundary", *opts, "--quiet"], capture_output=True,
                                 text=True)
            assert out.returncode in (0, 1), out.stderr
            assert out.stdout == res.to_json()
    with pytest.raises(po.InvalidArgument):
        po.nest(path, tolerance="1/10")  # tolerance outside boundary mode
    with pytest.raises(po.InvalidArgument):
        po.nest(path, mode="boundary", tolerance="-1/10")
    with pytest.raises(po.InvalidArgument):
        po.nest(path, mode="boundary", kappa=-1)
    with pytest.raises(po.InvalidArgument):
        po.nest(path, mode="rim")


def cube_scene(z):
    return {"container": {"box": {"min": [0, 0, 0], "max": [4, 4, 10]}},
            "stones": [{"id": "c", "mesh": "cube.off", "pose": {"translation": [1, 1, z]}}]}


def test_settle_cube_drops_exactly():
    r = po.settle(cube_scene("5/2"), base_dir=SETTLE)
    assert isinstance(r, po.SettleReport) and r.fixpoint
    (s,) = r.stones
    assert s.drop == F(5, 2) and type(s.drop) is F
    assert s.translation == (1, 1, 0) and s.final_drop == 0 and s.overlapping is None
    floor = [c for c in r.contacts if c.other == po.ContactOther.floor]
    assert len(floor) == 1 and floor[0].kind == po.ContactKind.polygon
    assert sorted(floor[0].points) == sorted((x, y, 0) for x in (1, 2) for y in (1, 2))
    n = floor[0].normal
    assert n[0] == 0 and n[1] == 0 and n[2] > 0
    settled = json.loads(r.scene_document())
    assert [F(str(v)) if not isinstance(v, str) else F(v) for v in settled["stones"][0]["pose"]["translation"]] == [1, 1, 0]
    # a float height means its binary64 value: 0.1 drops by exactly 3602879701896397/2^55
    r = po.settle(cube_scene(0.1), base_dir=SETTLE)
    assert r.stones[0].drop == F(3602879701896397, 36028797018963968)


def test_settle_stack_hand_derived():
    # two unit cubes at z = 3 and z = 7/2 + ... : the lower falls 3, the upper lands on it
    scene = {"container": {"box": {"min": [0, 0, 0], "max": [4, 4, 10]}},
             "stones": [{"id": "low", "mesh": "cube.off", "pose": {"translation": [0, 0, 3]}},
                        {"id": "high", "mesh": "cube.off", "pose": {"translation": [0, 0, "11/2"]}}]}
    r = po.settle(scene, base_dir=SETTLE)
    assert r.fixpoint
    assert [s.drop for s in r.stones] == [3, F(9, 2)]
    assert [s.translation[2] for s in r.stones] == [0, 1]


@pytest.mark.parametrize("name", sorted(n for n in os.listdir(SETTLE) if n.endswith(".json")))
def test_settle_to_json_is_the_cli_stdout(name):
    path = os.path.join(SETTLE, name)
    r = po.settle(path)
    if not CLI:
        pytest.skip("PACKORACLE_CLI not set")
    out = subprocess.run([CLI, "settle", path], capture_output=True, text=True)
    assert out.returncode in (0, 1, 4), out.stderr
    assert out.stdout == r.to_json()
    assert (out.returncode == 4) == (not r.fixpoint)


def test_settle_typed_errors():
    with pytest.raises(po.InvalidArgument):
        po.settle(cube_scene(1), base_dir=SETTLE, order="random")
    with pytest.raises(po.IoError):
        po.settle(cube_scene(1), base_dir=os.path.join(SETTLE, "missing_dir"))
    with pytest.raises(po.DocumentError):
        po.settle({"stones": [], "bogus": 1}, base_dir=SETTLE)


def _ticks_during(call):
    # the spinning thread records when it runs; a kernel holding the GIL would leave one gap as long
    # as the kernel (the Python prelude of the call switches threads every 5 ms, so a tick count
    # alone cannot tell)
    stamps = []
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    try:
        time.sleep(0.05)
        t0 = time.perf_counter()
        call()
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    inside = [x for x in stamps if t0 <= x <= t1]
    gaps = [b - a for a, b in zip([t0] + inside, inside + [t1])]
    elapsed = t1 - t0
    assert elapsed > 0.1, "kernel too fast to observe (%.3f s)" % elapsed
    assert max(gaps) < elapsed / 2, "the other thread was blocked %.3f s of %.3f s: GIL held" % (max(gaps), elapsed)


def test_gil_released_during_nest_and_settle():
    # one long kernel call each (~0.3 s idle): another Python thread must run meanwhile
    l_shape = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [0, 2]]
    inst = {"name": "gil", "strip_height": 4,
            "items": [{"id": 0, "demand": 30, "allowed_orientations": [0.0, 90.0],
                       "shape": {"type": "simple_polygon", "data": l_shape}}]}
    _ticks_during(lambda: po.nest(inst))
    tower = {"container": {"box": {"min": [0, 0, 0], "max": [10, 10, 100]}},
             "stones": [{"id": str(i), "mesh": "cube.off", "pose": {"translation": [F(i % 3, 2), 0, 2 * i + 1]}}
                        for i in range(25)]}
    holder = []
    _ticks_during(lambda: holder.append(po.settle(tower, base_dir=SETTLE)))
    # hand-derived: x ranges [0,1], [1/2,3/2], [1,2], ...: stone 1 lands on 0 (z 1); 2 and 3 both
    # overlap stone 1 in x only (2 touches 0 at x = 1 only): both land on it at z = 2
    assert [s.translation[2] for s in holder[0].stones][:4] == [0, 1, 2, 2]


def test_stability_typed_errors():
    # validated before any LP is solved
    with pytest.raises(po.InvalidArgument):
        po.stability(cube_scene(0), friction=-1, base_dir=SETTLE)
    with pytest.raises(po.InvalidArgument):
        po.stability(cube_scene(0), friction="1/2", density=0, base_dir=SETTLE)
    with pytest.raises(po.InvalidArgument):
        po.stability(cube_scene(0), friction="1/2", fixed=["nobody"], base_dir=SETTLE)
    with pytest.raises(po.NumberError):
        po.stability(cube_scene(0), friction="inf", base_dir=SETTLE)


# A child interpreter runs each check, so a crash in the LP fails the test instead of killing pytest.
_CHILD = r"""
import json, sys
from fractions import Fraction as F
import packoracle as po
scene = json.loads(sys.argv[1]) if sys.argv[1].startswith("{") else sys.argv[1]
r = po.stability(scene, friction="1/2", base_dir=sys.argv[2])
pts = [[[str(c) for c in p] for p in r.contacts[k].points] for k in range(len(r.contacts))]
out = {"verdict": r.verdict.name, "forces": [[[str(c) for c in p] for p in f] for f in r.forces], "points": pts,
       "mass": str(r.stones[0].mass), "com": [str(c) for c in r.stones[0].com],
       "exact": all(type(x) is F for x in r.inscribed.lambda_) and type(r.mu_in_sq) is F}
print(json.dumps(out))
"""


def _stability_child(scene, base_dir):
    p = subprocess.run([sys.executable, "-c", _CHILD, scene, base_dir], capture_output=True, text=True, env=os.environ)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def _check_equilibrium(out, mass):
    # static equilibrium of one free body under gravity (0, 0, -mass), independent of the LP:
    # the contact forces sum to (0, 0, mass) and their torques about the centre of mass cancel
    com = [F(c) for c in out["com"]]
    forces = [[F(c) for c in f] for fs in out["forces"] for f in fs]
    points = [[F(c) for c in p] for ps in out["points"] for p in ps]
    assert len(forces) == len(points) > 0
    assert [sum(f[i] for f in forces) for i in range(3)] == [0, 0, mass]
    torque = [0, 0, 0]
    for p, f in zip(points, forces):
        r = [p[i] - com[i] for i in range(3)]
        torque = [torque[0] + r[1] * f[2] - r[2] * f[1], torque[1] + r[2] * f[0] - r[0] * f[2],
                  torque[2] + r[0] * f[1] - r[1] * f[0]]
    assert torque == [0, 0, 0]


def test_stability_block_on_floor_admissible():
    out = _stability_child(json.dumps(cube_scene(0)), SETTLE)
    assert out["verdict"] == "admissible" and out["exact"]
    assert F(out["mass"]) == 1 and [F(c) for c in out["com"]] == [F(3, 2), F(3, 2), F(1, 2)]
    _check_equilibrium(out, 1)


def test_stability_tetra_on_floor_balances():
    path = os.path.join(SETTLE, "point.json")
    out = _stability_child(path, SETTLE)
    assert out["verdict"] == "admissible" and out["exact"]
    volume = po.mesh_check(os.path.join(SETTLE, "tetra_apex.off")).volume  # density 1: mass = volume
    assert F(out["mass"]) == volume
    _check_equilibrium(out, volume)


@pytest.mark.parametrize("name", ["stack2.json", "overhang_1_2.json", "point.json"])
def test_stability_to_json_is_the_cli_stdout(name):
    if not CLI:
        pytest.skip("PACKORACLE_CLI not set")
    path = os.path.join(SETTLE, name)
    code = ("import sys, packoracle as po; sys.stdout.write(po.stability(sys.argv[1], friction='1/2').to_json())")
    p = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True, env=os.environ)
    out = subprocess.run([CLI, "stability", path, "--friction", "1/2"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert out.stdout == p.stdout  # byte-identical: the document holds no wall times


# Per-stone verdicts as typed values (stone_verdicts[k] belongs to stones[free_stones[k]]).
_CHILD_LOCAL = r"""
import json, sys
import packoracle as po
r = po.stability(sys.argv[1], friction="1/2")
out = {"pile": r.verdict.name, "farkas_stones": [r.stones[i].id for i in r.farkas_stones], "stones": {}}
for k, i in enumerate(r.free_stones):
    v = r.stone_verdicts[k]
    s = r.stones[i]
    out["stones"][s.id] = {
        "verdict": v.verdict.name, "from_pile": v.from_pile, "com": [str(c) for c in s.com], "mass": str(s.mass),
        "forces": [[str(c) for c in f.force] for f in v.forces],
        "points": [[str(c) for c in r.contacts[f.contact].points[f.point]] for f in v.forces],
        "farkas": [str(c) for c in v.farkas],
        "contact_points": [[str(x) for x in q] for c in r.contacts
                           if c.a == i or (c.other.name == "stone" and c.b == i) for q in c.points]}
print(json.dumps(out))
"""


def test_stability_per_stone_verdicts_typed():
    # overhang by 10⁻⁹: the top's centre of mass is past the base's edge, so the top cannot stand
    # even with the base held fixed (local Farkas); the base, with the top held fixed, balances.
    path = os.path.join(SETTLE, "overhang_500000001_1000000000.json")
    p = subprocess.run([sys.executable, "-c", _CHILD_LOCAL, path], capture_output=True, text=True, env=os.environ)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["pile"] == "not_admissible" and out["farkas_stones"] == ["top"]
    base, top = out["stones"]["base"], out["stones"]["top"]
    assert base["verdict"] == "admissible" and not base["from_pile"]
    _check_equilibrium({"com": base["com"], "forces": [base["forces"]], "points": [base["points"]]}, F(base["mass"]))
    # the top's certificate y, checked by hand (docs/stability.md): −y = (v, ω) is a virtual motion
    # about its COM on which gravity (0, 0, −m) does positive work (v_z < 0) while no point of its
    # contact with the base moves into the base (upward velocity v + ω × (p − com) ≥ 0 there)
    assert top["verdict"] == "not_admissible" and len(top["farkas"]) == 6
    v, w = [-F(c) for c in top["farkas"][:3]], [-F(c) for c in top["farkas"][3:]]
    com = [F(c) for c in top["com"]]
    assert v[2] < 0
    pts = [[F(c) for c in q] for q in top["contact_points"]]
    assert len(pts) > 0
    for q in pts:
        r = [q[i] - com[i] for i in range(3)]
        assert v[2] + w[0] * r[1] - w[1] * r[0] >= 0
