#!/usr/bin/env bash
# Runs a rostest against a private ROS master: a free port, its own ROS_HOME,
# the master stopped on every exit. Usage: run_rostest.sh BUILD_DIR TEST_FILE [ARG:=VALUE...]
set -euo pipefail
build=$(realpath "$1")
test_file=$(realpath "$2")
shift 2
here=$(dirname "$(realpath "$0")")
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1
ROS_HOME=$(mktemp -d)
export ROS_HOME
export ROS_PACKAGE_PATH=$build/ros:$here${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}
export UNDERTOW_PYTHON=$build/python UNDERTOW_PLUGIN_PATH=$build/lib/plugins
roscore -p "$port" >"$ROS_HOME/roscore.log" 2>&1 &
master=$!
cleanup() {
  kill "$master" 2>/dev/null || true
  wait "$master" 2>/dev/null || true
  rm -rf "$ROS_HOME"
}
trap cleanup EXIT
for _ in $(seq 1 100); do
  if rosparam list >/dev/null 2>&1; then break; fi
  if ! kill -0 "$master" 2>/dev/null; then cat "$ROS_HOME/roscore.log"; exit 1; fi
  sleep 0.1
done
rostest --reuse-master "$test_file" "$@"
