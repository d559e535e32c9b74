<!--
  screwdriving: a screwdriver standing in its fixture at the start (DESIGN
  section 9, paper Fig. 7) and a plate with three screw holes.  Plate and
  fixture are built from boxes, fixed to the table; the gripper starts open.

  Screwdriver: origin at its bit tip, z along its axis towards the handle;
  shaft 70 mm (r 3 mm), handle 24 x 24 x 60 mm above it.
  Screw holes: 8 mm square, 12 mm deep, in a 20 mm plate at x = 0.55.
  Fixture: 50 x 50 x 80 mm holder with a 10 mm square shaft hole; stored,
  the handle rests on its top and the tip is 2 mm above the hole's floor.

  Taught frames (sites): grip_point (tool: where the bit tip of a held
  screwdriver is, 185 mm from the hand, z pointing back up the screwdriver),
  screwdriver_fixture (where the bit tip is when the screwdriver is stored,
  z up), screwdriver_grip (where the handle is grasped when stored: the
  centre between the fingertips, z up, 100 mm above the bit tip: grip_point
  is there when the fingers close on the handle), screw_1, screw_2, screw_3
  (hole entry centres, z up).  Body: screwdriver (origin at its bit tip).
-->
<mujoco model="screwdriving">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>
  <size memory="20M"/>
  <visual><global offwidth="960" offheight="720"/></visual>

  <custom>
    <text name="taught_frames"
          data="grip_point screwdriver_fixture screwdriver_grip screw_1 screw_2 screw_3"/>
    <text name="bodies" data="screwdriver"/>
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
            friction="0.6 0.005 0.0001" rgba="0.5 0.55 0.65 1"/>
      <site group="4" size="0.004" rgba="1 0.5 0 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0.4 -0.5 1.8" dir="-0.2 0.3 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.05" material="grid"
          contype="1" conaffinity="3"/>
    <geom name="table" class="scene" type="box" pos="0.35 0 -0.02" size="0.5 0.6 0.02"
          rgba="0.55 0.45 0.35 1"/>

    <!-- screw plate: x 0.52 .. 0.58, y -0.15 .. 0.15, z 0 .. 0.02; holes at y = -0.1, 0, 0.1 -->
    <geom name="plate_floor" class="scene" type="box" pos="0.55 0 0.004" size="0.03 0.15 0.004"/>
    <geom name="plate_strip_nx" class="scene" type="box" pos="0.533 0 0.014" size="0.013 0.15 0.006"/>
    <geom name="plate_strip_px" class="scene" type="box" pos="0.567 0 0.014" size="0.013 0.15 0.006"/>
    <geom name="plate_gap_1" class="scene" type="box" pos="0.55 -0.127 0.014" size="0.004 0.023 0.006"/>
    <geom name="plate_gap_2" class="scene" type="box" pos="0.55 -0.05 0.014" size="0.004 0.046 0.006"/>
    <geom name="plate_gap_3" class="scene" type="box" pos="0.55 0.05 0.014" size="0.004 0.046 0.006"/>
    <geom name="plate_gap_4" class="scene" type="box" pos="0.55 0.127 0.014" size="0.004 0.023 0.006"/>
    <site name="screw_1" class="scene" pos="0.55 -0.1 0.02"/>
    <site name="screw_2" class="scene" pos="0.55 0 0.02"/>
    <site name="screw_3" class="scene" pos="0.55 0.1 0.02"/>

    <!-- fixture at (0.4, 0.3): x, y +-0.025, z 0 .. 0.08, shaft hole +-0.005 from z 0.008 -->
    <geom name="fixture_floor" class="scene" type="box" pos="0.4 0.3 0.004" size="0.025 0.025 0.004"/>
    <geom name="fixture_wall_px" class="scene" type="box" pos="0.415 0.3 0.044" size="0.01 0.025 0.036"/>
    <geom name="fixture_wall_nx" class="scene" type="box" pos="0.385 0.3 0.044" size="0.01 0.025 0.036"/>
    <geom name="fixture_wall_py" class="scene" type="box" pos="0.4 0.315 0.044" size="0.005 0.01 0.036"/>
    <geom name="fixture_wall_ny" class="scene" type="box" pos="0.4 0.285 0.044" size="0.005 0.01 0.036"/>
    <site name="screwdriver_fixture" class="scene" pos="0.4 0.3 0.01"/>
    <site name="screwdriver_grip" class="scene" pos="0.4 0.3 0.11"/>

    <!-- stored: bit tip at screwdriver_fixture, the handle resting on the fixture's top -->
    <body name="screwdriver" pos="0.4 0.3 0.01" childclass="scene">
      <freejoint name="screwdriver"/>
      <inertial pos="0 0 0.085" mass="0.1" diaginertia="1.6e-4 1.6e-4 1e-5"/>
      <geom name="screwdriver_shaft" type="cylinder" fromto="0 0 0 0 0 0.07" size="0.003"
            rgba="0.8 0.8 0.82 1"/>
      <geom name="screwdriver_handle" type="box" pos="0 0 0.1" size="0.012 0.012 0.03"
            rgba="0.85 0.2 0.2 1"/>
    </body>

    <!-- Tool-side content, in the robot's tool (hand) frame. -->
    <body name="tool_mount" mocap="true" pos="0.5 0 0.35" quat="0 1 0 0" childclass="scene">
      <site name="grip_point" pos="0 0 0.185" quat="0 1 0 0"/>
    </body>
  </worldbody>

</mujoco>
