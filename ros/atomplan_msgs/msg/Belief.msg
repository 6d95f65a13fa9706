# What atomplan_node believes: the facts (as told, with what it saw at the end
# of a run) and the goal.
atomplan_msgs/Fact[] facts
atomplan_msgs/Fact[] goal
