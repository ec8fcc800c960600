<!-- The planner node alone: plans on ~map (default: the geb079 demo scene) from /odom, or from
     the scene's start while no odometry arrives. Goals: RViz "2D Nav Goal" (/move_base_simple/goal)
     or the /morphplan_planner/plan service. -->
<launch>
  <arg name="pipeline" default="$(find morphplan)/configs/pipelines/default.yaml"/>
  <arg name="map" default="$(find morphplan)/configs/scenes/geb079_demo.yaml"/>
  <arg name="urdf" default="$(find morphplan)/configs/robots/rr.urdf"/>
  <arg name="robot_config" default="$(find morphplan)/configs/robots/rr.yaml"/>
  <arg name="frame_id" default="world"/>
  <arg name="odom" default="/odom"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="morphplan" type="morphplan_planner_node" name="morphplan_planner" output="screen">
    <param name="pipeline" value="$(arg pipeline)"/>
    <param name="map" value="$(arg map)"/>
    <param name="robot_config" value="$(arg robot_config)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <remap from="~odom" to="$(arg odom)"/>
  </node>
</launch>
