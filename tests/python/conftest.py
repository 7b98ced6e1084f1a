"""pytest configuration of the Python tests (issue #9): Hypothesis profiles and the findings log.

Profiles: "fixed" (default; derandomize=True: the same examples on every run, as CTest's fixed
RapidCheck seed) and "fresh" (run_pytest.sh --fresh-seed: --hypothesis-seed=$PACKORACLE_FRESH_SEED,
printed). Findings (Clipper / GEOS disagreeing with the exact answer) are printed at the end and,
when PACKORACLE_FINDINGS names a file, appended to it as JSON lines.
"""
import json
import os
import sys

from hypothesis import HealthCheck, settings

sys.path.insert(0, os.path.dirname(__file__))

# test_dask.py starts a real 2-worker LocalCluster: CTest runs it once as its own test (python.dask).
collect_ignore = ["test_dask.py"]

_common = dict(deadline=None, database=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large])
settings.register_profile("fixed", derandomize=True, max_examples=int(os.environ.get("PACKORACLE_HYPOTHESIS_EXAMPLES", "60")), **_common)
settings.register_profile("fresh", derandomize=False, max_examples=int(os.environ.get("PACKORACLE_HYPOTHESIS_EXAMPLES", "60")), **_common)
settings.load_profile("fixed")

FINDINGS = []


def record(kind, **fields):
    """Records a disagreement of another library with the exact answer (never fails a test)."""
    entry = dict(kind=kind, **fields)
    FINDINGS.append(entry)
    path = os.environ.get("PACKORACLE_FINDINGS")
    if path:
        with open(path, "a") as f:
            f.write(json.dumps(entry, default=str) + "\n")


def pytest_configure(config):
    config.addinivalue_line("markers", "property: a Hypothesis property (fixed seed, or --fresh-seed)")


def pytest_terminal_summary(terminalreporter):
    if not FINDINGS:
        return
    kinds = {}
    for f in FINDINGS:
        kinds.setdefault(f["kind"], []).append(f)
    terminalreporter.section("disagreements with the exact answer (recorded, not failures)")
    for kind, fs in sorted(kinds.items()):
        terminalreporter.write_line("%s: %d example(s); first: %s" % (kind, len(fs), json.dumps(fs[0], default=str)))
