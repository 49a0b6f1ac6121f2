#!/usr/bin/env bash
# `pip install ./python` in a fresh virtual environment, offline (Debian's
# setuptools through --system-site-packages), then the README's Python line
# from another folder: the installed package finds this build's library.
#   pip_install.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir" "$src/python/build" "$src/python/undertow.egg-info"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$dir/venv"
UNDERTOW_BUILD_DIR=$build "$dir/venv/bin/pip" install -q --no-build-isolation --no-index "$src/python"
cd "$dir"
out=$(env -u PYTHONPATH "$dir/venv/bin/python" -c '
import numpy as np, undertow
assert undertow.__file__.startswith("'"$dir"'/venv/"), undertow.__file__
with undertow.open("vortex", {"seed": 3}) as m:
    print(m.current(0.0, np.array([[10.0, 20.0, -30.0]])).shape)')
[ "$out" = "(1, 3)" ] || { echo "the installed package answered: $out" >&2; exit 1; }
echo "pip install ./python: ok"
