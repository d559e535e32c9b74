<!--
  Franka-Panda-like 7-DOF arm, written for the skill workbench from the
  published kinematic parameters (modified DH, Craig convention):

    joint  a        d      alpha
      1    0        0.333   0
      2    0        0      -pi/2
      3    0        0.316   pi/2
      4    0.0825   0       pi/2
      5   -0.0825   0.384  -pi/2
      6    0        0       pi/2
      7    0.088    0       pi/2
    flange          0.107   0

  Each link body i sits at  RotX(alpha) TransX(a) TransZ(d)  in its parent and
  rotates about its own z axis, so the body frames are exactly the DH frames.
  Joint limits, velocity limits and efforts are the published Panda values;
  masses and inertias are plausible, not identified.

  Below the flange:  panda_flange -> panda_ft_sensor (site ft_site, the
  F/T sensor ft_force/ft_torque) -> panda_hand (the tool body: a generic
  parallel gripper, identical on every workbench robot) -> two slide fingers.
  Hand frame: origin on the sensor's tool-side face, z along the approach
  direction, fingers open along +-y, fingertip pads span z = 0.07 .. 0.10.

  Arm actuators act_joint1..7 are integrated-velocity servos (ctrl = joint
  velocity in rad/s, activation = position target), all bodies have gravity
  compensation.  Robot geoms: contype 2 / conaffinity 1 (no self-collision,
  they collide with the environment, contype 1 / conaffinity 3).
-->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <custom>
    <text name="tool_body" data="panda_hand"/>
    <numeric name="panda_velocity_limit" data="2.175 2.175 2.175 2.175 2.61 2.61 2.61"/>
  </custom>

  <default>
    <default class="panda">
      <joint armature="0.1" damping="1" frictionloss="0"/>
      <default class="panda_visual">
        <geom contype="0" conaffinity="0" group="2" density="0" rgba="0.92 0.92 0.95 1"/>
      </default>
      <default class="panda_collision">
        <geom contype="2" conaffinity="1" group="3" density="0" solref="0.005 1"
              rgba="0.3 0.6 0.3 0.3"/>
      </default>
      <default class="panda_big">
        <joint actuatorfrcrange="-87 87"/>
        <general dyntype="integrator" gaintype="fixed" biastype="affine"
                 gainprm="4500" biasprm="0 -4500 -120" forcerange="-87 87"
                 ctrlrange="-2.175 2.175"/>
      </default>
      <default class="panda_small">
        <joint actuatorfrcrange="-12 12" armature="0.05"/>
        <general dyntype="integrator" gaintype="fixed" biastype="affine"
                 gainprm="2000" biasprm="0 -2000 -30" forcerange="-12 12"
                 ctrlrange="-2.61 2.61"/>
      </default>
      <default class="panda_finger">
        <joint type="slide" range="0 0.04" armature="0.01" damping="5" actuatorfrcrange="-70 70"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="panda_link0" childclass="panda">
      <inertial pos="-0.04 0 0.05" mass="0.63" diaginertia="0.004 0.004 0.003"/>
      <geom class="panda_visual" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.07"/>
      <geom class="panda_collision" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.07"/>

      <body name="panda_link1" pos="0 0 0.333" gravcomp="1">
        <joint name="panda_joint1" class="panda_big" range="-2.8973 2.8973"/>
        <inertial pos="0 -0.02 -0.07" mass="4.97" diaginertia="0.05 0.05 0.01"/>
        <geom class="panda_visual" type="capsule" fromto="0 0 -0.19 0 0 -0.03" size="0.06"/>
        <geom class="panda_visual" type="cylinder" fromto="0 -0.06 0 0 0.06 0" size="0.06"/>
        <geom class="panda_collision" type="capsule" fromto="0 0 -0.19 0 0 -0.03" size="0.06"/>
        <geom class="panda_collision" type="cylinder" fromto="0 -0.06 0 0 0.06 0" size="0.06"/>

        <body name="panda_link2" quat="1 -1 0 0" gravcomp="1">
          <joint name="panda_joint2" class="panda_big" range="-1.7628 1.7628"/>
          <inertial pos="0 -0.08 0.02" mass="0.646" diaginertia="0.01 0.004 0.01"/>
          <geom class="panda_visual" type="capsule" fromto="0 -0.06 0 0 -0.22 0" size="0.06"/>
          <geom class="panda_collision" type="capsule" fromto="0 -0.06 0 0 -0.22 0" size="0.06"/>

          <body name="panda_link3" pos="0 -0.316 0" quat="1 1 0 0" gravcomp="1">
            <joint name="panda_joint3" class="panda_big" range="-2.8973 2.8973"/>
            <inertial pos="0.044 0.025 -0.038" mass="3.228" diaginertia="0.02 0.02 0.01"/>
            <geom class="panda_visual" type="capsule" fromto="0 0 -0.09 0 0 -0.02" size="0.055"/>
            <geom class="panda_visual" type="cylinder" fromto="0.0825 0 -0.05 0.0825 0 0.05"
                  size="0.055"/>
            <geom class="panda_collision" type="capsule" fromto="0 0 -0.09 0.0825 0 -0.02"
                  size="0.055"/>

            <body name="panda_link4" pos="0.0825 0 0" quat="1 1 0 0" gravcomp="1">
              <joint name="panda_joint4" class="panda_big" range="-3.0718 -0.0698"/>
              <inertial pos="-0.039 0.095 0.015" mass="3.587" diaginertia="0.03 0.01 0.03"/>
              <geom class="panda_visual" type="capsule" fromto="0 0 0 -0.0825 0.09 0" size="0.055"/>
              <geom class="panda_collision" type="capsule" fromto="0 0 0 -0.0825 0.09 0"
                    size="0.055"/>

              <body name="panda_link5" pos="-0.0825 0.384 0" quat="1 -1 0 0" gravcomp="1">
                <joint name="panda_joint5" class="panda_small" range="-2.8973 2.8973"/>
                <inertial pos="0 0.04 -0.11" mass="1.226" diaginertia="0.03 0.03 0.005"/>
                <geom class="panda_visual" type="capsule" fromto="0 0 -0.27 0 0 -0.04" size="0.05"/>
                <geom class="panda_visual" type="capsule" fromto="0 0.06 -0.2 0 0.06 -0.1"
                      size="0.035"/>
                <geom class="panda_collision" type="capsule" fromto="0 0 -0.27 0 0 -0.04"
                      size="0.05"/>

                <body name="panda_link6" quat="1 1 0 0" gravcomp="1">
                  <joint name="panda_joint6" class="panda_small" range="-0.0175 3.7525"/>
                  <inertial pos="0.06 -0.01 0.01" mass="1.666" diaginertia="0.005 0.005 0.008"/>
                  <geom class="panda_visual" type="cylinder" fromto="0 0 -0.05 0 0 0.03"
                        size="0.05"/>
                  <geom class="panda_visual" type="capsule" fromto="0 0 0 0.088 0 0" size="0.045"/>
                  <geom class="panda_collision" type="capsule" fromto="0 0 0 0.088 0 0"
                        size="0.05"/>

                  <body name="panda_link7" pos="0.088 0 0" quat="1 1 0 0" gravcomp="1">
                    <joint name="panda_joint7" class="panda_small" range="-2.8973 2.8973"/>
                    <inertial pos="0.01 0.01 0.08" mass="0.735" diaginertia="0.002 0.002 0.002"/>
                    <geom class="panda_visual" type="cylinder" fromto="0 0 0.03 0 0 0.107"
                          size="0.045" rgba="0.2 0.2 0.2 1"/>
                    <geom class="panda_collision" type="cylinder" fromto="0 0 0.03 0 0 0.107"
                          size="0.045"/>

                    <body name="panda_flange" pos="0 0 0.107" gravcomp="1">
                      <site name="flange" size="0.005" rgba="1 0 0 1" group="4"/>

                      <body name="panda_ft_sensor" gravcomp="1">
                        <inertial pos="0 0 0.01" mass="0.01" diaginertia="5e-6 5e-6 8e-6"/>
                        <site name="ft_site" pos="0 0 0.02" size="0.006" rgba="1 1 0 1"
                              group="4"/>
                        <geom class="panda_visual" type="cylinder" fromto="0 0 0 0 0 0.02"
                              size="0.04" rgba="0.3 0.3 0.35 1"/>
                        <geom class="panda_collision" type="cylinder" fromto="0 0 0 0 0 0.02"
                              size="0.04"/>

                        <body name="panda_hand" pos="0 0 0.02" quat="0.9238795325112867 0 0 -0.3826834323650898" gravcomp="1">
                          <inertial pos="0 0 0.025" mass="0.6" diaginertia="6e-4 3e-4 6e-4"/>
                          <geom class="panda_visual" type="box" pos="0 0 0.025"
                                size="0.02 0.05 0.025" rgba="0.95 0.95 0.95 1"/>
                          <geom class="panda_collision" type="box" pos="0 0 0.025"
                                size="0.02 0.05 0.025"/>

                          <body name="panda_finger_left" pos="0 0 0.05" gravcomp="1">
                            <joint name="panda_finger_left" class="panda_finger" axis="0 1 0"/>
                            <inertial pos="0 0.004 0.025" mass="0.015" diaginertia="3e-6 3e-6 1e-6"/>
                            <geom class="panda_visual" type="box" pos="0 0.004 0.025"
                                  size="0.009 0.004 0.025" rgba="0.2 0.2 0.2 1"/>
                            <geom class="panda_collision" type="box" pos="0 0.004 0.025"
                                  size="0.009 0.004 0.025" friction="1.5 0.01 0.001"/>
                          </body>
                          <body name="panda_finger_right" pos="0 0 0.05" gravcomp="1">
                            <joint name="panda_finger_right" class="panda_finger" axis="0 -1 0"/>
                            <inertial pos="0 -0.004 0.025" mass="0.015" diaginertia="3e-6 3e-6 1e-6"/>
                            <geom class="panda_visual" type="box" pos="0 -0.004 0.025"
                                  size="0.009 0.004 0.025" rgba="0.2 0.2 0.2 1"/>
                            <geom class="panda_collision" type="box" pos="0 -0.004 0.025"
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
    </body>
  </worldbody>

  <tendon>
    <fixed name="panda_gripper_split">
      <joint joint="panda_finger_left" coef="0.5"/>
      <joint joint="panda_finger_right" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="panda_finger_coupling" joint1="panda_finger_left" joint2="panda_finger_right"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <general name="act_joint1" class="panda_big" joint="panda_joint1" actrange="-2.8973 2.8973"/>
    <general name="act_joint2" class="panda_big" joint="panda_joint2" actrange="-1.7628 1.7628"/>
    <general name="act_joint3" class="panda_big" joint="panda_joint3" actrange="-2.8973 2.8973"/>
    <general name="act_joint4" class="panda_big" joint="panda_joint4" actrange="-3.0718 -0.0698"/>
    <general name="act_joint5" class="panda_small" joint="panda_joint5" actrange="-2.8973 2.8973"/>
    <general name="act_joint6" class="panda_small" joint="panda_joint6" actrange="-0.0175 3.7525"/>
    <general name="act_joint7" class="panda_small" joint="panda_joint7" actrange="-2.8973 2.8973"/>
    <!-- ctrl = opening of each finger (m): 0.04 open, 0 closed; squeezes with up to 2 x 50 N -->
    <position name="gripper" tendon="panda_gripper_split" kp="2000" kv="20" ctrlrange="0 0.04"
              forcerange="-100 100"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 -0.785 0 -2.356 0 1.571 0.785 0.04 0.04"
         act="0 -0.785 0 -2.356 0 1.571 0.785" ctrl="0 0 0 0 0 0 0 0.04"/>
  </keyframe>
</mujoco>
