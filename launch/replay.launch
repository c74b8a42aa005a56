<!-- Plays a recorded bag (from ibmfem_node or ibmfem_run --bag) into rviz on simulated time.
     roslaunch ibmfem replay.launch bag:=FILE [rate:=1] [rviz:=true] -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1"/>
  <arg name="rviz" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" output="screen" required="true"
        args="--clock -r $(arg rate) $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ibmfem)/config/airfoil.rviz"/>
</launch>
