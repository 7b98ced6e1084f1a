#!/usr/bin/python3
"""packoracle.dask on a real distributed.LocalCluster (2 worker processes on 127.0.0.1), issue #9:
the sparrow corpus (the files of esicup/solutions/exact_check.csv, as the certify corpus test reads
them) certified over a bag of 4 shards must merge to the single-process `certify --batch` output,
byte for byte, with the same exit code, and both workers must have run shards.
Run: test_dask.py BINARY [DATA]  or pytest with PACKORACLE_CLI / PACKORACLE_DATA set.
Exit 77 (CTest: skipped) when dask/distributed or the data is missing.
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))


class Skip(Exception):
    pass


def corpus_list(data, d):
    s = os.path.join(os.path.abspath(data), "esicup", "solutions")
    csv = os.path.join(s, "exact_check.csv")
    if not os.path.exists(csv):
        raise Skip(csv + " not found (set PACKORACLE_DATA)")
    lines = open(csv).read().splitlines()[1:]
    path = os.path.join(d, "corpus.txt")
    with open(path, "w") as f:
        for row in lines:
            f.write(os.path.join(s, row.split(",")[0][:-4] + ".solution.json") + "\n")
    return path, len(lines)


def run(binary, data):
    try:
        import distributed  # noqa: F401
        import dask  # noqa: F401
    except ImportError as e:
        raise Skip("dask / distributed not installed: %s" % e)
    from distributed import Client, LocalCluster
    try:
        from packoracle.dask import certify_batch
    except ImportError:  # a packoracle package without dask.py (or its extension) first on sys.path
        import importlib.util
        spec = importlib.util.spec_from_file_location(
            "packoracle_dask", os.path.join(HERE, "..", "..", "python", "packoracle", "dask.py"))
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        certify_batch = mod.certify_batch

    with tempfile.TemporaryDirectory(prefix="packoracle-dask-") as d:
        lst, n = corpus_list(data, d)
        single = os.path.join(d, "single.jsonl")
        p = subprocess.run([binary, "certify", "--batch", lst, "-o", single], stderr=subprocess.DEVNULL)
        want = open(single, "rb").read()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None) as cluster, Client(cluster) as client:
            res = certify_batch(lst, client=client, shards=4, binary=binary)
        assert res.jsonl == want, "merged shards differ from the single-process batch"
        assert res.exit_code == p.returncode, (res.exit_code, p.returncode)
        workers = {s.pid for s in res.shards}
        assert len(res.shards) == 4 and len(workers) == 2, "shards ran in worker processes %s" % workers
        print("dask: %d files in 4 shards on 2 workers (pids %s): merged = single batch (%d bytes), exit %d"
              % (n, sorted(workers), len(want), res.exit_code))


def _args():
    binary = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("PACKORACLE_CLI", "")
    data = os.environ.get("PACKORACLE_DATA") or (sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "..", "shared", "data"))
    return binary, data


def test_dask_shards_equal_single_batch():
    import pytest
    binary, data = _args()
    if not binary:
        pytest.skip("PACKORACLE_CLI not set")
    try:
        run(binary, data)
    except Skip as e:
        pytest.skip(str(e))


if __name__ == "__main__":
    try:
        run(*_args())
    except Skip as e:
        print("SKIP:", e)
        sys.exit(77)
