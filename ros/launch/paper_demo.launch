<!-- The paper's demo over ROS: the simulated workcell, atomplan_node, a
     scripted operator answering on /answer, and a client that sends the goal
     to /execute (roslaunch ends when it is done).
       ROS_PACKAGE_PATH=build/ros roslaunch atomplan paper_demo.launch [fault_rate:=0.3] [kb:=sqlite:///tmp/kb.db] -->
<launch>
  <arg name="example" default="$(find atomplan)/examples/paper-assembly"/>
  <arg name="fault_rate" default="0.3"/>
  <arg name="seed" default="3"/>
  <arg name="kb" default=""/>
  <node name="atomplan_sim" pkg="atomplan" type="atomplan_sim_node" output="screen">
    <param name="example" value="$(arg example)"/>
    <param name="fault_rate" value="$(arg fault_rate)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node name="atomplan" pkg="atomplan" type="atomplan_node" output="screen">
    <param name="domain" value="$(find atomplan)/domains/manipulation.scm"/>
    <param name="scene" value="$(arg example)/scene.scm"/>
    <param name="kb" value="$(arg kb)"/>
  </node>
  <node name="operator" pkg="atomplan" type="scripted_operator.py" output="screen">
    <param name="answers" value="$(arg example)/answers.txt"/>
  </node>
  <node name="run_demo" pkg="atomplan" type="run_demo.py" output="screen" required="true">
    <param name="goal" value="$(arg example)/goal.txt"/>
  </node>
</launch>
