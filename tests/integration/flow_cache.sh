#!/usr/bin/env bash
# The 3-D solution's disk cache (UNDERTOW_FLOW_CACHE): a second process reads
# what the first solved and gives the same bits; a damaged file is ignored,
# solved again and replaced.
set -euo pipefail
m2f=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
run() { "$m2f" builtin:sphere --sweep 0.5:4:5 --radiation --json --quiet | grep -v '"mesh"'; }
unset UNDERTOW_FLOW_CACHE
run >"$dir/none.json"
export UNDERTOW_FLOW_CACHE=$dir/cache
mkdir -p "$UNDERTOW_FLOW_CACHE"
run >"$dir/first.json"
files=("$UNDERTOW_FLOW_CACHE"/flow-*.bin)
[ "${#files[@]}" -eq 1 ] && [ -s "${files[0]}" ] || { echo "no cache file written" >&2; exit 1; }
run >"$dir/second.json"
cmp "$dir/none.json" "$dir/first.json"
cmp "$dir/first.json" "$dir/second.json"
size=$(stat -c %s "${files[0]}")
truncate -s $((size / 2)) "${files[0]}"
run >"$dir/damaged.json"
cmp "$dir/first.json" "$dir/damaged.json"
[ "$(stat -c %s "${files[0]}")" -eq "$size" ] || { echo "damaged cache file not replaced" >&2; exit 1; }
printf 'not a cache' >"${files[0]}"
run >"$dir/garbage.json"
cmp "$dir/first.json" "$dir/garbage.json"
echo "flow cache: ok"
