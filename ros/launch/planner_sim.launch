<!-- Planner + simulator + robot_state_publisher: the simulated robot hovers at the scene's start,
     flies every trajectory the planner publishes, and its odometry is the planner's next start. -->
<launch>
  <arg name="pipeline" default="$(find morphplan)/configs/pipelines/default.yaml"/>
  <arg name="map" default="$(find morphplan)/configs/scenes/geb079_demo.yaml"/>
  <arg name="urdf" default="$(find morphplan)/configs/robots/rr.urdf"/>
  <arg name="robot_config" default="$(find morphplan)/configs/robots/rr.yaml"/>
  <arg name="controller" default="geometric"/>
  <arg name="controller_params" default=""/>
  <arg name="disturbances" default=""/>
  <arg name="initial_position" default="[1.6, 3.0, 1.2]"/>

  <include file="$(find morphplan)/launch/planner.launch">
    <arg name="pipeline" value="$(arg pipeline)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="odom" value="/odom"/>
  </include>

  <node pkg="morphplan" type="morphplan_sim_node" name="morphplan_sim" output="screen">
    <param name="controller" value="$(arg controller)"/>
    <param name="controller_params" value="$(arg controller_params)"/>
    <param name="disturbances" value="$(arg disturbances)"/>
    <param name="robot_config" value="$(arg robot_config)"/>
    <rosparam param="initial_position" subst_value="true">$(arg initial_position)</rosparam>
    <remap from="~trajectory" to="/morphplan_planner/trajectory"/>
    <remap from="~radius" to="/morphplan_planner/radius"/>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
