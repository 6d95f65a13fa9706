#!/usr/bin/python3
"""A real ROS client (rospy) of atomplan_node: the paper's sentences, a
question, a plan, and bad requests that must get error replies while the node
keeps serving. Prints one line per check; exits 1 if any fails.

    ros_client.py EXAMPLE_DIR
"""
import os
import sys

import rospy
from atomplan_msgs.msg import Belief
from atomplan_msgs.srv import Ask, GetState, Plan, SetState, Tell
from sensor_msgs.msg import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def main():
    example = sys.argv[1]
    rospy.init_node("atomplan_test_client", anonymous=True)
    for s in ("tell", "ask", "plan", "get_state", "set_state"):
        rospy.wait_for_service(s, timeout=30)
    tell = rospy.ServiceProxy("tell", Tell)
    ask = rospy.ServiceProxy("ask", Ask)
    plan = rospy.ServiceProxy("plan", Plan)
    get_state = rospy.ServiceProxy("get_state", GetState)
    set_state = rospy.ServiceProxy("set_state", SetState)

    # The registry the plan service's `search` names, as the node's parameters.
    searches = rospy.get_param("atomplan/searches", [])
    check("the searches are parameters", searches[:3] == ["bfs", "paper", "astar(H())"], searches)
    check("the aliases are parameters", "optimal" in rospy.get_param("atomplan/aliases", []))
    check("the heuristics are parameters", "lmcut()" in rospy.get_param("atomplan/heuristics", []))

    facts = open(os.path.join(example, "facts.txt")).read()
    goal = open(os.path.join(example, "goal.txt")).read()
    r = tell(facts)
    check("tell the paper's facts", r.understood, r.error)
    check("tell: the facts come back", any(f.predicate == "on" and list(f.args) == ["SnapRing1", "SnapRing2"] for f in r.facts), r.facts)
    b = rospy.wait_for_message("belief/facts", Belief, timeout=10)
    check("the belief topic holds the facts", any(f.predicate == "on" and list(f.args) == ["SnapRing1", "SnapRing2"] for f in b.facts), b.facts[:3])
    img = rospy.wait_for_message("belief/side_view", Image, timeout=10)
    check("the side view is an rgb8 image", img.encoding == "rgb8" and img.width > 100 and len(img.data) == img.height * img.step, (img.encoding, img.width, img.height))
    r = ask("Where is SnapRing2?")
    check("ask where SnapRing2 is", r.understood and "in the red bin" in r.answer, r.answer + r.error)
    r = plan(goal, "", 0)
    check("plan the paper's goal", r.solved and r.status == "solved" and len(r.steps) == 10, (r.status, r.reasons, len(r.steps)))
    check("plan: typed steps", r.steps and r.steps[0].action == "unstack" and list(r.steps[0].args) == ["SnapRing1", "SnapRing2"] and r.steps[0].atomese.startswith("(unstack"), r.steps[:1])
    check("plan: steps in English", r.steps and r.steps[0].english == "Take SnapRing1 off SnapRing2.", r.steps[:1])
    r = tell("Why did you unstack SnapRing1?")
    check("tell: why, from the last plan's causal links", r.understood and list(r.replies) ==
          ["Step 1, Take SnapRing1 off SnapRing2. To clear SnapRing2, which must go on BearingSleeve2."], (r.replies, r.error))
    # The goal told as commands ("Put SnapRing1 on the workbench.").
    commands = " ".join("Put " + s.strip().replace(" is on ", " on ") + "." for s in goal.split(".") if s.strip())
    r = tell(commands)
    check("tell the goal", r.understood and len(r.goal) == 5, (r.error, commands))
    r = plan("", "fast", 5)
    check("plan the stored goal with an alias", r.solved, (r.status, r.reasons))
    r = plan('(And (Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "workbench"))))', "", 0)
    check("plan an Atomese goal", r.solved and len(r.steps) == 2, (r.status, r.reasons, len(r.steps)))

    # Bad requests: an error reply each, and the node keeps serving.
    r = tell("Flurble the wug.")
    check("tell: a sentence that does not parse", not r.understood and "did not understand" in r.error, r.error)
    r = tell("SnapRing1 is on the YellowBin.")
    check("tell: a contradiction is refused", not r.understood and "contradicts" in r.error, r.error)
    r = ask("SnapRing1 is on SnapRing2.")
    check("ask: not a question", not r.understood and "not a question" in r.error, r.error)
    r = plan("Put Gear9 on the workbench.", "", 0)
    check("plan: an unknown object", not r.solved and "unknown-object" in r.reason_kinds, (r.status, r.reason_kinds, r.reasons))
    r = plan("Put the workbench on SnapRing1.", "", 0)
    check("plan: an unreachable goal", not r.solved and r.status in ("unsolvable", "bad input"), (r.status, r.reasons))
    r = tell("Why not?")
    check("tell: why not, what blocked the last plan", r.understood and r.replies and r.replies[0].startswith("Because "), (r.replies, r.error))
    for limit in (float("inf"), 1e10, float("nan"), -1.0):
        r = plan("Put SnapRing1 on the workbench.", "", limit)
        check(f"plan: a time limit of {limit} is a bad request", not r.solved and r.status == "bad request"
              and "time limit" in " ".join(r.reasons), (r.status, r.reasons))
    r = plan("", "nonsense(()", 0)
    check("plan: a bad search", not r.solved and r.status == "bad request", (r.status, r.reasons))
    # Camera images whose fields lie about their bytes (or would need 40 GB): refused, the node keeps serving.
    camera = rospy.Publisher("camera/image", Image, queue_size=5, latch=False)
    deadline = rospy.Time.now() + rospy.Duration(10)
    while camera.get_num_connections() == 0 and rospy.Time.now() < deadline:
        rospy.sleep(0.05)
    for width, height, step, size in [(640, 480, 640, 0), (640, 480, 640, 100), (200000, 200000, 200000, 100),
                                      (640, 480, 10, 6400)]:
        camera.publish(Image(width=width, height=height, step=step, encoding="mono8", data=bytes(size)))
    rospy.sleep(0.5)
    r = ask("Where is SnapRing1?")
    check("bad camera images are refused and the node keeps serving", r.understood and "SnapRing2" in r.answer,
          r.answer + r.error)
    r = set_state('(Evaluation (Predicate "on")')
    check("set_state: malformed Atomese", not r.ok and "state:1:1" in r.error, r.error)
    r = set_state('(Evaluation (Predicate "on") (List (Concept "A") (Concept "A")))')
    check("set_state: A on A refused as the sentence is", not r.ok and "cannot be on itself" in r.error, r.error)
    s = get_state()
    check("get_state", "SnapRing1" in s.atomese and len(s.goal) == 5, (len(s.goal), s.atomese[-300:]))
    r = set_state(s.atomese)
    check("set_state takes back what get_state gave", r.ok, r.error)
    r = ask("Where is SnapRing1?")
    check("the node still serves", r.understood and "SnapRing2" in r.answer, r.answer + r.error)
    finish()


if __name__ == "__main__":
    main()
