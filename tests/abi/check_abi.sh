#!/usr/bin/env bash
# The ABI gate. Compares the built libraries with the baselines in abi/:
#  - the exported symbol list must equal abi/<lib>.symbols exactly;
#  - abidiff must find no incompatible change against abi/<lib>.abi;
#  - the interface version in env.h must equal the one the baseline was made
#    for (abi/interface_version), so a deliberate break bumps both together.
# Regenerate baselines on purpose with: tests/abi/update_abi_baseline.sh BUILD
set -euo pipefail
src=$1
build=$2
fail=0

header_version=$(sed -n 's/^#define ENV_INTERFACE_VERSION_\(MAJOR\|MINOR\) \([0-9]*\)/\2/p' \
  "$src/include/undertow/env.h" | paste -sd. -)
baseline_version=$(cat "$src/abi/interface_version")
if [[ "$header_version" != "$baseline_version" ]]; then
  echo "ABI gate: env.h declares interface $header_version but abi/ holds the baseline of" \
       "$baseline_version; regenerate the baseline with the version bump"
  fail=1
fi

check() {
  local lib=$1 name=$2
  local syms
  syms=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sort)
  if ! diff -u "$src/abi/$name.symbols" <(echo "$syms"); then
    echo "ABI gate: exported symbols of $name differ from abi/$name.symbols"
    fail=1
  fi
  local rc=0
  abidiff --exported-interfaces-only --drop-private-types --headers-dir2 "$src/include" \
    "$src/abi/$name.abi" "$lib" > "$build/abidiff_$name.txt" 2>&1 || rc=$?
  # abidiff's exit code is a bit field: 4 = some change, 8 = incompatible.
  if (( rc & 1 )) || (( rc & 2 )); then
    echo "ABI gate: abidiff failed to run on $name (exit $rc)"
    cat "$build/abidiff_$name.txt"
    fail=1
  elif (( rc & 8 )); then
    echo "ABI gate: INCOMPATIBLE change in $name:"
    cat "$build/abidiff_$name.txt"
    fail=1
  elif (( rc & 4 )); then
    echo "ABI gate: $name changed compatibly (see $build/abidiff_$name.txt)"
    # A changed struct layout is reported as a compatible 'change' by
    # abidiff when only pointers to it cross the boundary; public structs
    # are part of the contract, so any type change fails too.
    if grep -q "type size changed\|offset changed\|type of .* changed\|parameter .* type" \
        "$build/abidiff_$name.txt"; then
      echo "ABI gate: a public type changed in $name:"
      cat "$build/abidiff_$name.txt"
      fail=1
    fi
  fi
}

check "$build/lib/plugins/libundertow_uniform.so" libundertow_uniform
check "$build/lib/libundertow.so" libundertow

# Every plugin exports the same names as the reference plugin.
for so in "$build"/lib/plugins/libundertow_*.so; do
  if ! diff -u "$src/abi/libundertow_uniform.symbols" \
      <(nm -D --defined-only "$so" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sort); then
    echo "ABI gate: $(basename "$so") exports other names than the plugin ABI"
    fail=1
  fi
done

if (( fail )); then exit 1; fi
echo "ABI gate: interface $header_version, symbols and types match the baseline"
