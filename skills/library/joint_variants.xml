<library>
  <!-- The joint-space family's variants (issue 12; pitasc: ptp, relative ptp, tracking,
       velocity): clones of joint.xml's skills. -->

  <type id="relative_desired_script" prototype="script">
    <meta>
      <member id="description">At start, adds each task coordinate's value at that moment to its desired value: the skill's targets become offsets from where it started (force-controlled coordinates keep their force)</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.relative_desired</member>
          <member id="class">RelativeDesiredScript</member>
        </clone>
      </member>
    </meta>
  </type>

  <clone id="ptp" prototype="joint_motion">
    <meta>
      <member id="description">Point-to-point motion in joint space: every joint to `positions` (rad) at once; succeeded when all are within 2 mrad</member>
    </meta>
  </clone>

  <clone id="relative_ptp" prototype="joint_motion">
    <meta>
      <member id="description">Point-to-point motion in joint space by `offsets` (rad, one per joint) from the joint positions at the start; succeeded when all are within 2 mrad</member>
    </meta>
    <type id="offsets" prototype="float_csv">
      <meta>
        <member id="description">How far each joint turns (rad), one per joint of the robot</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="positions" reference_id="offsets"/>
    <member id="scripts">
      <clone id="relative" prototype="relative_desired_script"/>
    </member>
  </clone>

  <!-- joint_motion's task without its monitor: keeps following `positions` (an edit
       while it runs moves the robot) until another skill's event ends it. -->
  <clone id="joint_tracking" prototype="joint">
    <meta>
      <member id="description">Keeps every joint at `positions` (rad), following them when they are edited; no stop condition of its own</member>
    </meta>
    <type id="positions" prototype="float_csv">
      <meta>
        <member id="description">Joint positions followed (rad), one per joint of the robot</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="gain" prototype="float">
      <meta>
        <member id="description">Position gain (1/s)</member>
        <member id="restrictions"><member id="min">0</member></member>
        <member id="visibility">expert</member>
      </meta>
      <data>3.0</data>
    </type>
    <member id="tasks">
      <clone id="joint_task" prototype="task">
        <member id="desired" reference_id="positions"/>
        <member id="controller_assignments">
          <clone id="joints" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain" reference_id="gain"/>
                <member id="max_velocity">1.0</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="joint_velocity" prototype="joint">
    <meta>
      <member id="description">Turns the joints with the constant velocities `velocity` (rad/s: one for every joint, or one per joint) for `duration` seconds</member>
    </meta>
    <type id="velocity" prototype="float_csv">
      <meta><member id="description">Joint velocities (rad/s): one for every joint, or one per joint</member></meta>
      <data>0.0</data>
    </type>
    <type id="duration" prototype="float">
      <meta>
        <member id="description">Seconds the motion lasts</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>1.0</data>
    </type>
    <member id="tasks">
      <clone id="velocity_task" prototype="task">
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
    <member id="monitors">
      <clone id="elapsed" prototype="duration_monitor">
        <member id="duration" reference_id="duration"/>
      </clone>
    </member>
  </clone>
</library>
