<!--
  top_hat_rail: clip a terminal block onto a 35 mm top-hat rail (EN 60715,
  35 x 7.5 mm), built from boxes.

  Rail profile (rail frame: x along the rail, y across, z up, origin at the
  rail start on its mounting face): base 27 mm wide, walls 7.5 mm high, lips
  y = +-13.5 .. +-17.5 mm at z = 6.5 .. 7.5 mm; 200 mm long.

  Block (12 x 45 x 40 mm): origin at its latch point, the centre of its
  underside, which sits on the lips' top (rail z = 7.5 mm) when latched.  A
  fixed skirt on -y passes the -y lip (0.5 mm clearance); on +y a
  spring-loaded jaw (slide joint `block_latch`, 0 .. 4 mm outward, preloaded
  against 0) carries a 45 degree chamfer that the +y lip pushes outward when
  the block is pressed down, and a tooth (flat top 1.5 mm under the block's
  underside, 1 mm under the lip) that snaps under the lip: the block is then
  latched and cannot be lifted off.  Latched pose: block frame = rail frame
  moved (s, 0, 0.0075), s along the rail.

  Taught frames: grip_point (tool, on the held block: its latch point, z
  pointing back up the hand), rail (rail start, x along the rail, z up).
  Bodies: block, rail.  The block starts held (weld `grasp`).
-->
<mujoco model="top_hat_rail">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>
  <size memory="20M"/>
  <visual><global offwidth="960" offheight="720"/></visual>

  <custom>
    <text name="taught_frames" data="grip_point rail"/>
    <text name="bodies" data="block rail"/>
    <numeric name="grasp_width" data="0.0225"/>
  </custom>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.32 0.35" rgb2="0.25 0.27 0.3"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.7 0.8" rgb2="0.1 0.1 0.15"
             width="256" height="256"/>
  </asset>

  <default>
    <default class="latch">
      <joint type="slide" range="0 0.004" stiffness="1500" springref="-0.001" damping="2"
             armature="0.02" solreflimit="0.004 1"/>
      <geom contype="1" conaffinity="3" solref="0.005 1" margin="0.00005"
            friction="0.4 0.005 0.0001" rgba="0.9 0.5 0.1 1"/>
    </default>
    <default class="scene">
      <geom contype="1" conaffinity="3" solref="0.005 1" margin="0.00005"
            friction="0.4 0.005 0.0001"/>
      <site group="4" size="0.004" rgba="1 0.5 0 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0.4 -0.5 1.8" dir="-0.2 0.3 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.05" material="grid"
          contype="1" conaffinity="3"/>
    <geom name="table" class="scene" type="box" pos="0.35 0 -0.02" size="0.5 0.6 0.02"
          rgba="0.55 0.45 0.35 1"/>

    <!-- rail along world +y, from y = -0.1 to 0.1 at x = 0.5 -->
    <site name="rail" class="scene" pos="0.5 -0.1 0" quat="0.7071067811865476 0 0 0.7071067811865476"/>

    <body name="rail" pos="0.5 -0.1 0" quat="0.7071067811865476 0 0 0.7071067811865476"
          childclass="scene">
      <geom name="rail_base" type="box" pos="0.1 0 0.0005" size="0.1 0.0135 0.0005"
            rgba="0.75 0.75 0.78 1"/>
      <geom name="rail_wall_p" type="box" pos="0.1 0.013 0.00375" size="0.1 0.0005 0.00375"
            rgba="0.75 0.75 0.78 1"/>
      <geom name="rail_wall_n" type="box" pos="0.1 -0.013 0.00375" size="0.1 0.0005 0.00375"
            rgba="0.75 0.75 0.78 1"/>
      <geom name="rail_lip_p" type="box" pos="0.1 0.0155 0.007" size="0.1 0.002 0.0005"
            rgba="0.75 0.75 0.78 1"/>
      <geom name="rail_lip_n" type="box" pos="0.1 -0.0155 0.007" size="0.1 0.002 0.0005"
            rgba="0.75 0.75 0.78 1"/>
    </body>

    <body name="block" pos="0.5 0 0.245" childclass="scene">
      <freejoint name="block"/>
      <inertial pos="0 0 0.02" mass="0.05" diaginertia="1.5e-5 7e-6 9e-6"/>
      <geom name="block_body" type="box" pos="0 0 0.02" size="0.006 0.0225 0.02"
            rgba="0.2 0.45 0.8 1"/>
      <!-- two spring-loaded jaws, mirror images: plate, tooth, 45 degree chamfer
           (a box turned about x, inner corner at |y| = 16.5 mm) -->
      <body name="block_jaw_p" childclass="latch">
        <joint name="block_latch_p" class="latch" axis="0 1 0"/>
        <inertial pos="0 0.02 -0.003" mass="0.005" diaginertia="1e-7 1e-7 1e-7"/>
        <geom name="jaw_plate_p" type="box" pos="0 0.02025 -0.003" size="0.006 0.00225 0.003"/>
        <geom name="jaw_tooth_p" type="box" pos="0 0.01725 -0.00225" size="0.006 0.00075 0.00075"/>
        <geom name="jaw_chamfer_p" type="box" pos="0 0.0195 -0.003"
              size="0.006 0.0021213203 0.0021213203" euler="0.7853981633974483 0 0"/>
      </body>
      <body name="block_jaw_n" childclass="latch">
        <joint name="block_latch_n" class="latch" axis="0 -1 0"/>
        <inertial pos="0 -0.02 -0.003" mass="0.005" diaginertia="1e-7 1e-7 1e-7"/>
        <geom name="jaw_plate_n" type="box" pos="0 -0.02025 -0.003" size="0.006 0.00225 0.003"/>
        <geom name="jaw_tooth_n" type="box" pos="0 -0.01725 -0.00225" size="0.006 0.00075 0.00075"/>
        <geom name="jaw_chamfer_n" type="box" pos="0 -0.0195 -0.003"
              size="0.006 0.0021213203 0.0021213203" euler="0.7853981633974483 0 0"/>
      </body>
    </body>

    <!-- Tool-side content, in the robot's tool (hand) frame. -->
    <body name="tool_mount" mocap="true" pos="0.5 0 0.35" quat="0 1 0 0" childclass="scene">
      <site name="grip_point" pos="0 0 0.105" quat="0 1 0 0"/>
    </body>
  </worldbody>

  <equality>
    <weld name="grasp" body1="tool_mount" body2="block" relpose="0 0 0.105 0 1 0 0"
          solref="0.004 1"/>
  </equality>
</mujoco>
