<!-- Runs a scene in ibmfem_node, records every topic to a bag and shows it in rviz.
     roslaunch ibmfem airfoil.launch [scene:=FILE] [rviz:=false] [record:=false] [bag:=FILE]
                                     [use_sim_time:=false] [realtime_factor:=1] [end_time:=T]
                                     [exit_on_finish:=true]
     Headless: roslaunch ibmfem airfoil.launch rviz:=false [end_time:=1 exit_on_finish:=true] -->
<launch>
  <!-- The default scene: the thesis's case III, the elastic -5 deg NACA 0012 with E = 2e2 Pa (400 x 300,
       dt 0.003 s, to t = 20 s; slower than real time). For a fast elastic demo:
       scene:=$(find ibmfem)/config/scenes/airfoil_coarse_elastic.yaml -->
  <arg name="scene" default="$(find ibmfem)/config/scenes/default.yaml"/>
  <arg name="rviz" default="true"/>
  <arg name="record" default="true"/>
  <!-- empty: ~/.ros/ibmfem/<scene name>_YYYYmmdd_HHMMSS.bag -->
  <arg name="bag" default=""/>
  <arg name="use_sim_time" default="true"/>
  <arg name="realtime_factor" default="0"/>
  <arg name="end_time" default="0"/>
  <arg name="exit_on_finish" default="false"/>
  <arg name="ns" default="ibmfem"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <node pkg="ibmfem" type="ibmfem_node" name="ibmfem_node" output="screen" required="$(arg exit_on_finish)">
      <param name="scene" value="$(arg scene)"/>
      <param name="record" value="$(arg record)"/>
      <param name="bag" value="$(arg bag)"/>
      <param name="realtime_factor" value="$(arg realtime_factor)"/>
      <param name="end_time" value="$(arg end_time)"/>
      <param name="exit_on_finish" value="$(arg exit_on_finish)"/>
      <param name="frame_id" value="ibmfem_world"/>
    </node>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ibmfem)/config/airfoil.rviz"/>
</launch>
