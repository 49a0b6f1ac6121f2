#!/usr/bin/env bash
# Issue 18 item 17: a tool never replaces a user's file without --force, a
# write that fails exits 1, and nothing partial is left behind. A full disk
# is made with a file-size limit (ulimit -f, SIGXFSZ ignored so that write
# returns EFBIG as on ENOSPC).
#   cli_outputs_never_destroy.sh UNDERTOW SOURCE_DIR [MESH2FORCES]
set -uo pipefail
undertow=$1 src=$2 mesh2forces=${3:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
model="$src/examples/configs/waves_full_model.json"
fk_model="$src/examples/configs/waves_fk_only_model.json"
grid=(--omegas 0.8,1.4,2.0 --headings 0,180 --speeds 0)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# synthesize-waves: refuses an existing file, replaces it with --force.
echo "the user's own table" >"$dir/table.csv"
out=$("$undertow" synthesize-waves --config "$model" --out "$dir/table.csv" "${grid[@]}" 2>&1)
[[ $? -eq 1 && $out == *"--force"* ]] || fail "synthesize-waves replaced a file without --force: $out"
[[ $(cat "$dir/table.csv") == "the user's own table" ]] || fail "the user's table was changed"
"$undertow" synthesize-waves --config "$model" --out "$dir/table.csv" "${grid[@]}" --force 2>/dev/null ||
  fail "synthesize-waves --force failed"
grep -q omega_rad_s "$dir/table.csv" || fail "--force did not write the table"

# synthesize-waves on a full disk: exit 1, no partial file, no temporary.
out=$(trap '' XFSZ; ulimit -f 1; "$undertow" synthesize-waves --config "$model" --out "$dir/full.csv" \
  --omegas 0.5,0.8,1.1,1.4,1.7,2.0,2.3 --headings 0,45,90,135,180 --speeds 0,1 2>&1)
status=$?
[[ $status -eq 1 && $out == *"write failed"* ]] || fail "a full disk gave exit $status: $out"
[[ ! -e $dir/full.csv ]] || fail "a partial table was left"
[[ -z $(ls -A "$dir" | grep '\.tmp-') ]] || fail "a temporary was left: $(ls -A "$dir")"

# Issue 25, item 11: what a killed run left (its process gone) is removed by
# the next run in that folder, and said; a live process's temporaries stay.
sleep 30 & live=$!
touch "$dir/.old.csv.tmp-4194301" "$dir/.live.csv.tmp-$live"
mkdir -p "$dir/.staging-4194302/figures"
out=$("$undertow" synthesize-waves --config "$model" --out "$dir/later.csv" "${grid[@]}" 2>&1) ||
  fail "synthesize-waves after a killed run failed: $out"
[[ ! -e $dir/.old.csv.tmp-4194301 && ! -e $dir/.staging-4194302 ]] ||
  fail "a killed run's temporaries were left: $(ls -A "$dir")"
[[ -e $dir/.live.csv.tmp-$live ]] || fail "a running process's temporary was removed"
[[ $out == *"removed $dir/.old.csv.tmp-4194301, left by a run that ended"* ]] ||
  fail "the removal was not said: $out"
kill $live 2>/dev/null; rm -f "$dir/.live.csv.tmp-$live"

# diagnose --report: refuses a folder that holds a report, --force replaces it.
mkdir -p "$dir/report"
echo "# my notes" >"$dir/report/report.md"
out=$("$undertow" diagnose --config "$fk_model" --data "$dir/table.csv" --report "$dir/report" --quiet 2>&1)
[[ $? -eq 1 && $out == *"report.md exists; give --force"* ]] || fail "diagnose replaced report.md: $out"
[[ $(cat "$dir/report/report.md") == "# my notes" ]] || fail "the user's report.md was changed"
"$undertow" diagnose --config "$fk_model" --data "$dir/table.csv" --report "$dir/report" --quiet --force \
  >/dev/null 2>&1 || fail "diagnose --force failed"
grep -q "undertow diagnose" "$dir/report/report.md" || fail "--force did not write the report"

# diagnose --report on a full disk: exit 1, the folder as it was. 1 KB
# stops report.md itself; 8 KB lets it through and stops the first PNG
# (where the build draws figures).
limits=(1)
ls "$dir/report" | grep -q '\.png$' && limits+=(8)
for kb in "${limits[@]}"; do
  mkdir -p "$dir/full_report_$kb"
  out=$(trap '' XFSZ; ulimit -f "$kb"; "$undertow" diagnose --config "$fk_model" --data "$dir/table.csv" \
    --report "$dir/full_report_$kb" --quiet 2>&1)
  status=$?
  [[ $status -eq 1 ]] || fail "a report on a disk full at $kb KB gave exit $status: $out"
  [[ -z $(ls -A "$dir/full_report_$kb") ]] ||
    fail "a partial report was left at $kb KB: $(ls -A "$dir/full_report_$kb")"
done

# mesh2forces --figures: a figure set appears whole or not at all, and
# replaces nothing without --force (skipped where figures are not built).
if [[ -n $mesh2forces ]]; then
  m2f=("$mesh2forces" builtin:remus100 --sweep 0.5:3:4 --quiet)
  if "${m2f[@]}" --figures "$dir/figs" >/dev/null 2>&1; then
    echo "an older figure" >"$dir/older.png"
    cp "$dir/older.png" "$dir/figs/strips.png"
    before=$(ls "$dir/figs" | sort)
    out=$("${m2f[@]}" --figures "$dir/figs" 2>&1)
    [[ $? -eq 1 && $out == *"exists; give --force"* ]] || fail "mesh2forces replaced a figure: $out"
    cmp -s "$dir/older.png" "$dir/figs/strips.png" || fail "the older figure was changed"
    [[ $(ls -A "$dir/figs" | sort) == "$before" ]] || fail "mesh2forces left files: $(ls -A "$dir/figs")"
    "${m2f[@]}" --figures "$dir/figs" --force >/dev/null 2>&1 || fail "mesh2forces --force failed"
    ! cmp -s "$dir/older.png" "$dir/figs/strips.png" || fail "--force did not replace the figure"
  else
    echo "mesh2forces draws no figures in this build: its part skipped"
  fi
fi

if ((failures)); then exit 1; fi
echo "no file replaced without --force, every failed write exited 1 and left nothing"
