#!/usr/bin/python3
"""A scripted operator for the ROS demo: answers each question the robot
publishes on `question` with the first unused sentence of ~answers (a file)
that names the object asked about, on `answer` ("I do not know." if none).
A person answers instead with: rostopic pub -1 /answer std_msgs/String "..."
"""
import rospy
from std_msgs.msg import String


def main():
    rospy.init_node("atomplan_operator")
    path = rospy.get_param("~answers")
    sentences = [s.strip() + "." for s in open(path).read().split(".") if s.strip()]
    used = set()
    pub = rospy.Publisher("answer", String, queue_size=10)

    def on_question(msg):
        name = msg.data.replace("Where is ", "").replace("What is under ", "").rstrip("?")
        for i, s in enumerate(sentences):
            if i not in used and name in s:
                used.add(i)
                rospy.loginfo("operator: %s -> %s", msg.data, s)
                pub.publish(String(s))
                return
        pub.publish(String("I do not know."))

    rospy.Subscriber("question", String, on_question)
    rospy.spin()


if __name__ == "__main__":
    main()
