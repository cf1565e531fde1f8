#!/usr/bin/env bash
# Builds and tests the Python bindings in a fresh virtual environment:
#
#   crates/pickarm-py/ci.sh [VENV]        (default VENV: /tmp/pickarm-py-venv)
#
# Creates VENV (emptied if it exists), installs maturin, numpy, pytest, dask[distributed],
# pandas, matplotlib and pymoo (the NSGA-II peer), then `pip install ./crates/pickarm-py`
# (a release build of the extension, through maturin), and runs the tests. The tests
# compare with the CLI's --json output: PICKARM_BIN (default target/release/pickarm at the
# repository root) is built with cargo when it does not exist. PYTHON picks the
# interpreter (default python3, at least 3.9). CARGO_TARGET_DIR and CARGO_BUILD_JOBS are
# honoured by both builds.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="${1:-/tmp/pickarm-py-venv}"
python="${PYTHON:-python3}"

echo "== fresh virtual environment: $venv"
"$python" -m venv --clear "$venv"
pip=("$venv/bin/python" -m pip --disable-pip-version-check)
"${pip[@]}" install --quiet maturin numpy pytest "dask[distributed]" pandas matplotlib pymoo

echo "== pip install ./crates/pickarm-py"
(cd "$root" && "${pip[@]}" install ./crates/pickarm-py)

if [[ -z "${PICKARM_BIN:-}" ]]; then
    PICKARM_BIN="$root/target/release/pickarm"
    if [[ ! -x "$PICKARM_BIN" ]]; then
        echo "== building the CLI (for the --json comparisons)"
        (cd "$root" && env -u CARGO_TARGET_DIR cargo build --release --bin pickarm)
    fi
fi
export PICKARM_BIN

echo "== pytest (CLI: $PICKARM_BIN)"
cd "$root"
"$venv/bin/python" -m pytest "$here/tests" -v -rs "${@:2}"
