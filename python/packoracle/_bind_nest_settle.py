"""The exact nester, settle and stability from Python (issue #9; docs/python.md, docs/nest.md,
docs/stability.md). Inputs are read by the CLI's own readers; to_json() is the CLI's stdout."""
import os
import tempfile

from . import _core
from ._core import (NestResult, NestOptions, NestStats, PlacedPart, UnplacedPart, UnplacedReason,  # noqa: F401
                    OrderSummary, OrderKind, NestRule, NestMode, LayoutKind, SettleReport, SettleStone, Contact, ContactOther,
                    ContactKind, StabilityReport, StabilityVerdict, StabilityOptions, StoneBalance, PyramidLp)
from ._documents import dumps

__all__ = ["NestResult", "NestOptions", "NestStats", "PlacedPart", "UnplacedPart", "UnplacedReason", "OrderSummary",
           "OrderKind", "NestRule", "NestMode", "LayoutKind", "SettleReport", "SettleStone", "Contact", "ContactOther",
           "ContactKind", "StabilityReport", "StabilityVerdict", "StabilityOptions", "StoneBalance", "PyramidLp",
           "nest", "settle", "stability"]


def nest(instance, input_format="auto", numbers="decimal", rule=None, spacing=0, margin=0, orders=1, seed=1, jobs=1,
         budget=0, angle_bits=24, mode="bottom-left", kappa="1/4", tolerance=None, source="<instance>"):
    """Nests an instance exactly (`packoracle nest`, docs/nest.md) and returns a NestResult:
    placements (exact translations, rotations, placed polygons), unplaced, utilization,
    strip_length / density (strips), complete, and report (the in-process certify Report).
    ``instance``: a file path or an instance dict (jagua-rs/sparrow, Frahan or packoracle layout),
    named ``source`` in the result (and, without a "name" key, named by source's file stem as the CLI
    names a file). Options as the CLI's (rule "xy" | "yx", budget = --budget; mode "bottom-left" |
    "boundary", kappa and tolerance as --kappa / --tolerance of boundary mode, docs/nest.md §9;
    tolerance=None is not given, as without --tolerance)."""
    args = (input_format, numbers, rule or "", spacing, margin, int(orders), int(seed), int(jobs), float(budget), int(angle_bits),
            mode, kappa, tolerance)
    if isinstance(instance, (str, bytes, os.PathLike)):
        return _core._nest_file(os.fsdecode(instance), *args, "")
    if not isinstance(instance, dict) and not hasattr(instance, "to_doc"):
        raise TypeError("an instance is a file path or an instance dict")
    with tempfile.TemporaryDirectory(prefix="packoracle-nest-") as d:  # read by the CLI's file reader
        # the file is named as `source` (a layout without "name" is named by the file's stem)
        path = os.path.join(d, os.path.basename(os.fsdecode(source)) or "instance.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write(dumps(instance))
        return _core._nest_file(path, *args, source)


def _scene_args(scene, base_dir):
    if isinstance(scene, (str, bytes, os.PathLike)):
        return os.fsdecode(scene), False, ""
    if isinstance(scene, dict):
        return dumps(scene), True, os.fsdecode(base_dir) if base_dir else os.getcwd()
    raise TypeError("a scene is a file path or a scene dict")


def settle(scene, order="lowest-first", max_rounds=1000, base_dir=None, numbers="decimal"):
    """The exact drop-to-contact settle (`packoracle settle`, docs/stability.md) as a SettleReport:
    fixpoint, rounds, stones (exact drop and translation each), contacts of the settled scene;
    scene_document() is the settled scene. ``scene``: a file path or a scene dict (mesh paths
    relative to base_dir, default the current directory)."""
    return _core._settle(*_scene_args(scene, base_dir), numbers, order, int(max_rounds))


def stability(scene, friction, density=1, fixed=(), facets=8, lp_time_limit=0, base_dir=None, numbers="decimal"):
    """The exact rigid-block equilibrium verdict (`packoracle stability`, docs/stability.md) as a
    StabilityReport: verdict (StabilityVerdict), the exact LP certificates (inscribed.lambda or
    farkas), forces per contact point, stones (mass, centre of mass). ``fixed``: stone ids."""
    if isinstance(fixed, str):
        fixed = [f for f in fixed.split(",")]
    return _core._stability(*_scene_args(scene, base_dir), numbers, friction, density, [str(f) for f in fixed],
                            int(facets), float(lp_time_limit))
