#!/usr/bin/python3
"""Isolation of `packoracle serve` requests (issue #9, docs/serve.md): a request process that
crashes (SIGSEGV sent to it), one that stops responding (SIGSTOP: its own watchdog cannot fire),
one over --request-memory-limit, and a killed worker process each get a typed response, and the
server answers the next request. Usage: test_serve_limits.py BINARY FIXTURES
"""
import math
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_client import Server  # noqa: E402

BIN, FIX = sys.argv[1], sys.argv[2]
fails = []


def star(n, ro, ri):
    return {"outer": [[round((ri if i % 2 else ro) * math.cos(2 * math.pi * i / n), 6),
                       round((ri if i % 2 else ro) * math.sin(2 * math.pi * i / n), 6)] for i in range(n)],
            "holes": [[[-1, -1], [-1, 1], [1, 1], [1, -1]]]}


SLOW = {"command": "nfp", "args": {"fixed": star(400, 40, 30), "moving": star(400, 20, 15)}}
QUICK = {"command": "validate", "args": {"shape": os.path.join(FIX, "shapes", "square_with_hole.json")}}
want_quick = subprocess.run([BIN, "validate", QUICK["args"]["shape"]], capture_output=True).stdout.decode()


def children(pid):
    out = []
    for t in os.listdir("/proc/%d/task" % pid):
        try:
            out += [int(c) for c in open("/proc/%d/task/%s/children" % (pid, t)).read().split()]
        except OSError:
            pass
    return out


def request_process(srv):
    """The request's process: a child of a worker (a child of the server)."""
    for _ in range(200):
        for w in children(srv.proc.pid):
            c = children(w)
            if c:
                return w, c[0]
        time.sleep(0.05)
    raise RuntimeError("no request process found")


def expect(name, cond, detail=""):
    print(("ok: " if cond else "FAIL: ") + name + ("" if cond else " " + str(detail)[:500]))
    if not cond:
        fails.append(name)


def still_serving(srv, rid):
    r = srv.request(dict(QUICK, id=rid))
    expect("server answers after " + rid, r["exit"] == 0 and r["stdout"] == want_quick, r)


srv = Server(BIN, "--jobs", "1")
# a crashing request process
srv.send(dict(SLOW, id="crash"))
w, p = request_process(srv)
os.kill(p, signal.SIGSEGV)
r = srv.response_for("crash")
expect("SIGSEGV in a request -> internal error, exit 70", r["exit"] == 70 and '"code": "internal"' in r["stdout"]
       and "signal 11" in r["stdout"], r)
still_serving(srv, "the crash")
# a request process that cannot answer its own time limit: the backstop kill
srv.send(dict(SLOW, id="stopped", time_limit=0.3))
w, p = request_process(srv)
os.kill(p, signal.SIGSTOP)
t0 = time.time()
r = srv.response_for("stopped")
dt = time.time() - t0
expect("stopped request -> resource_limit, exit 4 after limit + 2 s (%.1f s)" % dt,
       r["exit"] == 4 and '"code": "resource_limit"' in r["stdout"] and "server stopped" in r["stdout"] and dt < 10, r)
still_serving(srv, "the backstop kill")
# a killed worker: restarted, the request runs again in the new worker
srv.send(dict(SLOW, id="worker", time_limit=1))
w, p = request_process(srv)
os.kill(w, signal.SIGKILL)
r = srv.response_for("worker")
expect("killed worker -> the request is answered (exit %d)" % r["exit"], r["exit"] == 4 and '"verdict": "undecided"' in r["stdout"], r)
still_serving(srv, "a killed worker")
expect("stdin server exits 0", srv.close() == 0)
# memory limit
srv = Server(BIN, "--jobs", "1", "--request-memory-limit", "200")
r = srv.request(dict(SLOW, id="mem"))
expect("over --request-memory-limit -> resource_limit, exit 4 (got exit %d)" % r["exit"],
       r["exit"] == 4 and '"code": "resource_limit"' in r["stdout"], r)
still_serving(srv, "the memory limit")
srv.close()
print("serve limits: %d failure(s)" % len(fails))
sys.exit(1 if fails else 0)
