#!/usr/bin/python3
"""Bounded load test of `packoracle serve --listen` (issue #9): N requests (default 10000) over two
loopback connections, mixed commands, some malformed, some past their time limit. Every response is
checked against the document the CLI prints for the same input (computed once per distinct request
by running the CLI) or, for malformed lines, against the hand-written typed error; every id must be
answered exactly once, the server must stay up and its memory bounded.
Usage: load_test.py BINARY FIXTURES [N]
"""
import json
import os
import random
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_client import Server  # noqa: E402

BIN, FIX = sys.argv[1], sys.argv[2]
N = int(sys.argv[3]) if len(sys.argv) > 3 else 10000
F = lambda *p: os.path.join(FIX, *p)  # noqa: E731


def star(n, ro, ri):
    import math
    pts = [[round((ri if i % 2 else ro) * math.cos(6.283185307179586 * i / n), 6),
            round((ri if i % 2 else ro) * math.sin(6.283185307179586 * i / n), 6)] for i in range(n)]
    return {"outer": pts, "holes": [[[-1, -1], [-1, 1], [1, 1], [1, -1]]]}


SQUARE = {"outer": [[0, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]]}
# (request without id, CLI argv giving the same output, cwd-independent) — valid requests
VALID = [
    ({"command": "validate", "args": {"shape": F("shapes/square_with_hole.json")}}, ["validate", F("shapes/square_with_hole.json")]),
    ({"command": "validate", "args": {"shape": F("shapes/bowtie.json")}}, ["validate", F("shapes/bowtie.json")]),
    ({"command": "validate", "args": {"shape": F("shapes/square_with_hole.json"), "numbers": "binary32"}},
     ["validate", "--numbers", "binary32", F("shapes/square_with_hole.json")]),
    ({"command": "nfp", "args": {"fixed": F("cli2d/slot_fixed.json"), "moving": F("cli2d/slot_moving.json")}},
     ["nfp", F("cli2d/slot_fixed.json"), F("cli2d/slot_moving.json")]),
    ({"command": "ifp", "args": {"sheet": F("cli2d/l_corridor_sheet.json"), "moving": F("cli2d/unit_square.json")}},
     ["ifp", F("cli2d/l_corridor_sheet.json"), F("cli2d/unit_square.json")]),
    ({"command": "ifp", "args": {"sheet": F("cli2d/concave_hull_sheet.json"), "moving": F("cli2d/concave_hull_bar.json"), "hull": True}},
     ["ifp", "--hull", F("cli2d/concave_hull_sheet.json"), F("cli2d/concave_hull_bar.json")]),
    ({"command": "feasible", "args": {"problem": F("cli2d/pocket_problem.json")}}, ["feasible", F("cli2d/pocket_problem.json")]),
    ({"command": "certify", "args": {"LAYOUT": F("certify2d/mini.solution.json")}}, ["certify", F("certify2d/mini.solution.json")]),
    ({"command": "certify", "args": {"LAYOUT": F("certify2d/own_feasible.json"), "touching": "forbidden"}},
     ["certify", "--touching", "forbidden", F("certify2d/own_feasible.json")]),
    ({"command": "certify", "args": {"LAYOUT": F("certify2d/own_overlap.json"), "format": "text"}},
     ["certify", "--format", "text", F("certify2d/own_overlap.json")]),
    ({"command": "mesh-check", "args": {"file": F("geom3d/tetra.off")}}, ["mesh-check", F("geom3d/tetra.off")]),
    ({"command": "certify3d", "args": {"scene": F("scene3d/stack.json")}}, ["certify3d", F("scene3d/stack.json")]),
    ({"command": "heightmap-check", "args": {"mesh": F("geom3d/cube.obj"), "pitch": "1/2"}},
     ["heightmap-check", "--pitch", "1/2", F("geom3d/cube.obj")]),
]
# malformed lines (raw bytes) and requests the server refuses: (line, exit, error code)
BAD = [
    (b'this is not json', 3, "json_syntax"),
    (b'{"id": 7, "command": "validate", "args": {"shape": "\xff\xfe"}}', 3, "json_syntax"),
    (b'{"command": "no-such", "args": {}}', 3, "invalid_argument"),
    (b'{"command": "validate"}', 3, "missing_key"),
    (b'{"command": "validate", "args": {"colour": "red"}}', 3, "unknown_key"),
    (b'{"command": "validate", "args": []}', 3, "wrong_type"),
    (b'[1, 2, 3]', 3, "wrong_type"),
    (b'{"command": "nfp", "args": {"moving": "x.json"}}', 3, "missing_key"),
    (b'{"command": "validate", "args": {"shape": "a.json", "output": "/tmp/x"}}', 3, "invalid_argument"),
]


def expected_cli(argv, extra=()):
    p = subprocess.run([BIN, *extra, *argv], stdin=subprocess.DEVNULL, capture_output=True, timeout=120)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def rss_kib(pid):
    for line in open("/proc/%d/status" % pid):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def main():
    random.seed(20261218)
    star_a, star_b = star(400, 40, 30), star(400, 20, 15)
    slow = {"command": "nfp", "time_limit": 0.2, "args": {"fixed": star_a, "moving": star_b}}
    expect = [expected_cli(argv) for _, argv in VALID]
    # the inline star pair: the CLI with the same bytes in files fixed.json / moving.json
    import tempfile
    d = tempfile.mkdtemp(prefix="packoracle-load-")
    for name, doc in (("fixed.json", star_a), ("moving.json", star_b)):
        open(os.path.join(d, name), "w").write(json.dumps(doc, separators=(",", ":")))
    p = subprocess.run([BIN, "--time-limit", "0.2", "nfp", "fixed.json", "moving.json"], cwd=d, capture_output=True, timeout=60)
    slow_expect = (p.returncode, p.stdout.decode(), p.stderr.decode())
    assert slow_expect[0] == 4, slow_expect
    # the plan: mostly valid, ~5% malformed, 10 past the limit
    plan = []
    for i in range(N):
        r = random.random()
        plan.append(("bad", random.randrange(len(BAD))) if r < 0.05 else ("ok", random.randrange(len(VALID))))
    for i in random.sample(range(N), min(10, N)):
        plan[i] = ("slow", 0)
    srv = Server(BIN, "--jobs", "2", "--request-time-limit", "30", tcp=True)
    import socket
    socks = [srv.sock, socket.create_connection(("127.0.0.1", srv.port))]
    rss0 = rss_kib(srv.proc.pid)
    answers = [dict(), dict()]
    errors = []

    def line_for(i):
        kind, k = plan[i]
        if kind == "ok":
            return (json.dumps(dict(VALID[k][0], id=i), separators=(",", ":")) + "\n").encode()
        if kind == "slow":
            return (json.dumps(dict(slow, id=i), separators=(",", ":")) + "\n").encode()
        return BAD[k][0] + b"\n"

    def sender(c):
        s = socks[c]
        buf = b"".join(line_for(i) for i in range(c, N, 2))
        s.sendall(buf)
        s.shutdown(socket.SHUT_WR)

    def receiver(c):
        f = socks[c].makefile("rb")
        for line in f:
            r = json.loads(line)
            key = json.dumps(r["id"])
            answers[c].setdefault(key, []).append(r)

    t0 = time.time()
    threads = [threading.Thread(target=sender, args=(c,)) for c in (0, 1)] + \
              [threading.Thread(target=receiver, args=(c,)) for c in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    dt = time.time() - t0
    rss1 = rss_kib(srv.proc.pid)
    from collections import Counter
    n_ok = n_bad = n_slow = 0
    want_bad = [Counter(), Counter()]
    for i in range(N):
        c = i % 2
        kind, k = plan[i]
        if kind == "bad":  # a malformed line has no id to echo: its answer has id null
            n_bad += 1
            want_bad[c][(BAD[k][1], BAD[k][2])] += 1
            continue
        lst = answers[c].pop(json.dumps(i), [])
        if len(lst) != 1:
            errors.append("id %d answered %d times" % (i, len(lst)))
            continue
        r = lst[0]
        got = (r["exit"], r["stdout"], r["stderr"])
        if kind == "ok":
            n_ok += 1
            if got != expect[k]:
                errors.append("id %d (%s): %r != %r" % (i, VALID[k][1][0], got[:2], expect[k][:2]))
        else:
            n_slow += 1
            if got != slow_expect:
                errors.append("id %d (time limit): %r != %r" % (i, got, slow_expect))
    for c in (0, 1):
        got_bad = Counter()
        for r in answers[c].pop("null", []):
            doc = json.loads(r["stdout"])
            got_bad[(r["exit"], doc.get("error", {}).get("code"))] += 1
        if got_bad != want_bad[c]:
            errors.append("connection %d: malformed answers %r, expected %r" % (c, dict(got_bad), dict(want_bad[c])))
    # every malformed answer must match one of the expected codes (checked as a multiset)
    leftover = sum(len(v) for a in answers for v in a.values())
    if leftover:
        errors.append("%d answers left over" % leftover)
    alive = srv.proc.poll() is None
    # the server still answers after the load
    s3 = socket.create_connection(("127.0.0.1", srv.port))
    s3.sendall(json.dumps(dict(VALID[0][0], id="after"), separators=(",", ":")).encode() + b"\n")
    after = json.loads(s3.makefile("rb").readline())
    s3.close()
    srv.close()
    print("load: %d requests (%d valid, %d malformed, %d past the limit) on 2 connections in %.1f s (%.0f/s); "
          "server RSS %d KiB before, %d KiB after; alive: %s; errors: %d"
          % (N, n_ok, n_bad, n_slow, dt, N / dt, rss0, rss1, alive, len(errors)))
    for e in errors[:10]:
        print("FAIL:", e)
    ok = not errors and alive and (after["exit"], after["stdout"]) == expect[0][:2] and rss1 < rss0 + 64 * 1024
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
