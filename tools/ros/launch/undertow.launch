<!-- Undertow's currents (and, with waves_model, wave loads) for the vehicles of a
     ROS 1 world. UUV Simulator: roslaunch undertow_ros undertow.launch vehicles:="[rexrov]"
     beside the world's own launch file; its vehicles read /hydrodynamics/current_velocity. -->
<launch>
  <arg name="model" default="@PROJECT_SOURCE_DIR@/examples/configs/vortex_default.json"/>
  <arg name="waves_model" default=""/>
  <arg name="vehicles" default="[rexrov]"/>
  <arg name="pose_topic" default="pose_gt"/>
  <arg name="twist_frame" default="world"/>
  <arg name="use_tf" default="false"/>
  <arg name="origin_rate_hz" default="10"/>
  <node name="undertow" pkg="undertow_ros" type="undertow-ros" output="screen"
        args="--model $(arg model)">
    <param name="waves_model" value="$(arg waves_model)"/>
    <rosparam param="vehicles" subst_value="true">$(arg vehicles)</rosparam>
    <param name="pose_topic" value="$(arg pose_topic)"/>
    <param name="twist_frame" value="$(arg twist_frame)"/>
    <param name="use_tf" value="$(arg use_tf)"/>
    <param name="origin_rate_hz" value="$(arg origin_rate_hz)"/>
  </node>
</launch>
