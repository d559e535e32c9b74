<library>
  <!-- Skills with joint coordinates (paper, section IV.A: "similar families of skills are
       created for other types of feature coordinates, e.g. robot joint coordinates"). -->
  <clone id="joint" prototype="skill">
    <meta>
      <member id="description">The robot's joints as coordinates (a joint-space loop): the base of the joint skills</member>
    </meta>
    <member id="kinematic_elements">
      <clone prototype="kinematic_loop">
        <member id="robot_chains">
          <reference reference_id="robot.chain"/>
        </member>
        <!-- the robot's own chain as the feature chain: the feature coordinates are q -->
        <member id="feature_chains">
          <reference reference_id="robot.chain"/>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="joint_motion" prototype="joint">
    <meta>
      <member id="description">Moves every joint to `positions` (rad) under position control (a point-to-point motion in joint space); succeeded within tolerance</member>
    </meta>
    <type id="positions" prototype="float_csv">
      <meta>
        <member id="description">Target joint positions (rad), one per joint of the robot</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="tasks">
      <clone id="joint_task" prototype="task">
        <member id="desired" reference_id="positions"/>
        <member id="controller_assignments">
          <clone id="joints" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">3.0</member>
                <member id="max_velocity">1.0</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="monitors">
      <clone id="reached" prototype="control_error_monitor">
        <!-- one threshold for every joint -->
        <member id="errors">0.002</member>
      </clone>
    </member>
  </clone>

  <clone id="move_home" prototype="joint_motion">
    <meta>
      <member id="description">joint_motion to the robot's home posture (`robot.home`)</member>
    </meta>
    <member id="positions" reference_id="robot.home"/>
  </clone>
</library>
