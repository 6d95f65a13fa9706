#!/usr/bin/env bash
# atomplan's ROS nodes against a real roscore: usage: ros_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$1; src=$2
tmp=$(mktemp -d)
. "$src/tests/ros_env.sh"
trap 'ros_stop; rm -rf "$tmp"' EXIT
export PYTHONPATH="$build/ros/python${PYTHONPATH:+:$PYTHONPATH}"
ros_start_core || exit 1
"$build/atomplan_node" --domain "$src/domains/manipulation.scm" >"$tmp/node.log" 2>&1 &
ros_pids+=($!)
/usr/bin/python3 "$src/tests/ros_client.py" "$src/examples/paper-assembly"
rc=$?
if ! kill -0 "${ros_pids[0]}" 2>/dev/null; then echo "FAIL atomplan_node died:"; tail -5 "$tmp/node.log"; rc=1; fi
exit $rc
