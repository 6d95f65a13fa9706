# Sourced by the ROS tests and benchmarks: a real roscore of their own on
# loopback and a free port, ROS_MASTER_URI set for this shell only, stopped
# by ros_stop. Needs $tmp. Exit 77 when ROS is not installed.
if ! command -v roscore >/dev/null || [ ! -x /usr/bin/python3 ]; then
  echo "no ROS 1 (apt install ros-core python3-rospy, scripts/install-deps.sh)" >&2
  exit 77
fi
export ROS_HOME="$tmp/ros-home" ROS_LOG_DIR="$tmp/ros-log" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
unset ROS_NAMESPACE
mkdir -p "$ROS_HOME" "$ROS_LOG_DIR"
ros_pids=()
ros_start_core() {
  local attempt
  for attempt in 1 2 3 4 5; do
    ros_port=$((20000 + RANDOM % 40000))
    export ROS_MASTER_URI="http://127.0.0.1:$ros_port"
    roscore -p "$ros_port" >"$tmp/roscore.log" 2>&1 &
    ros_core_pid=$!
    for _ in $(seq 1 200); do
      if /usr/bin/python3 -c "import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)" 2>/dev/null; then
        return 0
      fi
      kill -0 "$ros_core_pid" 2>/dev/null || break
      sleep 0.05
    done
    kill "$ros_core_pid" 2>/dev/null; wait "$ros_core_pid" 2>/dev/null
  done
  echo "roscore did not start:" >&2; tail -5 "$tmp/roscore.log" >&2
  return 1
}
ros_stop() {
  local p
  for p in "${ros_pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${ros_pids[@]}"; do wait "$p" 2>/dev/null; done
  if [ -n "${ros_core_pid:-}" ]; then
    kill -INT "$ros_core_pid" 2>/dev/null
    for _ in $(seq 1 100); do kill -0 "$ros_core_pid" 2>/dev/null || break; sleep 0.05; done
    kill -9 "$ros_core_pid" 2>/dev/null; wait "$ros_core_pid" 2>/dev/null
  fi
  # roscore's children (rosmaster, rosout) exit with it; make sure.
  pkill -9 -f "rosmaster --core -p $ros_port" 2>/dev/null || true
  pkill -9 -f "rosout.*__master:=http://127.0.0.1:$ros_port" 2>/dev/null || true
}
