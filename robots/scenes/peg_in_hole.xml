<!--
  peg_in_hole: a 20 mm square peg, held by the gripper, into a 20.5 mm
  square hole (0.5 mm clearance, 0.25 mm a side) 30 mm deep, built from
  boxes (meshes would collide as convex hulls).

  Taught frames (sites): grip_point (tool: the peg's tip, z pointing back up
  the peg), hole (hole entry centre, z out of the hole).
  Bodies: peg (origin at its tip, z along the peg towards the hand),
  hole_block (origin at the hole entry centre, z out of the hole).

  The peg starts held: fingers closed on it (grasp_width = half its width)
  and the weld `grasp` (tool body - peg) active; the composer rewrites the
  weld's tool side from `tool_mount` to the robot's tool body and places the
  peg where the weld puts it with the robot at home.
-->
<mujoco model="peg_in_hole">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10"/>
  <size memory="20M"/>
  <visual><global offwidth="960" offheight="720"/></visual>

  <custom>
    <text name="taught_frames" data="grip_point hole"/>
    <text name="bodies" data="peg hole_block"/>
    <numeric name="grasp_width" data="0.01"/>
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
            friction="0.5 0.005 0.0001"/>
      <site group="4" size="0.004" rgba="1 0.5 0 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0.4 -0.5 1.8" dir="-0.2 0.3 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.05" material="grid"
          contype="1" conaffinity="3"/>
    <geom name="table" class="scene" type="box" pos="0.35 0 -0.02" size="0.5 0.6 0.02"
          rgba="0.55 0.45 0.35 1"/>

    <site name="hole" class="scene" pos="0.5 0 0.04"/>

    <!-- 80 x 80 x 40 mm block; hole 20.5 mm square, 30 mm deep, entry at the origin. -->
    <body name="hole_block" pos="0.5 0 0.04" childclass="scene">
      <geom name="hole_wall_px" type="box" pos="0.025125 0 -0.02" size="0.014875 0.04 0.02"
            rgba="0.5 0.55 0.65 1"/>
      <geom name="hole_wall_nx" type="box" pos="-0.025125 0 -0.02" size="0.014875 0.04 0.02"
            rgba="0.5 0.55 0.65 1"/>
      <geom name="hole_wall_py" type="box" pos="0 0.025125 -0.02" size="0.01025 0.014875 0.02"
            rgba="0.5 0.55 0.65 1"/>
      <geom name="hole_wall_ny" type="box" pos="0 -0.025125 -0.02" size="0.01025 0.014875 0.02"
            rgba="0.5 0.55 0.65 1"/>
      <geom name="hole_bottom" type="box" pos="0 0 -0.035" size="0.01025 0.01025 0.005"
            rgba="0.4 0.45 0.55 1"/>
    </body>

    <!-- 20 x 20 x 80 mm peg, origin at its tip. -->
    <body name="peg" pos="0.5 0 0.215" childclass="scene">
      <freejoint name="peg"/>
      <inertial pos="0 0 0.04" mass="0.08" diaginertia="4.5e-5 4.5e-5 5.3e-6"/>
      <geom name="peg" type="box" pos="0 0 0.04" size="0.01 0.01 0.04" rgba="0.85 0.65 0.2 1"/>
    </body>

    <!-- Tool-side content, in the robot's tool (hand) frame. -->
    <body name="tool_mount" mocap="true" pos="0.5 0 0.35" quat="0 1 0 0" childclass="scene">
      <site name="grip_point" pos="0 0 0.135" quat="0 1 0 0"/>
    </body>
  </worldbody>

  <equality>
    <weld name="grasp" body1="tool_mount" body2="peg" relpose="0 0 0.135 0 1 0 0"
          solref="0.004 1"/>
  </equality>
</mujoco>
