<!-- The whole demo with RViz (needs the rviz package: apt-get install rviz). Set a goal with the
     "2D Nav Goal" tool; the planner plans from the simulated robot's odometry. -->
<launch>
  <arg name="map" default="$(find morphplan)/configs/scenes/geb079_demo.yaml"/>
  <arg name="controller" default="geometric"/>
  <include file="$(find morphplan)/launch/planner_sim.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="controller" value="$(arg controller)"/>
  </include>
  <!-- RViz's goal tool sets z = 0: goals are raised to the demo's flight height. -->
  <param name="morphplan_planner/goal_z" value="1.2"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(find morphplan)/rviz/morphplan.rviz"/>
</launch>
