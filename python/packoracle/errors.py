"""Typed exceptions of packoracle (issue #9), mirroring packoracle::ErrorCode (error.hpp).

Every error is a :class:`Error` with ``.code`` (the ErrorCode name, as in the CLI's error
document), ``.message``, ``.item`` and ``.vertex`` (``None`` when not named). The subclass is the
code's family; the exit-code families of the CLI are the two bases:

* :class:`InvalidInput` (CLI exit 3): :class:`IoError`, :class:`DocumentError`,
  :class:`NumberError`, :class:`ShapeError`, :class:`MeshError`, :class:`InvalidArgument`;
* :class:`Undecided` (CLI exit 4): :class:`ResourceLimit`;
* :class:`InternalError` (CLI exit 70; a bug in packoracle).
"""


class Error(Exception):
    """Base class: ``code``, ``message``, ``item``, ``vertex`` as in the CLI's error document."""

    codes = ()

    def __init__(self, message, code=None, item=None, vertex=None):
        super().__init__(message)
        self.message = message
        self.code = code if code is not None else (self.codes[0] if self.codes else "internal")
        self.item = item
        self.vertex = vertex

    def __repr__(self):
        return "%s(code=%r, item=%r, vertex=%r, message=%r)" % (
            type(self).__name__, self.code, self.item, self.vertex, self.message)


class InvalidInput(Error):
    """Bad input of any kind (the CLI exits 3)."""


class IoError(InvalidInput):
    codes = ("io_error",)


class DocumentError(InvalidInput):
    codes = ("json_syntax", "unknown_key", "missing_key", "wrong_type")


class NumberError(InvalidInput):
    codes = ("bad_number", "number_too_large")


class ShapeError(InvalidInput):
    codes = ("too_few_vertices", "zero_area", "self_intersection", "hole_outside", "hole_crossing")


class MeshError(InvalidInput):
    codes = ("mesh_syntax", "mesh_open", "mesh_non_manifold", "mesh_inconsistent_orientation",
             "mesh_inward_orientation", "mesh_self_intersection", "mesh_degenerate_face",
             "mesh_multiple_components", "mesh_genus", "mesh_unused_vertices")


class InvalidArgument(InvalidInput):
    codes = ("invalid_argument",)


class Undecided(Error):
    """A limit was hit: the answer is undecided (the CLI exits 4)."""


class ResourceLimit(Undecided):
    codes = ("resource_limit",)


class InternalError(Error):
    codes = ("internal",)


FAMILIES = (IoError, DocumentError, NumberError, ShapeError, MeshError, InvalidArgument,
            ResourceLimit, InternalError)
CLASS_OF_CODE = {code: cls for cls in FAMILIES for code in cls.codes}


def _from_core(code, message, item, vertex):
    """Called by packoracle._core to turn a packoracle::Error into its typed exception."""
    return CLASS_OF_CODE.get(code, InternalError)(message, code, item, vertex)
