"""An independent exact reference for 2D predicates, in pure Python Fractions (issue #9 item 4).

It shares no code with packoracle: used to check packoracle's answers (and to judge Clipper's and
GEOS's). Polygons are (outer, holes) rings of exact coordinates; any orientation.

interiors_overlap(A, B): split every edge of A at every point where B's boundary meets it (and
vice versa). A face of the arrangement inside both interiors has a boundary sub-edge e; if e is
A's only, its midpoint lies strictly inside B; if e is on both boundaries, both interiors are on
the same side (same direction once outer rings are CCW and holes CW). Conversely each such
midpoint shows an overlap. So the test below is complete and exact.
"""
from fractions import Fraction as F


def _sgn(x):
    return (x > 0) - (x < 0)


def orient(a, b, c):
    return _sgn((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


def on_segment(p, a, b):
    return (orient(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def signed_area2(ring):
    return sum(ring[i][0] * ring[(i + 1) % len(ring)][1] - ring[(i + 1) % len(ring)][0] * ring[i][1]
               for i in range(len(ring)))


def normalized(poly):
    """(outer CCW, holes CW) with Fraction coordinates."""
    outer, holes = poly
    fr = lambda r: [(F(x), F(y)) for x, y in r]
    o = fr(outer)
    if signed_area2(o) < 0:
        o.reverse()
    hs = []
    for h in holes:
        h = fr(h)
        if signed_area2(h) > 0:
            h.reverse()
        hs.append(h)
    return o, hs


def of(polygon):
    """A packoracle.Polygon (or (outer, holes)) as a normalized pure-Python polygon."""
    if hasattr(polygon, "outer"):
        return normalized(([tuple(v) for v in polygon.outer], [[tuple(v) for v in h] for h in polygon.holes]))
    return normalized(polygon)


def edges(poly):
    outer, holes = poly
    for ring in [outer] + holes:
        for i in range(len(ring)):
            yield ring[i], ring[(i + 1) % len(ring)]


def locate(p, poly):
    """'inside' | 'boundary' | 'outside' for the closed polygon with holes (crossing number)."""
    inside = False
    for a, b in edges(poly):
        if on_segment(p, a, b):
            return "boundary"
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                inside = not inside
    return "inside" if inside else "outside"


def _intersections(a0, a1, b0, b1):
    """Points of segment b on segment a (the crossing point, or the ends of a collinear overlap)."""
    d1, d2 = orient(a0, a1, b0), orient(a0, a1, b1)
    d3, d4 = orient(b0, b1, a0), orient(b0, b1, a1)
    if d1 == d2 == 0:  # collinear
        return [p for p in (b0, b1) if on_segment(p, a0, a1)] + [p for p in (a0, a1) if on_segment(p, b0, b1)]
    if d1 * d2 <= 0 and d3 * d4 <= 0:
        rx, ry = a1[0] - a0[0], a1[1] - a0[1]
        sx, sy = b1[0] - b0[0], b1[1] - b0[1]
        t = ((b0[0] - a0[0]) * sy - (b0[1] - a0[1]) * sx) / (rx * sy - ry * sx)
        return [(a0[0] + t * rx, a0[1] + t * ry)]
    return []


def _sub_edges(p, q):
    """Edges of p split at every point where q's boundary meets them."""
    out = []
    for a0, a1 in edges(p):
        ts = {F(0), F(1)}
        dx, dy = a1[0] - a0[0], a1[1] - a0[1]
        for b0, b1 in edges(q):
            for x in _intersections(a0, a1, b0, b1):
                ts.add((x[0] - a0[0]) / dx if dx else (x[1] - a0[1]) / dy)
        ts = sorted(t for t in ts if 0 <= t <= 1)
        for s, t in zip(ts, ts[1:]):
            out.append(((a0[0] + s * dx, a0[1] + s * dy), (a0[0] + t * dx, a0[1] + t * dy)))
    return out


def _same_side_on_boundary(m, d, poly):
    """m lies on an edge of poly parallel to direction d: is poly's interior on the same side?"""
    for b0, b1 in edges(poly):
        if on_segment(m, b0, b1) and orient(b0, b1, (b0[0] + d[0], b0[1] + d[1])) == 0:
            return (b1[0] - b0[0]) * d[0] + (b1[1] - b0[1]) * d[1] > 0
    return False


def interiors_overlap(a, b):
    """Do the interiors of two polygons meet (positive-area intersection)? Exact, complete."""
    for p, q in ((a, b), (b, a)):
        for s, t in _sub_edges(p, q):
            m = ((s[0] + t[0]) / 2, (s[1] + t[1]) / 2)
            where = locate(m, q)
            if where == "inside":
                return True
            if where == "boundary" and _same_side_on_boundary(m, (t[0] - s[0], t[1] - s[1]), q):
                return True
    return False


def boundaries_meet(a, b):
    return any(_intersections(a0, a1, b0, b1) for a0, a1 in edges(a) for b0, b1 in edges(b))


def intersects(a, b):
    """The closed sets meet."""
    return interiors_overlap(a, b) or boundaries_meet(a, b) or locate(a[0][0], b) != "outside" \
        or locate(b[0][0], a) != "outside"


def touches(a, b):
    return intersects(a, b) and not interiors_overlap(a, b)


def within(a, b):
    """a ⊆ b as closed sets."""
    for s, t in _sub_edges(a, b):
        m = ((s[0] + t[0]) / 2, (s[1] + t[1]) / 2)
        where = locate(m, b)
        if where == "outside" or (where == "boundary" and not _same_side_on_boundary(m, (t[0] - s[0], t[1] - s[1]), b)):
            return False
    for s, t in _sub_edges(b, a):
        if locate(((s[0] + t[0]) / 2, (s[1] + t[1]) / 2), a) == "inside":
            return False
    return True


def translated(poly, p):
    outer, holes = poly
    mv = lambda r: [(x + p[0], y + p[1]) for x, y in r]
    return mv(outer), [mv(h) for h in holes]
