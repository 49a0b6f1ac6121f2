#!/usr/bin/env bash
# Writes the ABI baselines in abi/ from a build. Run only for a deliberate
# change, together with the version bump in include/undertow/env.h.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build}
sed -n 's/^#define ENV_INTERFACE_VERSION_\(MAJOR\|MINOR\) \([0-9]*\)/\2/p' \
  "$src/include/undertow/env.h" | paste -sd. - > "$src/abi/interface_version"
for pair in "lib/plugins/libundertow_uniform.so:libundertow_uniform" "lib/libundertow.so:libundertow"; do
  lib=$build/${pair%%:*}
  name=${pair##*:}
  nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sort > "$src/abi/$name.symbols"
  abidw --exported-interfaces-only --drop-private-types --no-corpus-path --no-comp-dir-path --headers-dir "$src/include" --out-file "$src/abi/$name.abi" "$lib"
done
echo "baselines written for interface $(cat "$src/abi/interface_version")"
