"""Typed layout objects (issue #9): a packoracle layout document (docs/certify2d.md §1.1) built
from Python values. ``Layout.to_doc()`` is the dict the CLI reads; certify() accepts either."""
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence


def _shape_doc(shape):
    """A Polygon, a shape dict, or a ring (a sequence of points) -> a shape document."""
    if hasattr(shape, "to_doc"):
        return shape.to_doc()
    if isinstance(shape, (list, tuple)):
        return {"outer": list(shape)}
    return shape


@dataclass
class Item:
    """An item type: ``shape`` (packoracle.Polygon or a shape dict) in its own frame."""
    id: Any
    shape: Any
    demand: int = 1
    orientations: Any = (0,)       # degrees, or "any" (continuous)
    min_quality: Optional[int] = None

    def to_doc(self):
        d = {"id": self.id, "shape": _shape_doc(self.shape), "demand": self.demand,
             "orientations": self.orientations if isinstance(self.orientations, str) else list(self.orientations)}
        if self.min_quality is not None:
            d["min_quality"] = self.min_quality
        return d


@dataclass
class Placement:
    """Item ``item`` rotated by ``rotation`` degrees about its origin, then translated."""
    item: Any
    translation: Sequence = (0, 0)
    rotation: Any = 0

    def to_doc(self):
        return {"item": self.item, "rotation": self.rotation, "translation": list(self.translation)}


@dataclass
class Layout:
    """A layout on one ``sheet`` (a shape) or a ``strip`` (width, height)."""
    items: Sequence[Item]
    placements: Sequence[Placement]
    sheet: Any = None
    strip: Optional[Sequence] = None
    name: Optional[str] = None
    zones: Sequence = field(default_factory=tuple)   # (quality, shape) pairs
    claims: Optional[dict] = None

    def to_doc(self):
        d = {"packoracle_layout": 1}
        if self.name is not None:
            d["name"] = self.name
        if self.strip is not None:
            d["strip"] = {"width": self.strip[0], "height": self.strip[1]}
        if self.sheet is not None:
            d["sheet"] = _shape_doc(self.sheet)
        if self.zones:
            d["zones"] = [{"quality": q, "shape": _shape_doc(s)} for q, s in self.zones]
        d["items"] = [i.to_doc() for i in self.items]
        d["placements"] = [p.to_doc() for p in self.placements]
        if self.claims:
            d["claims"] = dict(self.claims)
        return d
