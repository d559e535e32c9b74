<library>
  <!-- Skills with Cartesian feature coordinates (paper, Listings 2-5). -->
  <clone id="cartesian" prototype="skill">
    <meta>
      <member id="description">A tool frame moved relative to a target frame: the Cartesian kinematic loop (x, y, z, roll, pitch, yaw of the tool in the target frame) that the Cartesian skills constrain</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame that is moved (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">The frame the tool is positioned relative to</member>
        <member id="visibility">required</member>
      </meta>
    </type>

    <member id="kinematic_elements">
      <clone prototype="kinematic_loop">
        <member id="robot_chains">
          <reference reference_id="robot.chain"/>
          <clone id="ch_tool" prototype="cartesian_chain">
            <member id="coordinate_type">object</member>
            <member id="base" reference_id="robot.ee_link"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
        <member id="feature_chains">
          <clone id="ch_target" prototype="cartesian_chain">
            <member id="coordinate_type">object</member>
            <member id="base" reference_id="robot.base_link"/>
            <member id="tip" reference_id="target"/>
          </clone>
          <clone id="ch_feature" prototype="cartesian_chain">
            <member id="coordinate_type">feature</member>
            <member id="base" reference_id="target"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="cartesian_tracking" prototype="cartesian">
    <meta>
      <member id="description">Tracks a pose of the tool relative to `target`: `axes` follow `offsets` under position control (the rest held at their values too)</member>
    </meta>
    <clone id="axes" prototype="string_csv"/>
    <clone id="offsets" prototype="float_csv"/>

    <member id="tasks">
      <clone id="tracking_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="offsets"/>
        <member id="controller_assignments">
          <clone id="position" prototype="controller_assignment">
            <member id="coordinates">x, y, z</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">0.25</member>
              </clone>
            </member>
          </clone>
          <clone id="orientation" prototype="controller_assignment">
            <member id="coordinates">roll, pitch, yaw</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">1.0</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="lin_motion" prototype="cartesian_tracking">
    <meta>
      <member id="description">Moves the tool in a straight line to `offsets` on `axes` relative to `target` (paper, Listings 3-4); succeeded when every axis is within its tolerance</member>
    </meta>
    <member id="monitors">
      <clone id="monitor" prototype="control_error_monitor">
        <member id="coordinates" reference_id="axes"/>
        <member id="errors">
          0.001, 0.001, 0.001, 0.005, 0.005, 0.005
        </member>
      </clone>
    </member>
  </clone>

  <clone id="hold_pose" prototype="cartesian_tracking">
    <meta>
      <member id="description">Holds the tool where it is at the start (a temporary frame), stiffly: other skills of a concurrency move or press while it keeps the rest</member>
    </meta>
    <member id="target">hold_temp_frame</member>
    <!-- holding is stiffer than moving: a push is corrected within a few cycles -->
    <member id="tasks">
      <member id="tracking_task">
        <member id="controller_assignments">
          <member id="position"><member id="controller"><member id="gain">25</member></member></member>
          <member id="orientation"><member id="controller"><member id="gain">25</member></member></member>
        </member>
      </member>
    </member>
    <member id="scripts">
      <clone prototype="temp_frame_script">
        <member id="frame" reference_id="target"/>
        <member id="source" reference_id="tool"/>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
  </clone>

  <!-- Moves the tool relative to the pose it had when the skill started. -->
  <clone id="relative_lin" prototype="lin_motion">
    <meta>
      <member id="description">lin_motion by `offsets` on `axes` from where the tool stands at the start (a temporary frame), not from a taught frame</member>
    </meta>
    <member id="target">relative_lin_start</member>
    <member id="scripts">
      <clone prototype="temp_frame_script">
        <member id="frame" reference_id="target"/>
        <member id="source" reference_id="tool"/>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
  </clone>
</library>
