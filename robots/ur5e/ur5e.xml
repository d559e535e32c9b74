<!--
  UR5e-like 6-DOF arm, written for the skill workbench from the published
  (standard, Denavit-Hartenberg) kinematic parameters:

    joint  d        a        alpha
      1    0.1625   0         pi/2
      2    0       -0.425     0
      3    0       -0.3922    0
      4    0.1333   0         pi/2
      5    0.0997   0        -pi/2
      6    0.0996   0         0

  Body ur5e_link(i) is DH frame i-1 turned by q_i about its z axis; its child
  sits at TransZ(d_i) TransX(a_i) RotX(alpha_i).  ur5e_base is DH frame 0
  (so at q = 0 the arm stretches along -x), ur5e_flange is DH frame 6.
  Joint limits, speeds (180 deg/s) and efforts (150/28 Nm) are the published
  UR5e values; masses are the published link masses, inertias plausible.

  Below the flange the same F/T sensor body and generic parallel gripper as
  the panda: ur5e_flange -> ur5e_ft_sensor (ft_site, ft_force, ft_torque) ->
  ur5e_hand (tool body: z along the approach direction, fingers along +-y,
  pads span z = 0.07 .. 0.10) -> ur5e_finger_left / ur5e_finger_right.
  Actuators act_joint1..6 are integrated-velocity servos; gravity
  compensation on every body.  Robot geoms: contype 2 / conaffinity 1.
-->
<mujoco model="ur5e">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <custom>
    <text name="tool_body" data="ur5e_hand"/>
    <numeric name="ur5e_velocity_limit" data="3.1416 3.1416 3.1416 3.1416 3.1416 3.1416"/>
  </custom>

  <default>
    <default class="ur5e">
      <joint armature="0.1" damping="1"/>
      <default class="ur5e_visual">
        <geom contype="0" conaffinity="0" group="2" density="0" rgba="0.7 0.72 0.75 1"/>
      </default>
      <default class="ur5e_collision">
        <geom contype="2" conaffinity="1" group="3" density="0" solref="0.005 1"
              rgba="0.3 0.6 0.3 0.3"/>
      </default>
      <default class="ur5e_big">
        <joint actuatorfrcrange="-150 150"/>
        <general dyntype="integrator" gaintype="fixed" biastype="affine"
                 gainprm="5000" biasprm="0 -5000 -150" forcerange="-150 150"
                 ctrlrange="-3.1416 3.1416"/>
      </default>
      <default class="ur5e_small">
        <joint actuatorfrcrange="-28 28" armature="0.05"/>
        <general dyntype="integrator" gaintype="fixed" biastype="affine"
                 gainprm="2000" biasprm="0 -2000 -30" forcerange="-28 28"
                 ctrlrange="-3.1416 3.1416"/>
      </default>
      <default class="ur5e_finger">
        <joint type="slide" range="0 0.04" armature="0.01" damping="5" actuatorfrcrange="-70 70"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="ur5e_base" childclass="ur5e">
      <inertial pos="0 0 0.04" mass="4.0" diaginertia="0.0044 0.0044 0.0072"/>
      <geom class="ur5e_visual" type="cylinder" fromto="0 0 0 0 0 0.09" size="0.075"
            rgba="0.2 0.2 0.22 1"/>
      <geom class="ur5e_collision" type="cylinder" fromto="0 0 0 0 0 0.09" size="0.075"/>

      <body name="ur5e_link1" gravcomp="1">
        <joint name="ur5e_joint1" class="ur5e_big" range="-6.2832 6.2832"/>
        <inertial pos="0 0 0.14" mass="3.761" diaginertia="0.0103 0.0103 0.0067"/>
        <geom class="ur5e_visual" type="cylinder" fromto="0 0 0.09 0 0 0.2" size="0.06"
              rgba="0.35 0.55 0.8 1"/>
        <geom class="ur5e_collision" type="cylinder" fromto="0 0 0.09 0 0 0.2" size="0.06"/>

        <body name="ur5e_link2" pos="0 0 0.1625" quat="1 1 0 0" gravcomp="1">
          <joint name="ur5e_joint2" class="ur5e_big" range="-6.2832 6.2832"/>
          <inertial pos="-0.2125 0 0.07" mass="8.058" diaginertia="0.02 0.13 0.13"/>
          <geom class="ur5e_visual" type="cylinder" fromto="0 0 -0.06 0 0 0.14" size="0.065"
                rgba="0.35 0.55 0.8 1"/>
          <geom class="ur5e_visual" type="capsule" fromto="-0.05 0 0.07 -0.38 0 0.07" size="0.055"/>
          <geom class="ur5e_collision" type="cylinder" fromto="0 0 -0.06 0 0 0.14" size="0.065"/>
          <geom class="ur5e_collision" type="capsule" fromto="-0.05 0 0.07 -0.38 0 0.07"
                size="0.055"/>

          <body name="ur5e_link3" pos="-0.425 0 0" gravcomp="1">
            <joint name="ur5e_joint3" class="ur5e_big" range="-3.1416 3.1416"/>
            <inertial pos="-0.196 0 0.07" mass="2.846" diaginertia="0.006 0.04 0.04"/>
            <geom class="ur5e_visual" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.055"
                  rgba="0.35 0.55 0.8 1"/>
            <geom class="ur5e_visual" type="capsule" fromto="-0.04 0 0.07 -0.36 0 0.07"
                  size="0.045"/>
            <geom class="ur5e_collision" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.055"/>
            <geom class="ur5e_collision" type="capsule" fromto="-0.04 0 0.07 -0.36 0 0.07"
                  size="0.045"/>

            <body name="ur5e_link4" pos="-0.3922 0 0" gravcomp="1">
              <joint name="ur5e_joint4" class="ur5e_small" range="-6.2832 6.2832"/>
              <inertial pos="0 0 0.12" mass="1.37" diaginertia="0.002 0.002 0.002"/>
              <geom class="ur5e_visual" type="cylinder" fromto="0 0 0.02 0 0 0.17" size="0.045"
                    rgba="0.35 0.55 0.8 1"/>
              <geom class="ur5e_collision" type="cylinder" fromto="0 0 0.02 0 0 0.17"
                    size="0.045"/>

              <body name="ur5e_link5" pos="0 0 0.1333" quat="1 1 0 0" gravcomp="1">
                <joint name="ur5e_joint5" class="ur5e_small" range="-6.2832 6.2832"/>
                <inertial pos="0 0 0.09" mass="1.3" diaginertia="0.002 0.002 0.002"/>
                <geom class="ur5e_visual" type="cylinder" fromto="0 0 0.04 0 0 0.14" size="0.045"
                      rgba="0.35 0.55 0.8 1"/>
                <geom class="ur5e_collision" type="cylinder" fromto="0 0 0.04 0 0 0.14"
                      size="0.045"/>

                <body name="ur5e_link6" pos="0 0 0.0997" quat="1 -1 0 0" gravcomp="1">
                  <joint name="ur5e_joint6" class="ur5e_small" range="-6.2832 6.2832"/>
                  <inertial pos="0 0 0.08" mass="0.365" diaginertia="3e-4 3e-4 2e-4"/>
                  <geom class="ur5e_visual" type="cylinder" fromto="0 0 0.045 0 0 0.0996"
                        size="0.04" rgba="0.2 0.2 0.22 1"/>
                  <geom class="ur5e_collision" type="cylinder" fromto="0 0 0.045 0 0 0.0996"
                        size="0.04"/>

                  <body name="ur5e_flange" pos="0 0 0.0996" gravcomp="1">
                    <site name="flange" size="0.005" rgba="1 0 0 1" group="4"/>

                    <body name="ur5e_ft_sensor" gravcomp="1">
                      <inertial pos="0 0 0.01" mass="0.01" diaginertia="5e-6 5e-6 8e-6"/>
                      <site name="ft_site" pos="0 0 0.02" size="0.006" rgba="1 1 0 1" group="4"/>
                      <geom class="ur5e_visual" type="cylinder" fromto="0 0 0 0 0 0.02"
                            size="0.04" rgba="0.3 0.3 0.35 1"/>
                      <geom class="ur5e_collision" type="cylinder" fromto="0 0 0 0 0 0.02"
                            size="0.04"/>

                      <body name="ur5e_hand" pos="0 0 0.02" gravcomp="1">
                        <inertial pos="0 0 0.025" mass="0.6" diaginertia="6e-4 3e-4 6e-4"/>
                        <geom class="ur5e_visual" type="box" pos="0 0 0.025"
                              size="0.02 0.05 0.025" rgba="0.95 0.95 0.95 1"/>
                        <geom class="ur5e_collision" type="box" pos="0 0 0.025"
                              size="0.02 0.05 0.025"/>

                        <body name="ur5e_finger_left" pos="0 0 0.05" gravcomp="1">
                          <joint name="ur5e_finger_left" class="ur5e_finger" axis="0 1 0"/>
                          <inertial pos="0 0.004 0.025" mass="0.015" diaginertia="3e-6 3e-6 1e-6"/>
                          <geom class="ur5e_visual" type="box" pos="0 0.004 0.025"
                                size="0.009 0.004 0.025" rgba="0.2 0.2 0.2 1"/>
                          <geom class="ur5e_collision" type="box" pos="0 0.004 0.025"
                                size="0.009 0.004 0.025" friction="1.5 0.01 0.001"/>
                        </body>
                        <body name="ur5e_finger_right" pos="0 0 0.05" gravcomp="1">
                          <joint name="ur5e_finger_right" class="ur5e_finger" axis="0 -1 0"/>
                          <inertial pos="0 -0.004 0.025" mass="0.015" diaginertia="3e-6 3e-6 1e-6"/>
                          <geom class="ur5e_visual" type="box" pos="0 -0.004 0.025"
                                size="0.009 0.004 0.025" rgba="0.2 0.2 0.2 1"/>
                          <geom class="ur5e_collision" type="box" pos="0 -0.004 0.025"
                                size="0.009 0.004 0.025" friction="1.5 0.01 0.001"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="ur5e_gripper_split">
      <joint joint="ur5e_finger_left" coef="0.5"/>
      <joint joint="ur5e_finger_right" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="ur5e_finger_coupling" joint1="ur5e_finger_left" joint2="ur5e_finger_right"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <general name="act_joint1" class="ur5e_big" joint="ur5e_joint1" actrange="-6.2832 6.2832"/>
    <general name="act_joint2" class="ur5e_big" joint="ur5e_joint2" actrange="-6.2832 6.2832"/>
    <general name="act_joint3" class="ur5e_big" joint="ur5e_joint3" actrange="-3.1416 3.1416"/>
    <general name="act_joint4" class="ur5e_small" joint="ur5e_joint4" actrange="-6.2832 6.2832"/>
    <general name="act_joint5" class="ur5e_small" joint="ur5e_joint5" actrange="-6.2832 6.2832"/>
    <general name="act_joint6" class="ur5e_small" joint="ur5e_joint6" actrange="-6.2832 6.2832"/>
    <position name="gripper" tendon="ur5e_gripper_split" kp="2000" kv="20" ctrlrange="0 0.04"
              forcerange="-100 100"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="3.1416 -1.5708 1.5708 -1.5708 -1.5708 0 0.04 0.04" act="3.1416 -1.5708 1.5708 -1.5708 -1.5708 0" ctrl="0 0 0 0 0 0 0.04"/>
  </keyframe>
</mujoco>
