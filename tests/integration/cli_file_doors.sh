#!/usr/bin/env bash
# Issue 18 item 3: every file a tool reads is a regular file of bounded size,
# or the tool exits 1 at once and says what the path is. Each run is under
# `timeout`, so a reader that blocks on the FIFO fails this test instead of
# hanging it.
#   cli_file_doors.sh UNDERTOW MESH2FORCES SOURCE_DIR [MUJOCO_HOST]
set -uo pipefail
undertow=$1 mesh2forces=$2 src=$3 mujoco_host=${4:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkfifo "$dir/pipe"
printf '{"plugin": "vortex", "config_file": "%s"}\n' "$dir/pipe" >"$dir/model_fifo.json"
failures=0
expect() { # expect WORDS COMMAND...
  local words=$1
  shift
  local out status
  out=$(timeout 20 "$@" 2>&1 </dev/null)
  status=$?
  if [[ $status -ne 1 || $out != *"$words"* ]]; then
    echo "FAIL (exit $status, wanted 1 and \"$words\"): $*"
    echo "$out" | head -n 3
    failures=$((failures + 1))
  fi
}
model="$src/examples/configs/vortex_default.json"
data="$src/tests/fuzz/corpus/records/current.csv"
for path in "$dir/pipe" /dev/zero "$dir"; do
  case $path in
  */pipe) kind=pipe ;; /dev/zero) kind=device ;; *) kind=folder ;;
  esac
  expect "$kind" "$undertow" eval vortex --config "$path" --at 0,0,-1
  expect "$kind" "$undertow" diagnose --config "$model" --data "$path" --quiet
  expect "$kind" "$undertow" diagnose --config "$path" --data "$data" --quiet
  expect "$kind" "$mesh2forces" "$src/meshes/remus100_hull.stl" --config "$path"
done
expect pipe "$undertow" diagnose --config "$dir/model_fifo.json" --data "$data" --quiet
# Issue 25, item 15: the MuJoCo host blocked on a FIFO named as its mesh, and
# {"plugin": 5} gave the JSON library's raw message.
if [[ -n $mujoco_host ]]; then
  expect "not a regular file" "$mujoco_host" --mesh "$dir/pipe" --quiet
fi
printf '{"plugin": 5}\n' >"$dir/model_number.json"
expect '"plugin" must be a plugin'"'"'s name (a string), got 5' \
  "$undertow" diagnose --config "$dir/model_number.json" --data "$data" --quiet
if ((failures)); then
  echo "$failures door(s) let a FIFO, a device or a folder in"
  exit 1
fi
echo "every door refused FIFOs, devices and folders"
