#!/usr/bin/python3
"""A real ROS client (rospy, actionlib) of atomplan_node's `execute` action on
atomplan_sim_node's workcell: it answers the robot's questions on `answer`
with the paper's sentences, and checks the feedback sequence, the result and
the true world; then it cancels a second run.

    ros_execute_client.py EXAMPLE_DIR
"""
import os
import sys
import threading

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from atomplan_msgs.msg import ExecuteAction, ExecuteGoal
from std_msgs.msg import String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def main():
    example = sys.argv[1]
    rospy.init_node("atomplan_execute_client", anonymous=True)
    answers = [s.strip() + "." for s in open(os.path.join(example, "answers.txt")).read().split(".") if s.strip()]
    asked = []
    answering = [True]
    pub = rospy.Publisher("answer", String, queue_size=10, latch=False)

    def on_question(msg):
        asked.append(msg.data)
        if not answering[0]:
            return
        name = msg.data.replace("Where is ", "").replace("What is under ", "").rstrip("?")
        reply = next((a for a in answers if name in a), "I do not know.")
        pub.publish(String(reply))

    rospy.Subscriber("question", String, on_question)
    from atomplan_msgs.msg import Belief
    seen = rospy.wait_for_message("camera/facts", Belief, timeout=30)
    check("camera/facts: what the camera shows, as facts",
          any(f.predicate == "clear" and list(f.args) == ["SnapRing1"] for f in seen.facts), seen.facts)
    truth = {}
    rospy.Subscriber("truth", String, lambda m: truth.__setitem__("facts", m.data))
    client = actionlib.SimpleActionClient("execute", ExecuteAction)
    check("the execute action server is there", client.wait_for_server(rospy.Duration(30)))
    rospy.sleep(0.5)  # the subscriptions connect
    events = []
    goal = open(os.path.join(example, "goal.txt")).read()
    client.send_goal(ExecuteGoal(goal=goal), feedback_cb=lambda f: events.append((f.event, f.text, f.step.action, f.ok, f.step.english)))
    check("the run ends", client.wait_for_result(rospy.Duration(180)))
    r = client.get_result()
    check("the goal is reached", r is not None and r.reached, r)
    kinds = [e[0] for e in events]
    check("the robot asked about what it cannot see", any("SnapRing2" in q for q in asked), asked)
    check("feedback: what the camera showed", "camera" in kinds, kinds[:10])
    check("feedback: the questions", "question" in kinds, kinds[:10])
    starts = [e for e in events if e[0] == "step-start"]
    check("feedback: each step in English", starts and all(e[4].endswith(".") and " " in e[4] for e in starts), starts[:2])
    ends = [e for e in events if e[0] == "step-end"]
    check("feedback: each step starts and ends", len(starts) == len(ends) and len(starts) >= r.steps, (len(starts), len(ends), r.steps))
    order_ok = all(kinds.index("step-start") < i for i, k in enumerate(kinds) if k == "step-end") if starts else False
    check("feedback: a step ends after it starts", order_ok, kinds[:20])
    failed = [e for e in ends if not e[3]]
    check("faults were seen and replanned", not failed or (r.replans > 0 and "replan" in kinds), (len(failed), r.replans))
    rospy.sleep(0.5)
    facts = truth.get("facts", "")
    tower = [("SnapRing1", "workbench"), ("BearingSleeve1", "SnapRing1"), ("RecirculatingBallSleeve", "BearingSleeve1"),
             ("BearingSleeve2", "RecirculatingBallSleeve"), ("SnapRing2", "BearingSleeve2")]
    check("the true world holds the tower",
          all('(EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "%s") (ConceptNode "%s")))' % p in facts for p in tower),
          facts[:300])

    # A second run, cancelled after its first step starts.
    started = threading.Event()

    def on_feedback(f):
        if f.event == "step-start":
            started.set()

    client.send_goal(ExecuteGoal(goal="Put SnapRing2 on the workbench. Put SnapRing1 on the RedBin."), feedback_cb=on_feedback)
    check("the second run starts a step", started.wait(60), client.get_result())
    client.cancel_goal()
    check("the cancelled run ends", client.wait_for_result(rospy.Duration(60)))
    check("it ends as preempted", client.get_state() == GoalStatus.PREEMPTED, client.get_state())

    # A third run, cancelled while the robot waits for an answer: preempted at once, no question after it.
    from atomplan_msgs.srv import SetState
    rospy.wait_for_service("set_state", timeout=30)
    check("the belief forgotten", rospy.ServiceProxy("set_state", SetState)("").ok)
    answering[0] = False
    questioned = threading.Event()
    client.send_goal(ExecuteGoal(goal="Put SnapRing1 on the workbench."),
                     feedback_cb=lambda f: questioned.set() if f.event == "question" else None)
    check("the third run asks", questioned.wait(60), asked[-3:])
    before = len(asked)
    t0 = rospy.get_time()
    client.cancel_goal()
    check("cancelled while asking, the run ends within 2 s", client.wait_for_result(rospy.Duration(10))
          and rospy.get_time() - t0 < 2.0, rospy.get_time() - t0)
    check("it ends as preempted", client.get_state() == GoalStatus.PREEMPTED, client.get_state())
    rospy.sleep(0.5)
    check("no question after the cancel", len(asked) == before, asked[before:])
    finish()


if __name__ == "__main__":
    main()
