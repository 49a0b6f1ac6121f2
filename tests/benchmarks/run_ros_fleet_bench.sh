#!/usr/bin/env bash
# undertow-ros's CPU for a fleet: N vehicles (default 100) at R Hz (default
# 50) for S seconds (default 20), against a private roscore. Prints the node's
# CPU time over the run as a share of one core, and how many of the odometry
# messages were answered. Usage: run_ros_fleet_bench.sh BUILD_DIR [N R S]
set -euo pipefail
build=$(realpath "${1:-build}")
n=${2:-100} rate=${3:-50} seconds=${4:-20}
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 UNDERTOW_PLUGIN_PATH=$build/lib/plugins
ROS_HOME=$(mktemp -d)
export ROS_HOME
pids=()
cleanup() { kill "${pids[@]}" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$ROS_HOME"; }
trap cleanup EXIT
roscore -p "$port" >"$ROS_HOME/roscore.log" 2>&1 & pids+=($!)
until rosparam list >/dev/null 2>&1; do sleep 0.1; done
vehicles=()
for ((i = 0; i < n; i++)); do vehicles+=(--vehicle "auv$i"); done
here=$(dirname "$(realpath "$0")")
"$build/bin/undertow-ros" --model "${UNDERTOW_ROS_BENCH_MODEL:-$here/../../examples/configs/vortex_default.json}" "${vehicles[@]}" \
  >"$ROS_HOME/node.log" 2>&1 & node=$!; pids+=($node)
ticks() { awk '{print $14 + $15}' "/proc/$node/stat"; }
sleep 2
"$build/bin/ros_fleet_load" "$n" "$rate" 2 >/dev/null # connections made, caches warm
before=$(ticks); t0=$(date +%s.%N)
read -r sent answered < <("$build/bin/ros_fleet_load" "$n" "$rate" "$seconds")
after=$(ticks); t1=$(date +%s.%N)
hz=$(getconf CLK_TCK)
/usr/bin/python3 - "$before" "$after" "$t0" "$t1" "$hz" "$n" "$rate" "$sent" "$answered" <<'PY'
import sys
b, a, t0, t1, hz, n, rate, sent, answered = sys.argv[1:]
cpu = (float(a) - float(b)) / float(hz)
wall = float(t1) - float(t0)
print(f"undertow-ros, {n} vehicles at {rate} Hz: {100 * cpu / wall:.1f} % of one core "
      f"({cpu:.2f} s CPU over {wall:.1f} s), {answered} of {sent} odometry messages answered")
PY
