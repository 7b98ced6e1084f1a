"""3D functions of packoracle (issue #4 / #9): mesh_check and certify3d."""
import os

from . import _core
from ._core import (Mesh, MeshReport, PairRelation, DropEvent, StoneResult, PairResult, Metrics3d,  # noqa: F401
                    Certify3dReport, Certify3dCounts)
from ._documents import dumps

__all__ = ["Mesh", "MeshReport", "PairRelation", "DropEvent", "StoneResult", "PairResult", "Metrics3d",
           "Certify3dReport", "Certify3dCounts", "mesh", "mesh_check", "certify3d"]


def mesh(x, numbers="decimal", format=None):
    """A Mesh from a Mesh, a mesh file path (.obj .ply .off .stl), a dict {"vertices": [[x,y,z]...],
    "faces": [[i,j,k]...]}, or mesh file text with format= "obj" | "ply" | "off" | "stl"."""
    if isinstance(x, Mesh):
        return x
    if isinstance(x, dict):
        return Mesh([tuple(v) for v in x["vertices"]], [tuple(f) for f in x["faces"]])
    if format is not None:
        return _core._read_mesh_text(x if isinstance(x, str) else x.decode("latin-1"), format, "<mesh>", numbers)
    if isinstance(x, (str, bytes, os.PathLike)):
        return _core._read_mesh_file(os.fsdecode(x), numbers)
    raise TypeError("a mesh is a packoracle.Mesh, a mesh file path, a dict or mesh text with format=")


def mesh_check(x, require_simple=False, numbers="decimal", format=None):
    """Validity and exact mass properties of a triangle mesh (docs/geom3d.md) as a MeshReport:
    report.valid, .volume (Fraction), .center_of_mass, .genus, ... and report.error (the first
    failed check as a typed packoracle.errors value, not raised). A mesh that cannot be READ
    (syntax, I/O) raises MeshError / IoError."""
    return _core._mesh_check(mesh(x, numbers, format), bool(require_simple))


def certify3d(scene, base_dir=None, numbers="decimal", jobs=1):
    """Certifies a 3D stone packing (docs/certify3d.md) as a Certify3dReport. ``scene``: a scene
    file path, or a scene dict whose relative mesh paths are relative to base_dir (default: the
    current directory)."""
    if isinstance(scene, (str, bytes, os.PathLike)):
        return _core._certify3d_file(os.fsdecode(scene), numbers, int(jobs))
    if isinstance(scene, dict):
        return _core._certify3d_doc(dumps(scene), os.fsdecode(base_dir) if base_dir else os.getcwd(), numbers, int(jobs))
    raise TypeError("a scene is a file path or a scene dict")
