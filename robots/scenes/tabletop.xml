<!--
  tabletop: pick and place of one part.

  Robot-agnostic: the composer (workbench.sim.scene) puts the robot's base at
  the world origin, on the table top (z = 0), and re-parents the children of
  body `tool_mount` onto the robot's tool body (the hand: z along the approach
  direction, fingertip pads at z = 0.07 .. 0.10).

  Taught frames (sites): grip_point (tool, between the fingertips, z pointing
  back up the hand), component_1 (on the part, at its centre, z up),
  component_2 (place location, z up).  Body: component_1 (30 mm cube).
-->
<mujoco model="tabletop">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>
  <size memory="20M"/>
  <visual><global offwidth="960" offheight="720"/></visual>

  <custom>
    <text name="taught_frames" data="grip_point component_1 component_2"/>
    <text name="bodies" data="component_1"/>
  </custom>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.32 0.35" rgb2="0.25 0.27 0.3"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.7 0.8" rgb2="0.1 0.1 0.15"
             width="256" height="256"/>
  </asset>

  <default>
    <default class="scene">
      <geom contype="1" conaffinity="3" solref="0.005 1" margin="0.00005"
            friction="0.8 0.005 0.0001"/>
      <site group="4" size="0.004" rgba="1 0.5 0 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0.4 -0.5 1.8" dir="-0.2 0.3 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.05" material="grid"
          contype="1" conaffinity="3"/>
    <geom name="table" class="scene" type="box" pos="0.35 0 -0.02" size="0.5 0.6 0.02"
          rgba="0.55 0.45 0.35 1"/>

    <site name="component_1" class="scene" pos="0.5 -0.15 0.015"/>
    <site name="component_2" class="scene" pos="0.5 0.15 0.015"/>
    <geom name="place_mark" type="box" pos="0.5 0.15 0.0001" size="0.02 0.02 0.0001"
          contype="0" conaffinity="0" rgba="0.2 0.8 0.2 1"/>

    <body name="component_1" pos="0.5 -0.15 0.015" childclass="scene">
      <freejoint name="component_1"/>
      <inertial pos="0 0 0" mass="0.05" diaginertia="7.5e-6 7.5e-6 7.5e-6"/>
      <geom type="box" size="0.015 0.015 0.015" rgba="0.85 0.3 0.2 1"/>
    </body>

    <!-- Tool-side content, in the robot's tool (hand) frame. -->
    <body name="tool_mount" mocap="true" pos="0.5 0 0.35" quat="0 1 0 0" childclass="scene">
      <site name="grip_point" pos="0 0 0.085" quat="0 1 0 0"/>
    </body>
  </worldbody>
</mujoco>
