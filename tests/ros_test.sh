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
kill "${ros_pids[0]}"; wait "${ros_pids[0]}" 2>/dev/null; ros_pids=()

# --kb: what one node was told is there for the next.
for round in 1 2; do
  "$build/atomplan_node" --domain "$src/domains/manipulation.scm" --kb "sqlite://$tmp/kb.db" >"$tmp/kb$round.log" 2>&1 &
  ros_pids+=($!)
  /usr/bin/python3 - "$round" <<'EOS' || rc=1
import sys, rospy
from atomplan_msgs.srv import GetState, Tell
rospy.init_node("atomplan_kb_client", anonymous=True)
rospy.wait_for_service("get_state", timeout=30)
if sys.argv[1] == "1":
    r = rospy.ServiceProxy("tell", Tell)("Gear7 is on Shaft2.")
    ok = r.understood
else:
    s = rospy.ServiceProxy("get_state", GetState)()
    ok = any(f.predicate == "on" and list(f.args) == ["Gear7", "Shaft2"] for f in s.facts)
print(("ok   " if ok else "FAIL ") + "--kb, node " + sys.argv[1] + (": told" if sys.argv[1] == "1" else ": still knows it"))
sys.exit(0 if ok else 1)
EOS
  kill "${ros_pids[0]}"; wait "${ros_pids[0]}" 2>/dev/null; ros_pids=()
done

# The paper's demo over ROS: a fresh atomplan_node, the simulated workcell
# with faults, and the operator's answers on a topic.
"$build/atomplan_sim_node" --example "$src/examples/paper-assembly" --fault-rate 0.3 --seed 3 >"$tmp/sim.log" 2>&1 &
ros_pids+=($!)
"$build/atomplan_node" --domain "$src/domains/manipulation.scm" --scene "$src/examples/paper-assembly/scene.scm" \
  >"$tmp/node2.log" 2>&1 &
ros_pids+=($!)
/usr/bin/python3 "$src/tests/ros_execute_client.py" "$src/examples/paper-assembly" || rc=1
for i in 0 1; do
  if ! kill -0 "${ros_pids[$i]}" 2>/dev/null; then echo "FAIL a node died:"; tail -5 "$tmp/sim.log" "$tmp/node2.log"; rc=1; fi
done
for p in "${ros_pids[@]}"; do kill "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
ros_pids=()

# The launch file: the paper's demo over ROS, with a scripted operator.
ROS_PACKAGE_PATH="$build/ros" timeout 180 roslaunch atomplan paper_demo.launch fault_rate:=0.3 seed:=5 \
  >"$tmp/launch.log" 2>&1
if grep -q "The goal was reached" "$tmp/launch.log" && grep -q "\[question\] Where is SnapRing2?" "$tmp/launch.log"; then
  echo "ok   roslaunch atomplan paper_demo.launch: the goal was reached"
else
  echo "FAIL roslaunch atomplan paper_demo.launch:"; grep -vE "^\s*$" "$tmp/launch.log" | tail -15; rc=1
fi
exit $rc
