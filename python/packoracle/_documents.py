"""Python values -> the CLI's JSON documents (issue #9, docs/python.md "Number model").

A document is the dict the CLI reads (docs/formats.md). Numbers in it may be

* ``int`` (kept), ``fractions.Fraction`` (written "p/q"), ``str`` (the CLI grammar: "0.1" = 1/10,
  "3/7"), ``decimal.Decimal`` (its exact text);
* ``float``: its EXACT binary64 value, written "p/q" (0.1 -> "3602879701896397/36028797018963968");
  nan and inf are written as the text "nan" / "inf" so the reader rejects them as ``bad_number``
  naming the place.

Typed objects (packoracle.Polygon, packoracle.Layout, ...) are written through their ``to_doc()``.
"""
import decimal
import fractions
import json
import math
import os

_INT64 = 1 << 63


def exact_text(x):
    """The CLI number text of a Python number (exact)."""
    if isinstance(x, bool):
        raise TypeError("a bool is not a number")
    if isinstance(x, int):
        return str(x)
    if isinstance(x, fractions.Fraction):
        return str(x.numerator) if x.denominator == 1 else "%d/%d" % (x.numerator, x.denominator)
    if isinstance(x, float):
        if not math.isfinite(x):
            return repr(x)  # "nan" / "inf": bad_number in the reader
        n, d = x.as_integer_ratio()
        return str(n) if d == 1 else "%d/%d" % (n, d)
    if isinstance(x, decimal.Decimal):
        return str(x)
    if isinstance(x, str):
        return x
    raise TypeError("not a number: %r" % (x,))


def plain(doc):
    """A JSON-ready copy of doc: numbers as above, tuples as lists, typed objects via to_doc()."""
    if hasattr(doc, "to_doc"):
        return plain(doc.to_doc())
    if isinstance(doc, dict):
        out = {}
        for k, v in doc.items():
            if not isinstance(k, str):
                raise TypeError("document keys must be strings, got %r" % (k,))
            out[k] = plain(v)
        return out
    if isinstance(doc, (list, tuple)):
        return [plain(v) for v in doc]
    if doc is None or isinstance(doc, (bool, str)):
        return doc
    if isinstance(doc, int):
        return doc if -_INT64 <= doc < _INT64 else str(doc)
    if isinstance(doc, (fractions.Fraction, float, decimal.Decimal)):
        t = exact_text(doc)
        return int(t) if isinstance(doc, fractions.Fraction) and doc.denominator == 1 and abs(doc) < _INT64 else t
    raise TypeError("cannot put %r in a packoracle document" % (doc,))


def dumps(doc):
    """The JSON text of a document, every number exact."""
    return json.dumps(plain(doc), ensure_ascii=False, allow_nan=False)


def _no_constant(name):
    from packoracle.errors import DocumentError
    raise DocumentError("%s is not JSON" % name, "json_syntax")


def load_text(text):
    """JSON text -> a document dict, every non-integer literal kept as its exact text."""
    try:
        return json.loads(text, parse_float=str, parse_constant=_no_constant)
    except ValueError as e:
        from packoracle.errors import DocumentError
        raise DocumentError(str(e), "json_syntax") from None


def is_path(x):
    return isinstance(x, (str, bytes, os.PathLike))
