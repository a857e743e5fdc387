<!--
  UFACTORY UF850, 6-DoF arm. Written for refguard from the published kinematic
  parameters (UFACTORY's public robot description); geometry is our own
  approximation from capsules and cylinders. See README.md in this folder.

  Each joint origin of the URDF-style chain (xyz, rpy with R = Rz(yaw) Ry(pitch) Rx(roll))
  is a body pos + quat (w x y z) here; every joint turns about its body's local z.
    joint1  xyz (0, 0, 0.364)       rpy (0, 0, 0)              quat (1, 0, 0, 0)
    joint2  xyz (0, 0, 0)           rpy (pi/2, -pi/2, 0)       quat (0.5, 0.5, -0.5, 0.5)
    joint3  xyz (0.39, 0, 0)        rpy (-pi, 0, -pi/2)        quat (0, 0.70710678, -0.70710678, 0)
    joint4  xyz (0.15, 0.426, 0)    rpy (-pi/2, 0, 0)          quat (0.70710678, -0.70710678, 0, 0)
    joint5  xyz (0, 0, 0)           rpy (-pi/2, 0, 0)          quat (0.70710678, -0.70710678, 0, 0)
    joint6  xyz (0, -0.09, 0)       rpy (pi/2, 0, 0)           quat (0.70710678, 0.70710678, 0, 0)
  The site "flange" on link6 is the tool mounting face; its +z is the approach axis.
-->
<mujoco model="uf850">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <default class="uf850">
      <joint axis="0 0 1" armature="0.2" damping="2.0" frictionloss="0.2"/>
      <!-- contype 2 / conaffinity 1: the arm touches the world (table, objects) but never itself -->
      <geom type="capsule" contype="2" conaffinity="1" condim="3" group="2"
            rgba="0.92 0.92 0.94 1" friction="0.6 0.01 0.001"/>
      <position ctrllimited="true" forcelimited="true"/>
      <default class="uf850_dark">
        <geom rgba="0.18 0.18 0.2 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="link_base" childclass="uf850">
      <inertial pos="0 0 0.05" mass="3.0" diaginertia="0.012 0.012 0.0096"/>
      <geom name="base_shell" type="cylinder" fromto="0 0 0 0 0 0.10" size="0.08"/>
      <geom name="base_ring" class="uf850_dark" type="cylinder" fromto="0 0 0.10 0 0 0.115" size="0.07"/>

      <body name="link1" pos="0 0 0.364" gravcomp="1">
        <inertial pos="0 0 -0.11" mass="4.0" diaginertia="0.028 0.028 0.0072"/>
        <joint name="joint1" range="-6.283185307 6.283185307"/>
        <geom name="link1_column" fromto="0 0 -0.235 0 0 -0.07" size="0.06"/>
        <geom name="link1_shoulder" type="cylinder" fromto="0 -0.07 0 0 0.07 0" size="0.065"/>

        <body name="link2" quat="0.5 0.5 -0.5 0.5" gravcomp="1">
          <inertial pos="0.2 0 0" mass="5.0" diaginertia="0.0063 0.073 0.073"/>
          <joint name="joint2" range="-2.3038 2.3038"/>
          <geom name="link2_upperarm" fromto="0.06 0 0 0.34 0 0" size="0.05"/>
          <geom name="link2_elbow" class="uf850_dark" type="cylinder" fromto="0.39 0 -0.06 0.39 0 0.06" size="0.055"/>

          <body name="link3" pos="0.39 0 0" quat="0 0.70710678 -0.70710678 0" gravcomp="1">
            <inertial pos="0.12 0.12 0" mass="2.5" diaginertia="0.025 0.012 0.025"/>
            <joint name="joint3" range="-4.2237 0.0611"/>
            <geom name="link3_elbow" fromto="0.04 0 0 0.15 0 0" size="0.045"/>
            <geom name="link3_forearm" fromto="0.15 0.03 0 0.15 0.30 0" size="0.045"/>

            <body name="link4" pos="0.15 0.426 0" quat="0.70710678 -0.70710678 0 0" gravcomp="1">
              <inertial pos="0 0 -0.07" mass="1.5" diaginertia="0.0035 0.0035 0.0012"/>
              <joint name="joint4" range="-6.283185307 6.283185307"/>
              <geom name="link4_forearm" fromto="0 0 -0.125 0 0 -0.06" size="0.042"/>

              <body name="link5" quat="0.70710678 -0.70710678 0 0" gravcomp="1">
                <inertial pos="0 -0.03 0" mass="1.2" diaginertia="0.0016 0.0012 0.0016"/>
                <joint name="joint5" range="-2.1642 2.1642"/>
                <geom name="link5_wrist" class="uf850_dark" type="cylinder" fromto="0 0 -0.05 0 0 0.05" size="0.045"/>
                <geom name="link5_neck" fromto="0 -0.035 0 0 -0.055 0" size="0.04"/>

                <body name="link6" pos="0 -0.09 0" quat="0.70710678 0.70710678 0 0" gravcomp="1">
                  <inertial pos="0 0 -0.012" mass="0.3" diaginertia="0.00015 0.00015 0.00024"/>
                  <joint name="joint6" range="-6.283185307 6.283185307" armature="0.1"/>
                  <geom name="link6_flange" class="uf850_dark" type="cylinder" fromto="0 0 -0.025 0 0 0" size="0.04"/>
                  <site name="flange" pos="0 0 0" size="0.005" rgba="1 0 0 0" group="5"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Joint-position servos (the UF850's position mode). kp in N m / rad; dampratio 1 is
       critical damping computed from the reflected inertia at qpos0. -->
  <actuator>
    <position class="uf850" name="joint1" joint="joint1" kp="3000" dampratio="1" ctrlrange="-6.283185307 6.283185307" forcerange="-200 200"/>
    <position class="uf850" name="joint2" joint="joint2" kp="4000" dampratio="1" ctrlrange="-2.3038 2.3038" forcerange="-200 200"/>
    <position class="uf850" name="joint3" joint="joint3" kp="3000" dampratio="1" ctrlrange="-4.2237 0.0611" forcerange="-150 150"/>
    <position class="uf850" name="joint4" joint="joint4" kp="1000" dampratio="1" ctrlrange="-6.283185307 6.283185307" forcerange="-60 60"/>
    <position class="uf850" name="joint5" joint="joint5" kp="1000" dampratio="1" ctrlrange="-2.1642 2.1642" forcerange="-60 60"/>
    <position class="uf850" name="joint6" joint="joint6" kp="500" dampratio="1" ctrlrange="-6.283185307 6.283185307" forcerange="-30 30"/>
  </actuator>
</mujoco>
