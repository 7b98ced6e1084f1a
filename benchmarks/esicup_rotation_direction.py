#!/usr/bin/python3
# Usage: /usr/bin/python3 benchmarks/esicup_rotation_direction.py ESICUP_XML...
# Evidence for the ESICUP XML quarter-turn direction (issue #8 item): float, evidence only.
import sys, re, xml.etree.ElementTree as ET, pyclipper
S = 100  # 2-decimal coordinates -> integers
def rings(path):
    t = ET.parse(path).getroot()
    u = t.tag[1:t.tag.index('}')]
    ns = {'n': u}
    polys = {}
    for p in t.iter('{%s}polygon' % u):
        pts = [(round(float(s.get('x0'))*S), round(float(s.get('y0'))*S)) for s in p.iter('{%s}segment' % u)]
        polys[p.get('id')] = pts
    nfps = []
    for e in t.iter('{%s}nfp' % u):
        st = e.find('n:staticPolygon', ns); ob = e.find('n:orbitingPolygon', ns); res = e.find('n:resultingPolygon', ns)
        nfps.append((st.get('idPolygon'), float(st.get('angle')), ob.get('idPolygon'), float(ob.get('angle')), res.get('idPolygon')))
    return polys, nfps
def rot(pts, k):
    k %= 4
    f = [lambda x,y:(x,y), lambda x,y:(-y,x), lambda x,y:(-x,-y), lambda x,y:(y,-x)][k]
    q = [f(x,y) for x,y in pts]
    mx = min(x for x,_ in q); my = min(y for _,y in q)
    return [(x-mx, y-my) for x,y in q]
def union(paths):
    c = pyclipper.Pyclipper(); c.AddPaths(paths, pyclipper.PT_SUBJECT, True)
    return c.Execute(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
def nfp(a, b):
    nb = [(-x,-y) for x,y in b]
    sw = pyclipper.MinkowskiSum(nb, a, True)
    return union(sw + [[(x+nb[0][0], y+nb[0][1]) for x,y in a]])
def area(paths): return sum(pyclipper.Area(p) for p in paths)
def xor(a, b):
    c = pyclipper.Pyclipper(); c.AddPaths(a, pyclipper.PT_SUBJECT, True); c.AddPaths(b, pyclipper.PT_CLIP, True)
    return abs(area(c.Execute(pyclipper.CT_XOR, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)))
for path in sys.argv[1:]:
    polys, nfps = rings(path)
    win = {1: 0, -1: 0}; n = 0; tie = 0; sums = {1: 0.0, -1: 0.0}
    for sid, sa, oid, oa, rid in nfps:
        if sa != 0 or oa not in (90.0, 270.0): continue
        a = rot(polys[sid], 0); cand = [union([polys[rid]])]
        r = {}
        for sgn in (1, -1):
            b = rot(polys[oid], sgn * int(oa // 90))
            r[sgn] = xor(nfp(a, b), cand[0]) / abs(area(nfp(a, b)))
            sums[sgn] += r[sgn]
        n += 1
        if abs(r[1] - r[-1]) < 1e-9: tie += 1
        else: win[1 if r[1] < r[-1] else -1] += 1
    print(f"{path.split('/')[-1]}: {n} NFPs (static 0, orbiting 90/270); CCW (x,y)->(-y,x) closer: {win[1]}, CW closer: {win[-1]}, same: {tie}; mean |XOR|/area CCW {sums[1]/max(n,1):.4f} CW {sums[-1]/max(n,1):.4f}")
