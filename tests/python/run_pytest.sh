#!/bin/sh
# CTest driver of the Python tests (cmake/post/python.cmake): run_pytest.sh PYTHON MODULE_DIR TEST_DIR [pytest args]
# Exit 77 (Skipped) when the pybind11 module was not built.
py="$1"; moddir="$2"; testdir="$3"; shift 3
if ! ls "$moddir"/packoracle/_core*.so >/dev/null 2>&1; then
  echo "SKIP: the Python module was not built (PACKORACLE_PYTHON=OFF or pybind11 missing)"
  exit 77
fi
cd "$testdir" || exit 1
PYTHONPATH="$moddir${PYTHONPATH:+:$PYTHONPATH}" exec "$py" -m pytest -q -p no:cacheprovider "$testdir" "$@"
