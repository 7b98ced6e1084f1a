#!/usr/bin/python3
"""Byte identity of `packoracle serve` with the CLI (issue #9), for every invocation of the CLI
contract tests (tests/cli/*.case.sh, recorded by record_cli_cases.sh) whose inputs still exist.

Oracle: the CLI itself, run as a separate process on the same argv. Each recorded case is sent
(1) with the file paths as given and (2) with its file inputs inline (JSON documents on one line,
text files as {"$text"}), compared with the CLI run in a directory holding those same bytes under
the same names. stdout, stderr and the exit code must all be equal.
Usage: test_serve_identity.py BINARY FIXTURES
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_client import Server, argv_to_args  # noqa: E402

BIN, FIX = sys.argv[1], sys.argv[2]
HERE = os.path.dirname(os.path.abspath(__file__))
OUTPUT_OPTIONS = {"output", "svg", "emit-smt"}
INLINE_KEYS = {"shape", "fixed", "moving", "sheet", "problem", "LAYOUT", "file", "mesh", "scene", "instance", "pieces"}


def records(path):
    data = open(path, "rb").read().split(b"\0")
    i, out = 0, []
    while i + 1 < len(data):
        cwd = data[i].decode()
        n = int(data[i + 1])
        out.append((cwd, [a.decode("utf-8", "surrogateescape") for a in data[i + 2:i + 2 + n]]))
        i += 2 + n
    return out


def cli(argv, cwd):
    p = subprocess.run([BIN] + argv, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=300)
    return p.returncode, p.stdout.decode("utf-8"), p.stderr.decode("utf-8")


def same(resp, expected, what, fails):
    got = (resp["exit"], resp["stdout"], resp["stderr"])
    if got != expected:
        fails.append((what, expected, got))


def inline_value(token, key, idx):
    """(request value, file name, bytes) for a token that names an inlinable file, else None."""
    if not os.path.isfile(token):
        return None
    data = open(token, "rb").read()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return None  # binary PLY / STL: by path only
    base = os.path.basename(token)
    if base.endswith(".json"):
        try:
            json.loads(text)
        except ValueError:
            return None  # not JSON: a syntax-error fixture keeps its own bytes as text below
        flat = text.replace("\r", " ").replace("\n", " ")
        name = key + ("." + str(idx) if idx is not None else "") + ".json"
        return ("RAW", flat), name, flat.encode()
    return {"$text": text, "$name": base}, base, data


def encode(req, raws):
    """JSON text of req where ("RAW", text) values are spliced in verbatim."""
    s = json.dumps(req, separators=(",", ":"))
    for k, raw in raws.items():
        s = s.replace(json.dumps(k), raw, 1)
    return s


def main():
    rec = os.path.join(tempfile.mkdtemp(prefix="packoracle-serve-rec-"), "cases.bin")
    subprocess.run(["bash", os.path.join(HERE, "record_cli_cases.sh"), BIN, FIX, rec], check=True, timeout=600)
    cases = records(rec)
    srv = Server(BIN, "--jobs", "2")
    fails, n_path, n_inline, n_out, n_skip = [], 0, 0, 0, 0
    rid = 0
    commands = set()
    for cwd, argv in cases:
        tr = argv_to_args(argv)
        utf8 = all(not any(0xDC80 <= ord(ch) <= 0xDCFF for ch in a) for a in argv)  # JSON carries UTF-8 only
        if tr is None or not utf8 or any(a == "-" for a in argv) or cwd != os.getcwd():
            n_skip += 1
            continue
        command, args = tr
        files = [v for k, v in args.items() if k in INLINE_KEYS for v in (v if isinstance(v, list) else [v])]
        if any(f.startswith("/tmp/") and not os.path.exists(f) for f in files):
            n_skip += 1  # a temporary input the case file already removed
            continue
        rid += 1
        resp = srv.request({"id": rid, "command": command, "args": args})
        if OUTPUT_OPTIONS & set(args):
            n_out += 1  # serve writes no files: a typed error instead
            if not (resp["exit"] == 3 and '"code": "invalid_argument"' in resp["stdout"]):
                fails.append(("output option refused", argv, resp))
            continue
        same(resp, cli(argv, cwd), "path form: " + " ".join(argv), fails)
        n_path += 1
        commands.add(command)
        # inline form
        inl, raws, names, inline_argv = dict(args), {}, {}, [command]
        for k in list(args):
            if k not in INLINE_KEYS:
                continue
            vals = args[k] if isinstance(args[k], list) else [args[k]]
            new = []
            for i, v in enumerate(vals):
                r = inline_value(v, k, i if isinstance(args[k], list) else None)
                if r is None:
                    new.append(v)
                    continue
                val, name, data = r
                if isinstance(val, tuple):
                    marker = "@@RAW%d@@" % len(raws)
                    raws[marker] = val[1]
                    val = marker
                names[name] = data
                new.append(val)
            inl[k] = new if isinstance(args[k], list) else new[0]
        if not names:
            continue
        with tempfile.TemporaryDirectory(prefix="packoracle-serve-inline-") as d:
            for name, data in names.items():
                open(os.path.join(d, name), "wb").write(data)
            # the CLI argv of the inline request: file tokens replaced by the inline names
            mapping = {}
            for k in args:
                if k in INLINE_KEYS:
                    vals = args[k] if isinstance(args[k], list) else [args[k]]
                    for i, v in enumerate(vals):
                        r = inline_value(v, k, i if isinstance(args[k], list) else None)
                        if r is not None:
                            mapping.setdefault(v, []).append(r[1])
            cargv = [mapping[t].pop(0) if t in mapping and mapping[t] else t for t in argv]
            rid += 1
            line = encode({"id": rid, "command": command, "args": inl}, raws)
            srv.send_raw(line.encode() + b"\n")
            resp = srv.response_for(rid)
            same(resp, cli(cargv, d), "inline form: " + " ".join(argv), fails)
            n_inline += 1
    rc = srv.close()
    bad_path = len([f for f in fails if f[0].startswith("path")])
    bad_inline = len([f for f in fails if f[0].startswith("inline")])
    print("serve identity: %d CLI cases recorded; identical to the CLI: %d of %d path-form and %d of %d inline-form "
          "requests; %d output-option requests refused; %d skipped (stdin, global options, removed temporaries, "
          "non-UTF-8 argv); commands: %s" % (len(cases), n_path - bad_path, n_path, n_inline - bad_inline, n_inline,
                                             n_out, n_skip, " ".join(sorted(commands))))
    for what, exp, got in fails[:20]:
        print("FAIL:", what)
        print("  expected:", repr(exp)[:600])
        print("  got:     ", repr(got)[:600])
    need = {"validate", "nfp", "ifp", "feasible", "certify", "mesh-check", "proxy-check", "heightmap-check", "certify3d"}
    if need - commands:
        print("FAIL: no case compared for", sorted(need - commands))
        return 1
    if rc != 0:
        print("FAIL: server exit code", rc)
        return 1
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
