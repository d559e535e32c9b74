<library>
  <!-- The force/velocity family (paper, section IV.A-C, Figs. 2, 5 and 6), composed from
       the cartesian skill, hold_pose and lin_motion: no Python.

       Sign convention (workbench.control.controllers.force): forces are measured at the
       feature frame (origin at the tool, axes of the target) as the robot side exerts them
       on the tool, so a tool pressing down on a z-up target reads fz < 0; to press with
       10 N, the desired fz is -10.

       Priorities: in a concurrency_skill the sub-skills' tasks are strictly prioritized in
       the order of the list. hold_pose controls all six coordinates at the lowest priority:
       the coordinates driven by the higher levels (velocity, force) win, hold_pose only
       keeps what they leave free. -->

  <!-- Velocity feed-forward along `axes` of the target frame. -->
  <clone id="velocity_feedforward" prototype="cartesian">
    <meta>
      <member id="description">Moves the tool with the constant velocity `velocity` (m/s, rad/s; one value for all of `axes` or one per axis) along `axes` of the target frame; no stop condition of its own</member>
    </meta>
    <clone id="axes" prototype="string_csv">z</clone>
    <clone id="velocity" prototype="float_csv">0.0</clone>

    <member id="tasks">
      <clone id="velocity_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="controller_assignments">
          <clone id="feedforward" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity" reference_id="velocity"/>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Admittance force control along `axes` of the target frame. -->
  <clone id="apply_force" prototype="cartesian">
    <meta>
      <member id="description">Applies the force `force` (N; torque in Nm for roll, pitch, yaw; one per axis) along `axes` of the target frame at the tool, by admittance control; in the sensor's sign: pressing down on a z-up target is a negative fz</member>
    </meta>
    <clone id="axes" prototype="string_csv">z</clone>
    <clone id="force" prototype="float_csv">0.0</clone>
    <type id="gain" prototype="float">
      <meta>
        <member id="description">Admittance gain (m/s per N)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.002</data>
    </type>

    <member id="tasks">
      <clone id="force_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="force"/>
        <member id="controller_assignments">
          <clone id="admittance" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="force_controller">
                <member id="gain" reference_id="gain"/>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Kinematics only: the wrench at the point of interest, for threshold monitors. -->
  <clone id="force" prototype="cartesian">
    <meta>
      <member id="description">No task: provides the force and torque at the tool (axes of the target frame) for threshold monitors added to it</member>
    </meta>
  </clone>

  <!-- lin_motion guarded by a force limit (paper, Fig. 5). -->
  <clone id="guarded_lin" prototype="concurrency_skill">
    <meta>
      <member id="description">lin_motion of `tool` to `target` (`axes`, `offsets`) that ends with `event` (default force_limit) as soon as the force measure `coordinate` (default |f|) at the tool exceeds `threshold` (N)</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <clone id="axes" prototype="string_csv"/>
    <clone id="offsets" prototype="float_csv"/>
    <clone id="coordinate" prototype="string">force</clone>
    <clone id="threshold" prototype="float">20.0</clone>
    <clone id="event" prototype="string">force_limit</clone>

    <member id="skills">
      <clone id="motion" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="axes"/>
        <member id="offsets" reference_id="offsets"/>
      </clone>
      <clone id="guard" prototype="force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="monitors">
          <clone id="force_limit" prototype="threshold_monitor">
            <member id="coordinate" reference_id="coordinate"/>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="threshold"/>
            <member id="samples">2</member>
            <member id="event" reference_id="event"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Velocity until contact, everything else held (paper, section IV.C). -->
  <clone id="guarded_approach" prototype="concurrency_skill">
    <meta>
      <member id="description">Moves the tool with `velocity` along `axes` of the target frame, holding all other coordinates at their start pose, until the force measure `coordinate` (default |f|) exceeds `threshold` (N); ends with `event` (default succeeded: contact established)</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <clone id="axes" prototype="string_csv">z</clone>
    <clone id="velocity" prototype="float_csv">-0.01</clone>
    <clone id="coordinate" prototype="string">force</clone>
    <clone id="threshold" prototype="float">5.0</clone>
    <clone id="event" prototype="string">succeeded</clone>

    <member id="skills">
      <clone id="move" prototype="velocity_feedforward">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="axes"/>
        <member id="velocity" reference_id="velocity"/>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
      <clone id="guard" prototype="force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="monitors">
          <clone id="contact" prototype="threshold_monitor">
            <member id="coordinate" reference_id="coordinate"/>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="threshold"/>
            <member id="samples">2</member>
            <member id="event" reference_id="event"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- Velocity in one direction, force in another, the rest held (paper, Fig. 6). -->
  <clone id="slide" prototype="concurrency_skill">
    <meta>
      <member id="description">Moves the tool with `velocity` along `axes` of the target frame while applying `force` (N) along `force_axes` (keeping an established contact); all remaining coordinates held at their start pose at the lowest priority. No stop condition of its own</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <clone id="axes" prototype="string_csv">x</clone>
    <clone id="velocity" prototype="float_csv">0.01</clone>
    <clone id="force_axes" prototype="string_csv">z</clone>
    <clone id="force" prototype="float_csv">-5.0</clone>

    <member id="skills">
      <clone id="move" prototype="velocity_feedforward">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="axes"/>
        <member id="velocity" reference_id="velocity"/>
      </clone>
      <clone id="press" prototype="apply_force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="force_axes"/>
        <member id="force" reference_id="force"/>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
    </member>
  </clone>

  <!-- slide until contact in the sliding direction (paper, section IV.C). -->
  <clone id="guarded_slide" prototype="slide">
    <meta>
      <member id="description">slide that ends with `event` (default succeeded) once the force `stop_coordinate` (default fx, in the sliding direction) exceeds `threshold` (N) in magnitude: the contact in the second direction is established</member>
    </meta>
    <clone id="stop_coordinate" prototype="string">fx</clone>
    <clone id="threshold" prototype="float">5.0</clone>
    <clone id="event" prototype="string">succeeded</clone>

    <member id="skills">
      <clone id="guard" prototype="force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="monitors">
          <clone id="contact" prototype="threshold_monitor">
            <member id="coordinate" reference_id="stop_coordinate"/>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="threshold"/>
            <member id="samples">2</member>
            <member id="event" reference_id="event"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
