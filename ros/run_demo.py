#!/usr/bin/python3
"""Sends the goal of ~goal (a file of English sentences) to atomplan_node's
`execute` action, prints every feedback event and the result, and exits 0
when the goal was reached (6 otherwise, as `atomplan demo`)."""
import sys

import actionlib
import rospy
from atomplan_msgs.msg import ExecuteAction, ExecuteGoal


def main():
    rospy.init_node("atomplan_run_demo")
    goal = open(rospy.get_param("~goal")).read()
    client = actionlib.SimpleActionClient("execute", ExecuteAction)
    if not client.wait_for_server(rospy.Duration(60)):
        print("run_demo: no execute action server", flush=True)
        sys.exit(2)
    rospy.sleep(1.0)  # the operator's and the camera's topics connect
    client.send_goal(ExecuteGoal(goal=goal), feedback_cb=lambda f: print(f"[{f.event}] {f.text}", flush=True))
    client.wait_for_result()
    r = client.get_result()
    print(("The goal was reached" if r.reached else "The goal was not reached: " + r.why) +
          f" ({r.steps} steps, {r.replans} replans).", flush=True)
    sys.exit(0 if r.reached else 6)


if __name__ == "__main__":
    main()
