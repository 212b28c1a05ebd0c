<mujoco model="vertical_arm">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint/><geom type="box" size="0.1 0.1 0.1" mass="10"/>
      <body name="upper" pos="0 0 0">
        <joint name="shoulder" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.8 0 0" size="0.05" mass="5"/>
        <body name="fore" pos="0.8 0 0">
          <joint name="elbow" type="hinge" axis="0 1 0"/>
          <geom type="cylinder" size="0.2 0.05" euler="90 0 0" mass="30"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
