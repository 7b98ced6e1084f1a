"""packoracle.dask — certify a batch LIST over a Dask bag of shards (issue #9, docs/distributed.md).

Each shard is one `packoracle certify --batch LIST --shard I/N --resume` run in a Dask worker (so
the workers need the packoracle CLI and read access to LIST and its files, not the Python module);
the shards' JSON Lines come back to the client, and `packoracle merge` joins them in LIST order,
checking that every entry has exactly one result. The merged bytes equal one single-process
`certify --batch LIST` with the same options, and so does the exit code.

    from distributed import Client, LocalCluster
    from packoracle.dask import certify_batch
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        result = certify_batch("list.txt", client=client, shards=8, options=["--numbers", "binary32"])
    result.exit_code, result.jsonl   # 0 all feasible, 1 an infeasible one, 4 undecided, 3 an input error
"""
import os
import shutil
import socket
import subprocess
import tempfile
from dataclasses import dataclass, field

# exit codes of `certify --batch` that are results (docs/distributed.md); others are failures
RESULT_EXIT_CODES = (0, 1, 3, 4)


@dataclass
class ShardResult:
    index: int
    exit_code: int
    jsonl: bytes
    host: str = ""
    pid: int = 0


@dataclass
class BatchResult:
    exit_code: int                     # the exit code one `certify --batch LIST` returns
    jsonl: bytes                       # the merged JSON Lines, in LIST order
    shards: list = field(default_factory=list)  # ShardResult per shard (jsonl emptied)


def _binary(binary):
    b = binary or os.environ.get("PACKORACLE_CLI") or shutil.which("packoracle")
    if not b:
        raise FileNotFoundError("packoracle CLI not found: pass binary= or set PACKORACLE_CLI")
    return b


def certify_shard(index, count, list_path, binary=None, options=(), jobs=1, workdir=None):
    """Runs one shard in this process's machine; returns its JSON Lines. Used by the Dask tasks."""
    b = _binary(binary)
    d = tempfile.mkdtemp(prefix="packoracle-shard-", dir=workdir)
    out = os.path.join(d, "shard-%d.jsonl" % index)
    try:
        p = subprocess.run([b, "certify", "--batch", list_path, "--shard", "%d/%d" % (index, count), "--resume",
                            "--jobs", str(jobs), "-o", out, *options],
                           stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode not in RESULT_EXIT_CODES or not os.path.exists(out):
            raise RuntimeError("shard %d/%d: packoracle exit %d: %s" % (index, count, p.returncode,
                                                                       (p.stdout + p.stderr).decode(errors="replace")[-2000:]))
        with open(out, "rb") as f:
            data = f.read()
        return ShardResult(index, p.returncode, data, socket.gethostname(), os.getpid())
    finally:
        shutil.rmtree(d, ignore_errors=True)


def merge_shards(list_path, shard_results, binary=None):
    """`packoracle merge` of the shards' JSON Lines: BatchResult (raises on a missing/duplicated entry)."""
    b = _binary(binary)
    with tempfile.TemporaryDirectory(prefix="packoracle-merge-") as d:
        paths = []
        for s in sorted(shard_results, key=lambda s: s.index):
            path = os.path.join(d, "shard-%d.jsonl" % s.index)
            with open(path, "wb") as f:
                f.write(s.jsonl)
            paths.append(path)
        merged = os.path.join(d, "all.jsonl")
        p = subprocess.run([b, "merge", "--list", list_path, *paths, "-o", merged],
                           stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if not os.path.exists(merged):
            raise RuntimeError("packoracle merge failed (exit %d): %s" % (p.returncode, p.stdout.decode(errors="replace")))
        with open(merged, "rb") as f:
            data = f.read()
    shards = [ShardResult(s.index, s.exit_code, b"", s.host, s.pid) for s in shard_results]
    return BatchResult(p.returncode, data, shards)


def certify_batch(list_path, client=None, shards=None, binary=None, options=(), jobs_per_shard=1, workdir=None):
    """Certifies LIST (an absolute path the workers can read) over a Dask bag of `shards` shards.

    client: a distributed.Client (None = Dask's default scheduler); shards: default the cluster's
    total threads (or 4); options: extra `certify` options (e.g. ["--touching", "forbidden"]).
    """
    import dask.bag as db

    list_path = os.path.abspath(list_path)
    if shards is None:
        shards = sum(client.nthreads().values()) if client is not None else 4
    bag = db.from_sequence(range(shards), npartitions=shards).map(
        certify_shard, count=shards, list_path=list_path, binary=binary, options=tuple(options), jobs=jobs_per_shard,
        workdir=workdir)
    results = client.compute(bag).result() if client is not None else bag.compute()
    return merge_shards(list_path, results, binary)
