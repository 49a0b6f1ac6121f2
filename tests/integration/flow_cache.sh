#!/usr/bin/env bash
# The 3-D solution's disk cache (UNDERTOW_FLOW_CACHE): a second process reads
# what the first solved and gives the same bits; a damaged file is ignored,
# solved again and replaced; nothing planted in the folder is followed,
# blocked on or trusted.
set -euo pipefail
m2f=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# A solution of 600 panels: what is tested is the file, not the solve (a
# run is 11 s under ASan at the default 3000, 4 s at 600).
printf '{"flow_panels": 600}' >"$dir/config.json"
run() { "$m2f" builtin:sphere --config "$dir/config.json" --sweep 0.5:4:5 --radiation --json --quiet | grep -v '"mesh"'; }
export UNDERTOW_FLOW_CACHE=off
run >"$dir/none.json"
# On by default, in the user's cache folder.
UNDERTOW_FLOW_CACHE= XDG_CACHE_HOME=$dir/xdg run >"$dir/default.json"
cmp "$dir/none.json" "$dir/default.json"
[ -n "$(ls "$dir/xdg/undertow"/flow-*.bin 2>/dev/null)" ] || { echo "no cache by default" >&2; exit 1; }
[ "$(stat -c %a "$dir/xdg/undertow")" = 700 ] || { echo "default cache folder not 0700" >&2; exit 1; }
# Bounded: with a bound below one file, a second body's solution replaces the first's.
UNDERTOW_FLOW_CACHE= XDG_CACHE_HOME=$dir/xdg UNDERTOW_FLOW_CACHE_MAX_MB=0.001 \
  "$m2f" builtin:spheroid_4 --json --quiet >/dev/null
[ "$(ls "$dir/xdg/undertow"/flow-*.bin | wc -l)" -eq 1 ] || { echo "the cache outgrew its bound" >&2; exit 1; }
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
cp "${files[0]}" "$dir/good.bin"

# The folder is made private.
[ "$(stat -c %a "$UNDERTOW_FLOW_CACHE")" = 700 ] || { echo "cache folder not made 0700" >&2; exit 1; }

# The right header with wrong numbers: one double in the middle changed.
printf '\x7f' | dd of="${files[0]}" bs=1 seek=$((size - 1000)) conv=notrunc status=none
run >"$dir/tampered.json"
cmp "$dir/first.json" "$dir/tampered.json"
cmp "$dir/good.bin" "${files[0]}" || { echo "tampered cache file accepted or not replaced" >&2; exit 1; }

# A FIFO at the file's name is not waited on.
rm "${files[0]}" && mkfifo "${files[0]}"
timeout 120 bash -c "$(declare -f run); m2f='$m2f' dir='$dir' run" >"$dir/fifo.json" ||
  { echo "a FIFO at the cache file's name blocked the model" >&2; exit 1; }
cmp "$dir/first.json" "$dir/fifo.json"

# A link planted at every temporary name a process id would give is not
# followed: the file it points to stays as it was. A temporary whose process
# is gone (one started and reaped here) is removed by the next process; those
# of live processes (other tests', in a parallel run) are left alone.
rm -f "${files[0]}"
printf 'victim' >"$dir/victim"
name=$(basename "${files[0]}")
sh -c 'exit 0' & gone=$!
wait "$gone"
touch "$UNDERTOW_FLOW_CACHE/$name.tmp$gone.abcdef"
next=$(($(sh -c 'echo $$') + 1))
for ((p = next; p < next + 3000; ++p)); do
  [ "$p" = "$gone" ] || ln -s "$dir/victim" "$UNDERTOW_FLOW_CACHE/$name.tmp$p"
done
run >"$dir/links.json"
cmp "$dir/first.json" "$dir/links.json"
[ "$(cat "$dir/victim")" = victim ] || { echo "the cache wrote through a planted link" >&2; exit 1; }
cmp "$dir/good.bin" "${files[0]}"
[ ! -e "$UNDERTOW_FLOW_CACHE/$name.tmp$gone.abcdef" ] ||
  { echo "an abandoned temporary (process $gone, gone) was left" >&2; exit 1; }
find "$UNDERTOW_FLOW_CACHE" -name "$name.tmp*" -delete

# A folder that is another user's is not used, and the model says so.
if [ "$(id -u)" = 0 ] && id nobody >/dev/null 2>&1; then
  other=$dir/others && mkdir "$other" && chown nobody "$other"
  UNDERTOW_FLOW_CACHE=$other "$m2f" builtin:sphere --json >"$dir/other.json" 2>"$dir/other.err"
  grep -q "3-D flow cache: the folder $other is not this user's" "$dir/other.json" "$dir/other.err" ||
    { echo "another user's cache folder used silently" >&2; exit 1; }
  [ -z "$(ls -A "$other")" ] || { echo "wrote into another user's folder" >&2; exit 1; }
fi
echo "flow cache: ok"
