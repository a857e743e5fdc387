<!--
  Parallel-jaw gripper for the refguard UF850 model (our own design, roughly the size
  of the xArm gripper): a palm on a coupling and two fingers on prismatic joints.
  Frame: origin on the mounting face, +z is the approach axis, the fingers close
  along y. Each finger travels 0 .. 42.5 mm, so the jaw opening (gap between the
  two pad faces) is 0 .. 85 mm. The site "tcp" sits between the pads, 20 mm above
  the fingertips (130 mm from the mounting face). See README.md in this folder.
-->
<mujoco model="gripper">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <default class="gripper">
      <geom contype="2" conaffinity="1" condim="3" group="2" rgba="0.2 0.2 0.22 1"
            friction="0.8 0.01 0.001"/>
      <joint type="slide" range="0 0.0425" armature="0.05" damping="60" frictionloss="0.5"/>
      <default class="pad">
        <!-- high-friction rubber pads with torsional friction (condim 4) -->
        <geom type="box" size="0.011 0.0065 0.035" condim="4" friction="1.6 0.02 0.002"
              rgba="0.12 0.12 0.12 1" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" childclass="gripper" gravcomp="1">
      <inertial pos="0 0 0.05" mass="0.7" diaginertia="0.0011 0.0008 0.0006"/>
      <geom name="coupling" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.04"
            rgba="0.85 0.85 0.88 1"/>
      <geom name="palm" type="box" pos="0 0 0.055" size="0.03 0.058 0.025"/>
      <site name="tcp" pos="0 0 0.13" size="0.004" rgba="0 1 0 0" group="5"/>
      <!-- wrist camera: on the palm's +x face, looking along +z (MuJoCo cameras look
           along their local -z, hence the half turn about x) -->
      <camera name="wrist" pos="0.05 0 0.06" quat="0 1 0 0" fovy="42.64"/>
      <site name="wrist_camera" pos="0.05 0 0.06" quat="0 1 0 0" size="0.004" rgba="0 0 1 0" group="5"/>
      <geom name="camera_housing" type="box" pos="0.042 0 0.05" size="0.012 0.02 0.012"
            rgba="0.1 0.1 0.1 1"/>

      <body name="left_finger" gravcomp="1">
        <inertial pos="0 0.0065 0.115" mass="0.05" diaginertia="2.2e-5 2.2e-5 3e-6"/>
        <joint name="left_finger" axis="0 1 0"/>
        <geom name="left_pad" class="pad" pos="0 0.0065 0.115"/>
      </body>
      <body name="right_finger" gravcomp="1">
        <inertial pos="0 -0.0065 0.115" mass="0.05" diaginertia="2.2e-5 2.2e-5 3e-6"/>
        <joint name="right_finger" axis="0 -1 0"/>
        <geom name="right_pad" class="pad" pos="0 -0.0065 0.115"/>
      </body>
    </body>
  </worldbody>

  <!-- One position servo per finger; ctrl is the finger's travel (m), 0 = closed.
       The force limit makes a blocked finger squeeze with a bounded force. -->
  <actuator>
    <position name="left_finger" joint="left_finger" kp="1000" ctrlrange="0 0.0425"
              forcelimited="true" forcerange="-15 15"/>
    <position name="right_finger" joint="right_finger" kp="1000" ctrlrange="0 0.0425"
              forcelimited="true" forcerange="-15 15"/>
  </actuator>
</mujoco>
