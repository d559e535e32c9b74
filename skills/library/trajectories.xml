<library>
  <!-- Trajectory-profiled motions (issue 12; pitasc: lin and ptp with a trajectory):
       lin_motion and joint_motion whose task follows a jerk-limited trajectory made online
       by ruckig, tracked by the position controller with feed-forward. -->

  <type id="trajectory_script" prototype="script">
    <meta>
      <member id="description">Moves the skill's task to its desired values along a jerk-limited trajectory (ruckig, online): each cycle the task's desired values are the trajectory's next sample and its velocity gets the trajectory's feed-forward; busy until the trajectory ends</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.trajectory</member>
          <member id="class">TrajectoryScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="max_velocity" prototype="float_csv">
        <meta><member id="description">Velocity limit (m/s, rad/s): one for all coordinates, one per task coordinate, or one per feature coordinate</member></meta>
      </type>
      <type id="max_acceleration" prototype="float_csv">
        <meta><member id="description">Acceleration limit (m/s², rad/s²): one, one per task coordinate, or one per feature coordinate</member></meta>
      </type>
      <type id="max_jerk" prototype="float_csv">
        <meta><member id="description">Jerk limit (m/s³, rad/s³): one, one per task coordinate, or one per feature coordinate</member></meta>
      </type>
    </data>
  </type>

  <type id="trajectory_error_monitor" prototype="control_error_monitor">
    <meta>
      <member id="description">A control_error_monitor that judges the errors only once its skill's trajectory has ended (while it runs, the errors are the distance to the trajectory)</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.trajectory</member>
          <member id="class">TrajectoryErrorMonitor</member>
        </clone>
      </member>
    </meta>
  </type>

  <clone id="lin_trajectory" prototype="lin_motion">
    <meta>
      <member id="description">lin_motion along a straight, jerk-limited trajectory: the tool's `axes` relative to `target` to `offsets`, within `max_velocity`, `max_acceleration` and `max_jerk`; succeeded when the trajectory has ended and the tool is within 1 mm and 5 mrad</member>
    </meta>
    <type id="max_velocity" prototype="float_csv">
      <meta><member id="description">Velocity limit: one per feature coordinate (m/s for x, y, z; rad/s for roll, pitch, yaw), or one per axis</member></meta>
      <data>0.1, 0.1, 0.1, 0.5, 0.5, 0.5</data>
    </type>
    <type id="max_acceleration" prototype="float_csv">
      <meta><member id="description">Acceleration limit: one per feature coordinate (m/s², rad/s²), or one per axis</member></meta>
      <data>0.5, 0.5, 0.5, 2, 2, 2</data>
    </type>
    <type id="max_jerk" prototype="float_csv">
      <meta>
        <member id="description">Jerk limit: one per feature coordinate (m/s³, rad/s³), or one per axis</member>
        <member id="visibility">expert</member>
      </meta>
      <data>5, 5, 5, 20, 20, 20</data>
    </type>
    <member id="scripts">
      <clone id="trajectory" prototype="trajectory_script">
        <member id="max_velocity" reference_id="max_velocity"/>
        <member id="max_acceleration" reference_id="max_acceleration"/>
        <member id="max_jerk" reference_id="max_jerk"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="monitor" prototype="trajectory_error_monitor">
        <member id="coordinates" reference_id="axes"/>
        <member id="errors">0.001, 0.001, 0.001, 0.005, 0.005, 0.005</member>
      </clone>
    </member>
  </clone>

  <clone id="ptp_trajectory" prototype="joint_motion">
    <meta>
      <member id="description">Point-to-point motion in joint space along a jerk-limited trajectory: every joint to `positions` (rad), synchronized, within `max_velocity`, `max_acceleration` and `max_jerk`; succeeded when the trajectory has ended and every joint is within 2 mrad</member>
    </meta>
    <type id="max_velocity" prototype="float_csv">
      <meta><member id="description">Joint velocity limit (rad/s): one for every joint, or one per joint</member></meta>
      <data>0.5</data>
    </type>
    <type id="max_acceleration" prototype="float_csv">
      <meta><member id="description">Joint acceleration limit (rad/s²): one for every joint, or one per joint</member></meta>
      <data>1.0</data>
    </type>
    <type id="max_jerk" prototype="float_csv">
      <meta>
        <member id="description">Joint jerk limit (rad/s³): one for every joint, or one per joint</member>
        <member id="visibility">expert</member>
      </meta>
      <data>5.0</data>
    </type>
    <member id="scripts">
      <clone id="trajectory" prototype="trajectory_script">
        <member id="max_velocity" reference_id="max_velocity"/>
        <member id="max_acceleration" reference_id="max_acceleration"/>
        <member id="max_jerk" reference_id="max_jerk"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="reached" prototype="trajectory_error_monitor">
        <member id="errors">0.002</member>
      </clone>
    </member>
  </clone>
</library>
