<library>
  <!-- Assembly skills that survive uncertainty (issue 12): judged by what the robot
       feels and where the tool went relative to where it met the part, not by the taught
       frames; pick and place; a list of frames worked through by a statechart.

       Sign conventions as in force.xml: forces at the tool in the target frame's axes,
       as the robot side exerts them (pressing down on a z-up target is fz < 0). -->

  <!-- ============================================================ components -->

  <type id="spiral_controller" prototype="controller">
    <meta>
      <member id="description">Drives two coordinates (a plane: x, y) outward along an Archimedean spiral around their desired point: a path point moving at `speed` along the spiral, `pitch` apart from turn to turn, tracked with `gain`</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.controllers.spiral</member>
          <member id="class">SpiralController</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="pitch" prototype="float">
        <meta>
          <member id="description">Distance between one turn and the next (m): at most twice the clearance that lets the part drop in</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>0.0004</data>
      </type>
      <type id="speed" prototype="float">
        <meta>
          <member id="description">Speed along the spiral (m/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>0.005</data>
      </type>
      <type id="gain" prototype="float">
        <meta>
          <member id="description">How fast the coordinates are brought back onto the path (1/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
          <member id="visibility">expert</member>
        </meta>
        <data>10.0</data>
      </type>
    </data>
  </type>

  <type id="stall_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event once the feature coordinate `coordinate` has changed by less than `distance` (m) over the last `duration` s, if it has by then travelled at least `min_travel` (m; undefined: any travel) from where it was when the skill started</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.stall</member>
          <member id="class">StallMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="coordinate" prototype="string">z</clone>
      <type id="distance" prototype="float">
        <meta><member id="restrictions"><member id="min">0</member></member></meta>
        <data>0.0002</data>
      </type>
      <type id="duration" prototype="float">
        <meta><member id="restrictions"><member id="min">0</member></member></meta>
        <data>0.3</data>
      </type>
      <clone id="min_travel" prototype="float"/>
      <member id="event">stalled</member>
    </data>
  </type>

  <type id="frame_list_script" prototype="script">
    <meta>
      <member id="description">For the skill's lifetime, makes frame `frame`, which stands for one of `frames` after another (fixed to `parent`): a next_frame_script moves it on</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.frame_list</member>
          <member id="class">FrameListScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frames" prototype="string_csv"/>
      <clone id="frame" prototype="string"/>
      <clone id="parent" prototype="frame"/>
    </data>
  </type>

  <type id="next_frame_script" prototype="script">
    <meta>
      <member id="description">At start, moves frame `frame` (made by a frame_list_script of this skill or one enclosing it) onto the next of its frames</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.frame_list</member>
          <member id="class">NextFrameScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="string"/>
    </data>
  </type>

  <type id="frame_list_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises `event` (default next) while the frame list making `frame` stands on one of its frames, `done_event` (default done) once it has passed the last</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.frame_list</member>
          <member id="class">FrameListMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="string"/>
      <member id="event">next</member>
      <clone id="done_event" prototype="string">done</clone>
    </data>
  </type>

  <!-- ============================================================ skills -->

  <!-- Where the tool went since the skill started: the reference of every physical
       judgement below (a depth, a drop, a searched radius). -->
  <clone id="travel_guard" prototype="force">
    <meta>
      <member id="description">No task: the tool's displacement since the skill started (x ... yaw, in the axes of its start pose) and the wrench at the tool, for the monitors added to it (depth reached, dropped, searched far enough)</member>
    </meta>
    <member id="target">travel_start</member>
    <member id="scripts">
      <clone prototype="temp_frame_script">
        <member id="frame" reference_id="target"/>
        <member id="source" reference_id="tool"/>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
  </clone>

  <!-- The spiral itself: x, y of the tool's start pose, outward from where it started. -->
  <clone id="spiral_motion" prototype="travel_guard">
    <meta>
      <member id="description">Moves the tool outward along a spiral in the x-y plane of its start pose (`pitch` m between turns, at `speed` m/s); no stop condition of its own</member>
    </meta>
    <type id="pitch" prototype="float">
      <meta>
        <member id="description">Distance between the spiral's turns (m)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.0004</data>
    </type>
    <type id="speed" prototype="float">
      <meta>
        <member id="description">Speed along the spiral (m/s)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.005</data>
    </type>
    <member id="tasks">
      <clone id="spiral_task" prototype="task">
        <member id="coordinates">x, y</member>
        <member id="controller_assignments">
          <clone id="spiral" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="spiral_controller">
                <member id="pitch" reference_id="pitch"/>
                <member id="speed" reference_id="speed"/>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Fig. 6's composition for a search: a spiral on the contact surface under a
       pressing force, the rest held, until the part drops in. -->
  <clone id="spiral_search" prototype="concurrency_skill">
    <meta>
      <member id="description">Searches for a hole from where the tool rests on the surface: a spiral in the surface plane while pressing with `force` along -z of `target`, the tilt held (a tilted part catches on the hole's edge); succeeded once the tool's z relative to where the search started is below `drop_z` (m: it sank), hole_not_found once it has searched `radius` m away</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (the part's tip)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">The surface's frame (z its normal, out of the hole): the axes of the pressing force</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="force" prototype="float_csv">
      <meta><member id="description">Force along z of `target` while searching (N): pressing down is negative</member></meta>
      <data>-6</data>
    </type>
    <type id="gain" prototype="float">
      <meta>
        <member id="description">Admittance gain of the pressing force (m/s per N): how fast the part follows the surface down when it finds the hole</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.002</data>
    </type>
    <type id="radius" prototype="float">
      <meta>
        <member id="description">How far from where it started the search goes before it gives up (m)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.002</data>
    </type>
    <type id="drop_z" prototype="float">
      <meta>
        <member id="description">The tool's z relative to where the search started at which the part has dropped into the hole (m; negative: sunk)</member>
        <member id="restrictions"><member id="max">0</member></member>
      </meta>
      <data>-0.0006</data>
    </type>
    <type id="pitch" prototype="float">
      <meta>
        <member id="description">Distance between the spiral's turns (m): at most twice the clearance</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.0004</data>
    </type>
    <type id="speed" prototype="float">
      <meta>
        <member id="description">Speed along the spiral (m/s)</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.005</data>
    </type>
    <type id="not_found" prototype="string">
      <meta>
        <member id="description">The event when the search gave up</member>
        <member id="visibility">expert</member>
      </meta>
      <data>hole_not_found</data>
    </type>

    <member id="skills">
      <clone id="spiral" prototype="spiral_motion">
        <member id="tool" reference_id="tool"/>
        <member id="pitch" reference_id="pitch"/>
        <member id="speed" reference_id="speed"/>
        <member id="monitors">
          <clone id="dropped" prototype="threshold_monitor">
            <member id="coordinate">z</member>
            <member id="comparison">less</member>
            <member id="threshold" reference_id="drop_z"/>
            <member id="samples">2</member>
            <member id="event">succeeded</member>
          </clone>
          <clone id="searched_x" prototype="threshold_monitor">
            <member id="coordinate">x</member>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="radius"/>
            <member id="event" reference_id="not_found"/>
          </clone>
          <clone id="searched_y" prototype="threshold_monitor">
            <member id="coordinate">y</member>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="radius"/>
            <member id="event" reference_id="not_found"/>
          </clone>
        </member>
      </clone>
      <clone id="press" prototype="apply_force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">z</member>
        <member id="force" reference_id="force"/>
        <member id="gain" reference_id="gain"/>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
    </member>
  </clone>

  <!-- Insertion along the hole axis, compliant across it and in tilt; ends on what the
       part did: in far enough (relative to where the insertion started), or stuck. -->
  <clone id="insert" prototype="concurrency_skill">
    <meta>
      <member id="description">Pushes `tool` into the hole of `target` with `force` (N, along -z of the target), zero force across the axis and zero torque about x and y; succeeded once the tool's z relative to where the insertion started is below `end_z` (m), jammed if it stops going in (less than `stall_distance` m in `stall_time` s) before</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (the part's tip)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">The hole's frame (z out of the hole): the axes of the forces</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="force" prototype="float_csv">
      <meta><member id="description">Force along x, y, z and torque about x, y of `target` (N, Nm): pressing in is a negative fz</member></meta>
      <data>0, 0, -15, 0, 0</data>
    </type>
    <type id="end_z" prototype="float">
      <meta>
        <member id="description">The tool's z relative to where the insertion started at which it is in far enough (m; negative: in)</member>
        <member id="restrictions"><member id="max">0</member></member>
      </meta>
      <data>-0.021</data>
    </type>
    <type id="stall_distance" prototype="float">
      <meta>
        <member id="description">Less progress than this (m) in `stall_time` is a jam</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.0002</data>
    </type>
    <type id="stall_time" prototype="float">
      <meta>
        <member id="description">Seconds without progress that make a jam</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.5</data>
    </type>

    <member id="skills">
      <clone id="press" prototype="apply_force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">x, y, z, roll, pitch</member>
        <member id="force" reference_id="force"/>
        <member id="monitors">
          <clone id="stuck" prototype="stall_monitor">
            <member id="coordinate">z</member>
            <member id="distance" reference_id="stall_distance"/>
            <member id="duration" reference_id="stall_time"/>
            <member id="event">jammed</member>
          </clone>
        </member>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
      <clone id="deep" prototype="travel_guard">
        <member id="tool" reference_id="tool"/>
        <member id="monitors">
          <clone id="depth_reached" prototype="threshold_monitor">
            <member id="coordinate">z</member>
            <member id="comparison">less</member>
            <member id="threshold" reference_id="end_z"/>
            <member id="samples">3</member>
            <member id="event">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Pick and place (approach, grasp or release, retreat). Offsets are the tool's pose
       relative to `target` (x y z roll pitch yaw, target axes); `lift` and `retreat` are
       relative to the tool's pose after the grasp or release (tool axes). -->
  <clone id="pick" prototype="sequence_skill">
    <meta>
      <member id="description">Picks the part at `target`: gripper open, tool to `above`, then to `at` (offsets from `target`), grasp (grasp_failed when the fingers close on nothing), lift by `lift`</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">Where the part is grasped</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="above" prototype="float_csv">
      <meta><member id="description">Where the tool comes from, relative to `target` (m, rad)</member></meta>
      <data>0, 0, 0.1, 0, 0, 0</data>
    </type>
    <type id="at" prototype="float_csv">
      <meta><member id="description">Where the tool is when the fingers close, relative to `target` (m, rad)</member></meta>
      <data>0, 0, 0, 0, 0, 0</data>
    </type>
    <type id="lift" prototype="float_csv">
      <meta><member id="description">The motion after the grasp, relative to the tool (m, rad)</member></meta>
      <data>0, 0, 0.1, 0, 0, 0</data>
    </type>

    <member id="skills">
      <clone id="open" prototype="open_gripper"/>
      <clone id="above_part" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="onto_part" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="at"/>
      </clone>
      <clone id="grasp" prototype="grasp"/>
      <clone id="lift_part" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="lift"/>
      </clone>
    </member>
  </clone>

  <!-- Closing twice across the part centres it in the fingers along both axes of the
       table: close (centred across the fingers), open, turn the hand a quarter turn, close
       (centred along the fingers' faces), open, turn back, close. -->
  <clone id="center_in_gripper" prototype="sequence_skill">
    <meta>
      <member id="description">After a grasp of a part resting on a surface (centred across the fingers), centres it along the fingers' faces too: opens, turns the tool by `turn` (tool axes), closes, opens, turns back by `turn_back`, closes; grasp_failed if the fingers close on nothing</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (between the fingertips)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="turn" prototype="float_csv">
      <meta>
        <member id="description">The turn between the two grasps, relative to the tool (m, rad)</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0, 0, 0, 0, 0, 1.5707963267948966</data>
    </type>
    <type id="turn_back" prototype="float_csv">
      <meta>
        <member id="description">The turn back before the last grasp, relative to the tool (m, rad)</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0, 0, 0, 0, 0, -1.5707963267948966</data>
    </type>

    <member id="skills">
      <clone id="open_1" prototype="open_gripper"/>
      <clone id="turn_tool" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="turn"/>
      </clone>
      <clone id="close_along" prototype="grasp"/>
      <clone id="open_2" prototype="open_gripper"/>
      <clone id="turn_back_tool" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="turn_back"/>
      </clone>
      <clone id="close" prototype="grasp"/>
    </member>
  </clone>

  <clone id="centering_grasp" prototype="sequence_skill">
    <meta>
      <member id="description">Grasps a part resting on a surface centred between the fingers in both directions: a grasp, then center_in_gripper; grasp_failed if the fingers close on nothing</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (between the fingertips)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="skills">
      <clone id="close_across" prototype="grasp"/>
      <clone id="center" prototype="center_in_gripper">
        <member id="tool" reference_id="tool"/>
      </clone>
    </member>
  </clone>

  <clone id="centering_pick" prototype="pick">
    <meta>
      <member id="description">pick with a centering_grasp: the part ends centred between the fingers in both directions, wherever it lay within the fingers' reach</member>
    </meta>
    <member id="skills">
      <clone id="grasp" prototype="centering_grasp">
        <member id="tool" reference_id="tool"/>
      </clone>
    </member>
  </clone>

  <clone id="place" prototype="sequence_skill">
    <meta>
      <member id="description">Places the held part at `target`: tool to `above`, then to `at` (offsets from `target`), gripper open, retreat by `retreat`</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">Where the part is put</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="above" prototype="float_csv">
      <meta><member id="description">Where the tool comes from, relative to `target` (m, rad)</member></meta>
      <data>0, 0, 0.1, 0, 0, 0</data>
    </type>
    <type id="at" prototype="float_csv">
      <meta><member id="description">Where the tool is when the fingers open, relative to `target` (m, rad)</member></meta>
      <data>0, 0, 0, 0, 0, 0</data>
    </type>
    <type id="retreat" prototype="float_csv">
      <meta><member id="description">The motion after the release, relative to the tool (m, rad)</member></meta>
      <data>0, 0, 0.1, 0, 0, 0</data>
    </type>

    <member id="skills">
      <clone id="above_place" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="onto_place" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="at"/>
      </clone>
      <clone id="release" prototype="open_gripper"/>
      <clone id="retreat_tool" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="retreat"/>
      </clone>
    </member>
  </clone>

  <!-- A statechart's choice over a list of frames (frame_list_script, held by the
       statechart): the list's frame moves on, and the state says whether it found one. -->
  <clone id="next_frame" prototype="idle">
    <meta>
      <member id="description">Moves frame `frame` of an enclosing frame_list_script onto its next frame; ends with `event` (default next) if there was one, with `done_event` (default done) once the list is done</member>
    </meta>
    <type id="frame" prototype="string">
      <meta>
        <member id="description">The frame an enclosing frame_list_script makes</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="event" prototype="string">
      <meta>
        <member id="description">The event when the frame stands for a next frame</member>
        <member id="visibility">expert</member>
      </meta>
      <data>next</data>
    </type>
    <type id="done_event" prototype="string">
      <meta>
        <member id="description">The event once the list is done</member>
        <member id="visibility">expert</member>
      </meta>
      <data>done</data>
    </type>
    <member id="scripts">
      <clone id="advance" prototype="next_frame_script">
        <member id="frame" reference_id="frame"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="choice" prototype="frame_list_monitor">
        <member id="frame" reference_id="frame"/>
        <member id="event" reference_id="event"/>
        <member id="done_event" reference_id="done_event"/>
      </clone>
    </member>
  </clone>
</library>
