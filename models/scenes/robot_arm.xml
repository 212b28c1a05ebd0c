<!-- A two-link arm for models/scenes/robot_arm.toml: a fixed base, an
     upper arm on a shoulder hinge and a forearm on an elbow hinge, both
     about world z (the arm moves in the horizontal plane; gravity -z).
     The flexible part of the forearm is the scene's beam. -->
<mujoco model="two_link_arm">
  <option gravity="0 0 -9.81" timestep="0.005"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <geom name="base_geom" type="cylinder" size="0.15 0.1" mass="20"/>
      <body name="upper_arm" pos="0 0 0.3">
        <joint name="shoulder" type="hinge" axis="0 0 1"/>
        <geom name="upper_geom" type="capsule" fromto="0 0 0 1 0 0" size="0.05" mass="6"/>
        <body name="forearm" pos="1 0 0">
          <joint name="elbow" type="hinge" axis="0 0 1"/>
          <geom name="forearm_geom" type="capsule" fromto="0 0 0 0.3 0 0" size="0.04" mass="3"/>
          <!-- The elbow's motor housing: a host light against its beam
               (0.09 against 3.9 kg m^2 about the elbow) runs away. -->
          <geom name="elbow_drum" type="cylinder" size="0.25 0.05" mass="40"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
