"""3D bindings (issue #9): mesh_check and certify3d against hand-derived exact values."""
import os
from fractions import Fraction as F

import pytest

import packoracle as po

FIXTURES = os.environ.get("PACKORACLE_FIXTURES", os.path.join(os.path.dirname(__file__), "..", "fixtures"))
TENTH64 = F(3602879701896397, 36028797018963968)


def cube(s):
    v = [(x, y, z) for x in (0, s) for y in (0, s) for z in (0, s)]  # index = 4x + 2y + z
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    return po.Mesh(v, faces)


def test_mesh_check_unit_cube_exact():
    r = po.mesh_check(cube(1))
    assert r.valid and r.closed and r.manifold and r.oriented and r.outward and r.genus == 0
    assert r.volume == 1 and type(r.volume) is F
    assert r.center_of_mass == (F(1, 2), F(1, 2), F(1, 2))
    assert r.bbox == ((0, 0, 0), (1, 1, 1)) and r.error is None


def test_mesh_check_float_cube_is_its_binary64_value():
    r = po.mesh_check(cube(0.1))
    assert r.volume == TENTH64 ** 3
    r = po.mesh_check(cube("0.1"))
    assert r.volume == F(1, 1000)


def test_mesh_check_invalid_mesh_reports_a_typed_error():
    m = cube(1)
    open_mesh = po.Mesh(m.vertices, m.faces[:-1])
    r = po.mesh_check(open_mesh)
    assert not r.valid and not r.closed and r.boundary_edges == 3
    assert isinstance(r.error, po.MeshError) and r.error.code == "mesh_open"


def test_mesh_read_errors_are_raised():
    with pytest.raises(po.NumberError) as e:
        po.mesh_check(os.path.join(FIXTURES, "geom3d", "bad_number.obj"))
    assert e.value.code == "bad_number"
    with pytest.raises(po.MeshError) as e:
        po.mesh_check(os.path.join(FIXTURES, "geom3d", "bad_index.obj"))
    assert e.value.code == "mesh_syntax"
    with pytest.raises(po.IoError):
        po.mesh_check("/nonexistent.obj")


def test_mesh_file_and_text():
    path = os.path.join(FIXTURES, "geom3d", "cube.obj")
    r = po.mesh_check(path)
    with open(path) as f:
        r2 = po.mesh_check(f.read(), format="obj")
    assert r.valid and r.volume == r2.volume


def test_certify3d_touching_and_overlap_scenes():
    cli = os.environ.get("PACKORACLE_CLI")
    for name in ("touching.json", "overlap.json"):
        path = os.path.join(FIXTURES, "scene3d", name)
        rep = po.certify3d(path)
        assert isinstance(rep, po.Certify3dReport)
        if name == "touching.json":
            assert any(p.relation == po.PairRelation.touching for p in rep.pairs)
        else:
            assert not rep.feasible
            ov = [p for p in rep.pairs if p.relation == po.PairRelation.overlap]
            assert ov and ov[0].intersection_volume > 0 and ov[0].witness is not None
        if cli:
            import subprocess
            out = subprocess.run([cli, "certify3d", path], capture_output=True, text=True)
            assert out.stdout == rep.to_json()
