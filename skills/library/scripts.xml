<library>
  <!-- Scripts and the skills built from them (paper, section IV.A: tare sensors, control grippers). -->
  <type id="tare_sensor_script" prototype="script">
    <meta>
      <member id="description">At start, takes the current force/torque reading as zero</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.tare</member>
          <member id="class">TareSensorScript</member>
        </clone>
      </member>
    </meta>
  </type>

  <type id="gripper_script" prototype="script">
    <meta>
      <member id="description">At start, commands the gripper's finger opening</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.gripper</member>
          <member id="class">GripperScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="opening" prototype="float">
        <meta>
          <member id="description">Finger opening (m)</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
      </type>
    </data>
  </type>

  <clone id="tare" prototype="idle">
    <meta>
      <member id="description">Takes the force/torque sensor's current reading as zero (the tool's weight), then succeeds</member>
    </meta>
    <member id="scripts">
      <clone id="tare" prototype="tare_sensor_script"/>
    </member>
    <member id="monitors">
      <clone id="done" prototype="duration_monitor">
        <member id="duration">0</member>
      </clone>
    </member>
  </clone>

  <clone id="gripper_skill" prototype="idle">
    <meta>
      <member id="description">Moves the gripper's fingers to `opening` (m between the fingertips) and succeeds when they stop</member>
    </meta>
    <clone id="opening" prototype="float"/>
    <member id="scripts">
      <clone id="fingers" prototype="gripper_script">
        <member id="opening" reference_id="opening"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="stopped" prototype="gripper_monitor"/>
    </member>
  </clone>

  <clone id="open_gripper" prototype="gripper_skill">
    <meta>
      <member id="description">Opens the gripper to `opening` (default 0.04 m)</member>
    </meta>
    <member id="opening" reference_id="robot.gripper.open"/>
  </clone>

  <clone id="close_gripper" prototype="gripper_skill">
    <meta>
      <member id="description">Closes the gripper (to `opening`, default fully): succeeded when the fingers stop</member>
    </meta>
    <member id="opening" reference_id="robot.gripper.closed"/>
  </clone>

  <!-- Closes the gripper on a part: ends with grasp_failed when the fingers close on nothing. -->
  <clone id="grasp" prototype="close_gripper">
    <meta>
      <member id="description">close_gripper on a part: succeeded when the fingers stop on it; grasp_failed when they close past `min_opening` (nothing held)</member>
    </meta>
    <type id="min_width" prototype="float">
      <meta><member id="description">Narrowest opening (m, per finger) that still means a part is held</member></meta>
      <data>0.002</data>
    </type>
    <member id="monitors">
      <member id="stopped">
        <member id="min_opening" reference_id="min_width"/>
      </member>
    </member>
  </clone>
</library>
