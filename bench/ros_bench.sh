#!/usr/bin/env bash
# Starts a roscore of its own on loopback and atomplan_node, then runs
# bench/ros_bench.py against it; stops both.   bench/ros_bench.sh BUILD_DIR [PLAN_CALLS] [MANY_CALLS]
set -u
build=$1; shift
src=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
. "$src/tests/ros_env.sh"
trap 'ros_stop; rm -rf "$tmp"' EXIT
export PYTHONPATH="$build/ros/python${PYTHONPATH:+:$PYTHONPATH}"
ros_start_core || exit 1
"$build/atomplan_node" --domain "$src/domains/manipulation.scm" >"$tmp/node.log" 2>&1 &
ros_pids+=($!)
/usr/bin/python3 "$src/bench/ros_bench.py" "$src/examples/paper-assembly" "${ros_pids[0]}" "$@"
