"""A minimal client of `packoracle serve` (issue #9, docs/serve.md), stdlib only.

Server(binary, *options) starts the server on stdin/stdout; Server(..., tcp=True) starts it with
--listen 127.0.0.1:0 and connects to the port it prints. request(obj) sends one line and returns
the decoded response (responses are matched by id, since they come in completion order).
"""
import json
import os
import select
import socket
import subprocess


class Server:
    def __init__(self, binary, *options, tcp=False, cwd=None):
        args = [binary, "serve", *options]
        if tcp:
            args += ["--listen", "127.0.0.1:0"]
        self.proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, cwd=cwd)
        self.sock = None
        if tcp:
            line = self.proc.stderr.readline().decode()
            assert "listening on 127.0.0.1:" in line, line
            port = int(line.rsplit(":", 1)[1])
            self.sock = socket.create_connection(("127.0.0.1", port))
            self.rfile = self.sock.makefile("rb")
            self.port = port
        else:
            self.rfile = self.proc.stdout
        self.pending = {}

    def send_raw(self, data: bytes):
        if self.sock is not None:
            self.sock.sendall(data)
        else:
            self.proc.stdin.write(data)
            self.proc.stdin.flush()

    def send(self, obj):
        self.send_raw(json.dumps(obj, separators=(",", ":")).encode() + b"\n")

    def receive(self):
        line = self.rfile.readline()
        if not line:
            raise EOFError("server closed the stream (exit %s)" % self.proc.poll())
        return json.loads(line)

    def response_for(self, rid):
        """Reads responses until the one with id rid (others are kept)."""
        key = json.dumps(rid)
        while key not in self.pending:
            r = self.receive()
            if r["id"] is None and rid is not None:
                raise ValueError("the server could not read request %r: %s" % (rid, r["stdout"]))
            self.pending[json.dumps(r["id"])] = r
        return self.pending.pop(key)

    def request(self, obj):
        self.send(obj)
        return self.response_for(obj.get("id"))

    def close(self):
        if self.sock is not None:
            self.sock.close()
            self.proc.terminate()
        else:
            self.proc.stdin.close()
        rc = self.proc.wait(timeout=60)
        return rc


# positional argument names per command (the CLI11 names, lower case; certify's is "LAYOUT"
# because "layout" is its --layout option)
POSITIONALS = {
    "validate": ["shape"], "nfp": ["fixed", "moving"], "ifp": ["sheet", "moving"], "feasible": ["problem"],
    "certify": ["LAYOUT"], "mesh-check": ["file"], "proxy-check": ["mesh"], "heightmap-check": ["mesh"],
    "certify3d": ["scene"],
}
FLAGS = {"--hull", "--require-simple", "--all-cells", "--resume"}
MULTI = {"--pieces"}


def argv_to_args(argv):
    """CLI argv (after the program name) -> (command, args dict with string tokens), or None."""
    if not argv or argv[0].startswith("-") or argv[0] not in POSITIONALS:
        return None
    command, rest = argv[0], argv[1:]
    args, pos, i = {}, [], 0
    while i < len(rest):
        t = rest[i]
        if t.startswith("--") and len(t) > 2:
            name, eq, val = t[2:].partition("=")
            if ("--" + name) in FLAGS:
                args[name] = True
            elif ("--" + name) in MULTI:
                vals = []
                while i + 1 < len(rest) and not rest[i + 1].startswith("--"):
                    vals.append(rest[i + 1]); i += 1
                args[name] = vals
            elif eq:
                args[name] = val
            elif i + 1 < len(rest):
                args[name] = rest[i + 1]; i += 1
            else:
                return None
        elif t.startswith("-") and t != "-":
            if t == "-o" and i + 1 < len(rest):
                args["output"] = rest[i + 1]; i += 1
            else:
                return None
        else:
            pos.append(t)
        i += 1
    names = POSITIONALS[command]
    if len(pos) > len(names):
        return None
    for n, v in zip(names, pos):
        args[n] = v
    return command, args
