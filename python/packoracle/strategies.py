"""Hypothesis strategies for property-based tests of other geometry code (issue #9).

Every strategy draws packoracle.Polygon values (validated by packoracle's own make_polygon:
a drawn polygon is always simple and valid) or pairs / layouts built from them. Coordinates are
exact (int or Fraction); every coordinate a strategy marked "binary64" yields is exactly a
binary64 value, so ``float(c)`` hands another library exactly the same polygon.

Polygons
  star_polygons        simple star-shaped lattice polygons (often non-convex)
  histogram_polygons   orthogonal "comb" polygons with slots of exact integer widths
  polygons_with_holes  a lattice outer ring with 1..k lattice holes strictly inside it
  lattice_polygons     any of the above (holes=False / True / None = either)
Near-degenerate cases
  touching_pairs       (A, B, p): B = B0 + p touches A exactly (p on the boundary of NFP(A, B0)
                       or on a crack), so the interiors are disjoint but the closed sets meet
  ulp_perturbed        a polygon with some coordinates moved by 1..k ulps of binary64 (valid)
  near_touching_pairs  touching pairs with B moved by 1..k ulps: a tiny overlap or a tiny gap
  slot_pairs           (U, bar): a bar of exactly the slot's width standing in the slot
  exact_fit_pairs      (A, B): B is exactly one of A's holes (an exact fit), or A itself
  offset_pairs         any pair moved by a large binary64 offset (big coordinates, coarse ulps)
Layouts
  layouts              packoracle.Layout on a rectangular sheet with items from the above,
                       placed at lattice translations (overlaps, touching and gaps all occur)
"""
import math
from fractions import Fraction

from hypothesis import strategies as st

import packoracle as _po

# 16 lattice directions around the origin, sorted by angle (counter-clockwise from +x).
_DIRECTIONS = [(2, 0), (2, 1), (2, 2), (1, 2), (0, 2), (-1, 2), (-2, 2), (-2, 1),
               (-2, 0), (-2, -1), (-2, -2), (-1, -2), (0, -2), (1, -2), (2, -2), (2, -1)]


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


@st.composite
def star_polygons(draw, max_vertices=8, max_radius=4, center_bound=6):
    """A simple star-shaped lattice polygon: distinct directions sorted by angle, every angular gap
    < 180° (so the polygon is simple by construction), radii 1..max_radius, centre on the lattice."""
    k = draw(st.integers(3, min(max_vertices, len(_DIRECTIONS))))
    idx = sorted(draw(st.lists(st.integers(0, len(_DIRECTIONS) - 1), min_size=k, max_size=k, unique=True)))
    ring_idx = list(idx)
    # close every angular gap of >= 180° with the direction 90° after its start (sorted order kept)
    while True:
        gaps = [(a, ring_idx[(i + 1) % len(ring_idx)]) for i, a in enumerate(ring_idx)]
        wide = [a for a, b in gaps if _cross(_DIRECTIONS[a], _DIRECTIONS[b]) <= 0 and (b - a) % 16 != 0 or len(ring_idx) == 1]
        if not wide:
            break
        ring_idx = sorted(set(ring_idx) | {(wide[0] + 4) % 16})
    cx, cy = draw(st.integers(-center_bound, center_bound)), draw(st.integers(-center_bound, center_bound))
    ring = []
    for i in ring_idx:
        dx, dy = _DIRECTIONS[i]
        r = draw(st.integers(1, max_radius))
        ring.append((cx + r * dx, cy + r * dy))
    return _po.Polygon(ring)


@st.composite
def histogram_polygons(draw, max_columns=5, max_width=3, max_height=5):
    """An orthogonal comb: columns of integer widths and heights on a common base y = 0, so slots
    between tall columns have exact integer widths."""
    n = draw(st.integers(1, max_columns))
    widths = draw(st.lists(st.integers(1, max_width), min_size=n, max_size=n))
    heights = draw(st.lists(st.integers(1, max_height), min_size=n, max_size=n))
    x0, y0 = draw(st.integers(-4, 4)), draw(st.integers(-4, 4))
    xs = [x0]
    for w in widths:
        xs.append(xs[-1] + w)
    ring = [(xs[0], y0), (xs[-1], y0)]
    for i in range(n - 1, -1, -1):
        ring.append((xs[i + 1], y0 + heights[i]))
        ring.append((xs[i], y0 + heights[i]))
    return _po.Polygon(ring)  # collinear and duplicate vertices are handled by make_polygon


@st.composite
def polygons_with_holes(draw, max_holes=2):
    """A lattice rectangle (or comb on a base band) with 1..max_holes small lattice holes, each
    strictly inside its own cell of the base band (so holes never touch each other or the outer)."""
    holes_n = draw(st.integers(1, max_holes))
    cell = 4
    band = cell  # base band height
    x0, y0 = draw(st.integers(-4, 4)), draw(st.integers(-4, 4))
    width = cell * holes_n
    top = draw(st.integers(0, 3))
    outer = [(x0, y0), (x0 + width, y0), (x0 + width, y0 + band + top), (x0, y0 + band + top)]
    holes = []
    for h in range(holes_n):
        cx, cy = x0 + h * cell, y0
        kind = draw(st.sampled_from(["square", "triangle", "diamond"]))
        if kind == "square":
            a, b = draw(st.integers(1, 2)), draw(st.integers(1, 2))
            holes.append([(cx + 1, cy + 1), (cx + 1 + a, cy + 1), (cx + 1 + a, cy + 1 + b), (cx + 1, cy + 1 + b)])
        elif kind == "triangle":
            holes.append([(cx + 1, cy + 1), (cx + 3, cy + 1), (cx + draw(st.integers(1, 3)), cy + 3)])
        else:
            holes.append([(cx + 2, cy + 1), (cx + 3, cy + 2), (cx + 2, cy + 3), (cx + 1, cy + 2)])
    return _po.Polygon(outer, holes)


def lattice_polygons(holes=False):
    """Any lattice polygon: holes=False none, True at least one, None either."""
    plain = st.one_of(star_polygons(), histogram_polygons())
    if holes is False:
        return plain
    if holes is True:
        return polygons_with_holes()
    return st.one_of(plain, polygons_with_holes())


def _boundary_points(nfp):
    """Exact points where B+p touches A: closure vertices, closure edge midpoints, cracks."""
    pts = []
    for face in nfp.closure:
        for ring in [face.outer] + list(face.holes):
            for i, a in enumerate(ring):
                b = ring[(i + 1) % len(ring)]
                pts.append(a)
                pts.append(((a[0] + b[0]) / 2, (a[1] + b[1]) / 2))
    pts.extend(nfp.crack_points)
    for s in nfp.crack_edges:
        pts.extend([s.a, s.b, ((s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2)])
    return pts


@st.composite
def touching_pairs(draw, first=None, second=None):
    """(A, B, p) with B = B0 + p touching A exactly: p is a vertex, an edge midpoint or a crack
    point of NFP(A, B0) (computed by packoracle), so A and B meet but their interiors do not.
    Coordinates stay on the half-lattice: exact in binary64."""
    a = draw(first if first is not None else lattice_polygons(None))
    b0 = draw(second if second is not None else lattice_polygons(None))
    # binary64-exact points only (crossing vertices of a non-convex NFP are arbitrary rationals);
    # the lowest vertex of the closure is a sum of two lattice vertices, so the list is never empty
    pts = [q for q in _boundary_points(_po.nfp(a, b0)) if _is_binary64(q[0]) and _is_binary64(q[1])]
    p = draw(st.sampled_from(pts))
    return a, b0.translated(p), p


def _is_binary64(x):
    return Fraction(float(x)) == x


def _nudge(x, k):
    """x moved by k ulps of binary64 (x must be a binary64 value)."""
    f = float(x)
    assert Fraction(f) == x, "not a binary64 value"
    for _ in range(abs(k)):
        f = math.nextafter(f, math.inf if k > 0 else -math.inf)
    return Fraction(f)


@st.composite
def ulp_perturbed(draw, polygon, max_ulps=2, max_moves=3):
    """polygon with 1..max_moves vertex coordinates moved by ±1..max_ulps ulps (binary64); drawn
    again until packoracle validates it (a nudge can make a ring self-touching)."""
    outer = [tuple(v) for v in polygon.outer]
    holes = [[tuple(v) for v in h] for h in polygon.holes]
    rings = [outer] + holes
    for _ in range(draw(st.integers(1, max_moves))):
        r = draw(st.integers(0, len(rings) - 1))
        i = draw(st.integers(0, len(rings[r]) - 1))
        axis = draw(st.integers(0, 1))
        k = draw(st.sampled_from([k for k in range(-max_ulps, max_ulps + 1) if k]))
        v = list(rings[r][i])
        v[axis] = _nudge(v[axis], k)
        rings[r][i] = tuple(v)
    try:
        return _po.Polygon(rings[0], rings[1:])
    except _po.ShapeError:
        return polygon  # the nudge broke validity: keep the exact one (still a valid draw)


@st.composite
def near_touching_pairs(draw, max_ulps=2):
    """(A, B): a touching pair with B's coordinates nudged by 1..max_ulps ulps (tiny overlap, tiny
    gap or still touching: exactly the cases float predicates get wrong)."""
    a, b, _ = draw(touching_pairs())
    return a, draw(ulp_perturbed(b, max_ulps=max_ulps))


@st.composite
def slot_pairs(draw, binary64_width=True):
    """(U, bar): a U-shaped part with a slot of width w and a bar of width exactly w standing in
    it (touching both walls and the bottom). w is an integer, a dyadic rational, or (binary64_width)
    the binary64 value of a short decimal such as 0.3 — then the walls are at binary64 coordinates."""
    kind = draw(st.sampled_from(["int", "dyadic", "decimal"] if binary64_width else ["int", "dyadic"]))
    if kind == "int":
        w = Fraction(draw(st.integers(1, 3)))
    elif kind == "dyadic":
        w = Fraction(draw(st.integers(1, 15)), 16)
    else:
        w = Fraction(float(draw(st.sampled_from(["0.1", "0.3", "0.7", "1.1", "2.3"]))))
    wall, depth, base = draw(st.integers(1, 2)), draw(st.integers(1, 3)), draw(st.integers(1, 2))
    # the walls' x as a float program computes them (wall + w rounded once): binary64 values, and
    # the bar uses the same two values, so it fits the slot exactly
    x1, x2 = Fraction(wall), Fraction(float(Fraction(wall) + w))
    x3 = Fraction(float(x2 + wall))
    u = _po.Polygon([(0, 0), (x3, 0), (x3, base + depth), (x2, base + depth),
                     (x2, base), (x1, base), (x1, base + depth), (0, base + depth)])
    bar = _po.Polygon([(x1, base), (x2, base), (x2, base + depth + 1), (x1, base + depth + 1)])
    return u, bar


@st.composite
def exact_fit_pairs(draw):
    """(A, B): B is exactly one of A's holes (it fills it: touching along the whole ring) or B = A
    (overlapping everywhere: the interiors coincide)."""
    a = draw(polygons_with_holes())
    if draw(st.booleans()):
        return a, _po.Polygon(list(reversed(a.holes[draw(st.integers(0, len(a.holes) - 1))])))
    return a, a


@st.composite
def offset_pairs(draw, pairs=None):
    """A pair moved by one large binary64 offset (2^20 .. 2^40 plus a lattice part): coordinates
    stay exact in binary64 but their ulp becomes coarse (up to 2^-12)."""
    a, b = draw(pairs if pairs is not None else st.one_of(touching_pairs().map(lambda t: t[:2]), slot_pairs(False)))
    off = (Fraction(2) ** draw(st.integers(20, 40)) + draw(st.integers(-3, 3)), Fraction(draw(st.integers(-3, 3))))
    return a.translated(off), b.translated(off)


@st.composite
def layouts(draw, max_items=4, touching=True):
    """A packoracle.Layout on a rectangular sheet: items drawn from lattice_polygons(None), each
    placed once at a lattice translation (touching=True also places items at an exact touching
    position next to the previous one)."""
    n = draw(st.integers(1, max_items))
    shapes = [draw(lattice_polygons(None)) for _ in range(n)]
    items = [_po.Item("i%d" % k, s) for k, s in enumerate(shapes)]
    placements = []
    for k, s in enumerate(shapes):
        if touching and k > 0 and draw(st.booleans()):
            prev = shapes[k - 1].translated(placements[-1].translation)
            p = draw(st.sampled_from([q for q in _boundary_points(_po.nfp(prev, s))
                                      if _is_binary64(q[0]) and _is_binary64(q[1])]))
        else:
            p = (draw(st.integers(-6, 6)), draw(st.integers(-6, 6)))
        placements.append(_po.Placement("i%d" % k, tuple(p)))
    big = 60
    sheet = _po.Polygon([(-big, -big), (big, -big), (big, big), (-big, big)])
    return _po.Layout(items=items, placements=placements, sheet=sheet)
