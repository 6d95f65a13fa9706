#!/usr/bin/python3
"""Round trips to atomplan_node's services over the loopback, from a rospy
client: `plan` on the paper's task (N calls), `tell` of new facts, and the
node's resident memory before and after many calls. Prints a Markdown table;
asserts nothing. Run by bench/ros_bench.sh, which starts roscore and the node.

    ros_bench.py EXAMPLE_DIR NODE_PID [PLAN_CALLS] [MANY_CALLS]
"""
import os
import sys
import time

import rospy
from atomplan_msgs.srv import Ask, GetState, Plan, Tell


def rss_kb(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def pct(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(p / 100.0 * len(v)))]


def main():
    example, pid = sys.argv[1], int(sys.argv[2])
    plan_calls = int(sys.argv[3]) if len(sys.argv) > 3 else 1000
    many = int(sys.argv[4]) if len(sys.argv) > 4 else 10000
    rospy.init_node("atomplan_bench_client", anonymous=True)
    for s in ("tell", "plan", "ask", "get_state"):
        rospy.wait_for_service(s, timeout=30)
    tell = rospy.ServiceProxy("tell", Tell, persistent=True)
    plan = rospy.ServiceProxy("plan", Plan, persistent=True)
    ask = rospy.ServiceProxy("ask", Ask, persistent=True)
    get_state = rospy.ServiceProxy("get_state", GetState, persistent=True)
    if not tell(open(os.path.join(example, "facts.txt")).read()).understood:
        sys.exit("ros_bench: the paper's facts were not understood")
    goal = open(os.path.join(example, "goal.txt")).read()
    # The round trip of an empty service (get_state) shows the transport's share.
    empty, plans, tells = [], [], []
    for _ in range(200):
        t = time.perf_counter(); get_state(); empty.append(time.perf_counter() - t)
    for _ in range(plan_calls):
        t = time.perf_counter()
        r = plan(goal, "", 0)
        plans.append(time.perf_counter() - t)
        if not r.solved:
            sys.exit("ros_bench: the paper's task was not solved: " + r.status)
    for i in range(300):
        t = time.perf_counter()
        r = tell(f"Part{i} is on the workbench.")
        tells.append(time.perf_counter() - t)
        if not r.understood:
            sys.exit("ros_bench: " + r.error)
    # Warm up, then the same many calls twice: memory must not grow between.
    growth = []
    for phase in range(6):
        start = rss_kb(pid)
        for i in range(many // 6):
            k = i % 3
            if k == 0:
                plan(goal, "", 0)
            elif k == 1:
                ask("Where is SnapRing1?")
            else:
                tell("SnapRing1 is on SnapRing2.")  # known: changes nothing
        growth.append((start, rss_kb(pid)))
    before, after = growth[1][0], growth[-1][1]
    ms = lambda s: f"{s * 1e3:.2f} ms"
    print(f"| atomplan_node over the loopback (rospy client, persistent connections) | median | p99 |")
    print("|---|---|---|")
    print(f"| get_state (the transport's share) | {ms(pct(empty, 50))} | {ms(pct(empty, 99))} |")
    print(f"| plan, the paper's task ({plan_calls} calls) | {ms(pct(plans, 50))} | {ms(pct(plans, 99))} |")
    print(f"| tell, one new fact a sentence (300 calls; Link Grammar's parse included) | {ms(pct(tells, 50))} | {ms(pct(tells, 99))} |")
    print(f"| resident memory, six rounds of {many // 6} calls (plan, ask, tell) | " +
          ", ".join(f"{a} -> {b} KB" for a, b in growth) + " | |")


if __name__ == "__main__":
    main()
