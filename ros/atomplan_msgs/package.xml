<?xml version="1.0"?>
<package format="2">
  <name>atomplan_msgs</name>
  <version>0.1.0</version>
  <description>The messages, services and actions of atomplan's ROS nodes.</description>
  <maintainer email="atomplan@localhost">atomplan</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>sensor_msgs</depend>
</package>
