"""packoracle: the exact-arithmetic reference oracle for 2D nesting and 3D packing, from Python.

Issue #9, docs/python.md. Exact values come back as ``fractions.Fraction`` (never float); points
as tuples of Fraction. Inputs accept Fraction, int, decimal/fraction strings ("0.1" = 1/10,
"3/7"), Decimal, and floats, where a float means its exact binary64 value (0.1 is
3602879701896397/36028797018963968). Shapes, layouts and scenes are the dict documents the CLI
reads (docs/formats.md), file paths where the CLI takes files, or typed objects (Polygon, Layout).
Errors are typed (packoracle.errors). Kernels run with the GIL released.
"""
import os as _os

from . import errors
from .errors import (Error, InvalidInput, IoError, DocumentError, NumberError, ShapeError, MeshError,
                     InvalidArgument, Undecided, ResourceLimit, InternalError)
from . import _core
from ._core import (Polygon, Segment, Region, Nfp, FeasibleResult, Verdict, CheckStatus, DemandRule, Touching,
                    NumberModel, UndecidedCheck, Enclosure, Report, Checks, Metrics, StripMetrics, ClaimCheck,
                    CertifyOptions, Figure, UndecidedRecord, InexactRotation, DemandViolation, StockViolation,
                    OrientationViolation, OutsideViolation, HoleViolation, ZoneViolation, MarginViolation,
                    OverlapViolation, TouchingViolation, ClearanceViolation, intersection, union, difference,
                    intersection_area, union_area, total_area, locate, interiors_overlap, touch, intersects,
                    contains, clearance2, interior_point)
from ._documents import dumps as document_text, exact_text
from .layouts import Layout, Item, Placement

__version__ = _core.version
NUMBER_MODELS = ("decimal", "binary64", "binary32")


def exact(x, numbers="decimal"):
    """The exact value of a number input (Fraction, int, str, float, Decimal) as a Fraction, read
    under ``numbers`` (decimal = as given; binary64 / binary32 = rounded to that float format)."""
    return _core._apply_numbers(x, numbers)


# --- inputs --------------------------------------------------------------------------------------
def _document_source(x, what):
    """(json_text, source_name) of a document given as a dict / typed object, else None."""
    if isinstance(x, dict) or hasattr(x, "to_doc"):
        return document_text(x), "<%s>" % what
    return None


def shape(x, numbers="decimal", item=None, where="shape"):
    """A validated Polygon from a Polygon, a shape dict {"outer", "holes"}, a ring (sequence of
    points) or a shape file path. ``item`` is the error document's item number."""
    if isinstance(x, Polygon):
        return _core._with_numbers(x, numbers, item)
    if isinstance(x, dict):
        return _core._read_shape_json(document_text(x), numbers, item, where)
    if isinstance(x, (str, bytes, _os.PathLike)):
        return _core._read_shape_file(_os.fsdecode(x), numbers, item)
    if isinstance(x, (list, tuple)):
        return _core._read_shape_json(document_text({"outer": x}), numbers, item, where)
    raise TypeError("a shape is a packoracle.Polygon, a shape dict, a ring or a file path, not %r" % (type(x).__name__,))


# --- 2D kernels (§1.2–1.5) -------------------------------------------------------------------------
def nfp(fixed, moving, numbers="decimal"):
    """NFP(A, B) = A ⊕ (−B) with its cracks (§1.2) as an Nfp: B+p overlaps A iff nfp.overlaps(p).
    Error items as the CLI: fixed = 0, moving = 1."""
    return _core._nfp(shape(fixed, numbers, 0, "fixed"), shape(moving, numbers, 1, "moving"))


def ifp(sheet, moving, hull=False, numbers="decimal"):
    """IFP(S, B) = {p : B+p ⊆ S} as a closed Region with its segments and points (§1.3);
    hull=True: the convex-hull-vertex approximation. Error items: sheet = -1, moving = 0."""
    return _core._ifp(shape(sheet, numbers, -1, "sheet"), shape(moving, numbers, 0, "moving"), bool(hull))


def feasible(problem=None, sheet=None, obstacles=(), moving=None, clearance=0, numbers="decimal"):
    """Feasible set F and bottom-left point (§1.4–1.5) as a FeasibleResult. Give the CLI's problem
    document (dict or file path; read by the CLI's reader) or sheet / obstacles / moving /
    clearance. Error items: sheet -1, obstacles 0..n-1, moving n. ``result.decided`` is False when
    σ > 0 and emptiness is unproven."""
    if isinstance(problem, (str, bytes, _os.PathLike)):
        return _core._feasible_file(_os.fsdecode(problem), numbers)
    if isinstance(problem, dict):
        return _core._feasible_doc(document_text(problem), numbers, "problem")
    if problem is not None:
        raise TypeError("a feasible problem is a dict or a file path")
    n = len(obstacles)
    s = shape(sheet, numbers, -1, "sheet")
    obs = [shape(o, numbers, i, "obstacles[%d]" % i) for i, o in enumerate(obstacles)]
    b = shape(moving, numbers, n, "moving")
    return _core._feasible(s, obs, b, exact(clearance, numbers))


# --- certification -------------------------------------------------------------------------------
def certify_all(layout, instance=None, layout_name=None, input_format="auto", numbers="decimal",
                touching="allowed", spacing=0, margin=0, mpfr_bits=256, compute_union=True, source="<layout>"):
    """Certifies every layout of a layout file / document (a Frahan file holds several): a list of
    Report, in the CLI's order. ``layout``: a file path, a layout dict (any format the CLI reads)
    or a packoracle.Layout; ``source`` names a dict in messages and is the base of a jagua
    solution's relative "instance" path. Options as `packoracle certify` (docs/certify2d.md)."""
    opts = (input_format, numbers, touching, spacing, margin, int(mpfr_bits), bool(compute_union))
    inst = _os.fsdecode(instance) if instance is not None else None
    if isinstance(layout, (str, bytes, _os.PathLike)):
        return _core._certify_file(_os.fsdecode(layout), inst, layout_name, *opts)
    if isinstance(layout, dict) or hasattr(layout, "to_doc"):
        return _core._certify_doc(document_text(layout), source, inst, layout_name, *opts)
    raise TypeError("a layout is a file path, a layout dict or a packoracle.Layout")


def certify(layout, **options):
    """Certifies one layout (see certify_all for the arguments) and returns its Report: verdict,
    typed violations with exact witnesses, exact metrics. A file holding several layouts (Frahan)
    needs layout_name=... (or use certify_all)."""
    reports = certify_all(layout, **options)
    if len(reports) != 1:
        raise InvalidArgument("the input holds %d layouts: pass layout_name=... or use certify_all" % len(reports),
                              "invalid_argument")
    return reports[0]


from . import _bind3d  # noqa: E402  (mesh_check, certify3d)
from ._bind3d import *  # noqa: E402,F401,F403
from . import _bind_nest_settle  # noqa: E402  (nest, settle, stability)
from ._bind_nest_settle import *  # noqa: E402,F401,F403


def _fields_of(cls):
    return [n for n in dir(cls) if not n.startswith("_") and isinstance(getattr(cls, n, None), property)]


def _record_repr(self):
    return "%s(%s)" % (type(self).__name__, ", ".join("%s=%r" % (n, getattr(self, n)) for n in _fields_of(type(self))))


# readable reprs of the typed records (field names = the C++ fields)
for _cls in (Enclosure, Checks, Metrics, StripMetrics, ClaimCheck, CertifyOptions, UndecidedRecord, InexactRotation,
             DemandViolation, StockViolation, OrientationViolation, OutsideViolation, HoleViolation, ZoneViolation,
             MarginViolation, OverlapViolation, TouchingViolation, ClearanceViolation, NestOptions, NestStats, PlacedPart,
             UnplacedPart, OrderSummary, SettleStone, Contact, StabilityOptions, StoneBalance, PyramidLp):
    _cls.__repr__ = _record_repr
    _cls.fields = classmethod(lambda c: _fields_of(c))
del _cls
