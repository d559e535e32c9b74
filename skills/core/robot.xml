<library>
  <!-- The shape of a robot descriptor; robots/<name>/robot.xml defines the global `robot`. -->
  <type id="robot_description" prototype="dictionary">
    <meta>
      <member id="description">A robot: its MuJoCo model, links, joints, limits, force/torque sensor and gripper</member>
    </meta>
    <data>
      <clone id="name" prototype="string"/>
      <type id="model" prototype="string">
        <meta><member id="description">MJCF file, relative to the descriptor</member></meta>
      </type>
      <clone id="base_link" prototype="frame"/>
      <clone id="ee_link" prototype="frame"/>
      <clone id="joints" prototype="string_csv"/>
      <clone id="home" prototype="float_csv"/>
      <clone id="position_lower" prototype="float_csv"/>
      <clone id="position_upper" prototype="float_csv"/>
      <clone id="velocity_limit" prototype="float_csv"/>
      <clone id="effort_limit" prototype="float_csv"/>
      <type id="acceleration_limit" prototype="float_csv">
        <meta>
          <member id="description">Joint acceleration bounds (rad/s²) on the commanded joint velocity (undefined: none)</member>
        </meta>
      </type>
      <type id="max_contact_force" prototype="float">
        <meta>
          <member id="description">Global safety limit (N) on the force the wrist sensor reads (tared at the run's start): a cycle reading more commands zero velocity and ends the run with force_limit_exceeded (undefined: no limit)</member>
        </meta>
      </type>
      <type id="safe_outputs" prototype="dictionary">
        <meta>
          <member id="description">The safe state of the digital outputs: each member an output and the value it takes when a run ends on a fault (error, a safety stop) or is stopped, e.g. a tool's power switched off (outputs not named here, and every output on a normal end, stay as the skills set them)</member>
        </meta>
      </type>
      <type id="sensor" prototype="dictionary">
        <meta><member id="description">The wrist force/torque sensor: its site and MuJoCo sensor names</member></meta>
        <data>
          <clone id="site" prototype="frame"/>
          <clone id="force" prototype="string"/>
          <clone id="torque" prototype="string"/>
        </data>
      </type>
      <type id="gripper" prototype="dictionary">
        <meta><member id="description">The parallel gripper: its actuator and finger openings (m)</member></meta>
        <data>
          <clone id="actuator" prototype="string"/>
          <clone id="open" prototype="float"/>
          <clone id="closed" prototype="float"/>
        </data>
      </type>
      <clone id="chain" prototype="joint_chain">
        <member id="coordinate_type">feature</member>
        <member id="base" reference_id="base_link"/>
        <member id="tip" reference_id="ee_link"/>
        <member id="joints" reference_id="joints"/>
      </clone>
    </data>
  </type>
</library>
