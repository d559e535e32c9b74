<library>
<type id="control_error_monitor" prototype="monitor">
  <!-- Meta data for instantiation -->
  <meta>
    <member id="description">Checks control errors</member>
    <member id="implementation">
      <clone prototype="python">
        <member id="module">
          component_library.monitors.basic</member>
        <member id="class">ControlErrorMonitor</member>
      </clone>
      <clone prototype="orocos">
        <member id="package">monitors</member>
        <member id="component">ControlErrorMonitor</member>
      </clone>
    </member>
  </meta>

  <!-- Arguments for initialization -->
  <data>
    <clone id="coordinates" prototype="string_csv"/>
    <clone id="errors" prototype="float_csv"/>
    <clone id="samples" prototype="int">10</clone>
    <type id="event" prototype="string">
      <meta>
        <member id="description">Name of the event</member>
      </meta>
    </type>
  </data>
</type>

<clone id="cartesian" prototype="skill">
  <clone id="tool" prototype="frame"/>
  <clone id="target" prototype="frame"/>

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
  <clone id="axes" prototype="string_csv"/>
  <clone id="offsets" prototype="float_csv"/>

  <member id="tasks">
    <clone id="tracking_task" prototype="task">
      <member id="coordinates" reference_id="axes"/>
      <member id="desired" reference_id="offsets"/>
      <member id="controller_assignments">
        <clone prototype="controller_assignment">
          <member id="coordinates">x, y, z</member>
          <member id="controller">
            <clone prototype="position_controller">
              <!-- ... controller parameters -->
            </clone>
          </member>
        </clone>
      <!-- ... controller for orientation -->
    </member>
  </clone>
  </member>
</clone>

<clone id="lin_motion" prototype="cartesian_tracking">
  <member id="monitors">
    <clone id="monitor" prototype="control_error_monitor">
      <member id="coordinates" reference_id="axes"/>
      <member id="errors">
        0.001, 0.001, 0.001, 0.005, 0.005, 0.005
      </member>
    </clone>
  </member>
</clone>

<!-- Using the lin_motion skill -->
<clone id="my_lin_motion" prototype="lin_motion">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">z</member>
  <member id="offsets">0.1</member>
</clone>

<clone id="hold_pose" prototype="cartesian_tracking">
  <member id="target">hold_temp_frame</member>
  <member id="scripts">
    <clone prototype="temp_frame_script">
      <member id="frame" reference_id="target"/>
      <member id="source" reference_id="tool"/>
      <member id="parent" reference_id="robot.base_link"/>
    </clone>
  </member>
</clone>

<clone id="approach" prototype="sequence_skill">
  <clone id="tool" prototype="frame"/>
  <clone id="target" prototype="frame"/>
  <clone id="offsets" prototype="float_csv"/>

  <member id="skills">
    <clone prototype="lin_motion">
      <member id="tool" reference_id="tool"/>
      <member id="target" reference_id="target"/>
      <member id="offsets" reference_id="offsets"/>
    </clone>
    <clone prototype="lin_motion">
      <member id="tool" reference_id="tool"/>
      <member id="target" reference_id="target"/>
    </clone>
  </member>
</clone>


</library>
