<library>
  <!-- The UR5e-like arm (robots/ur5e/ur5e.xml). Limits are the published
       UR5e values, in rad, rad/s and Nm. The tool body (ur5e_hand, child of
       the F/T sensor body ur5e_ft_sensor) carries the same parallel gripper
       as the panda; scene tool frames are attached to it. -->
  <clone id="robot" prototype="robot_description">
    <member id="name">ur5e</member>
    <member id="model">ur5e.xml</member>
    <member id="base_link">ur5e_base</member>
    <member id="ee_link">ur5e_flange</member>
    <member id="joints">ur5e_joint1, ur5e_joint2, ur5e_joint3, ur5e_joint4, ur5e_joint5, ur5e_joint6</member>
    <member id="home">3.1416, -1.5708, 1.5708, -1.5708, -1.5708, 0</member>
    <member id="position_lower">-6.2832, -6.2832, -3.1416, -6.2832, -6.2832, -6.2832</member>
    <member id="position_upper">6.2832, 6.2832, 3.1416, 6.2832, 6.2832, 6.2832</member>
    <member id="velocity_limit">3.1416, 3.1416, 3.1416, 3.1416, 3.1416, 3.1416</member>
    <member id="effort_limit">150, 150, 150, 28, 28, 28</member>
    <member id="acceleration_limit">10, 10, 10, 15, 15, 15</member>
    <!-- the safety stop on the tared wrist force (N): the workbench's choice, not a datasheet value -->
    <member id="max_contact_force">150</member>
    <!-- a fault or a stop switches the screwdriver off (screwdriving's output) -->
    <member id="safe_outputs">
      <clone id="screwdriver_on" prototype="bool">false</clone>
    </member>
    <member id="sensor">
      <member id="site">ft_site</member>
      <member id="force">ft_force</member>
      <member id="torque">ft_torque</member>
    </member>
    <member id="gripper">
      <member id="actuator">gripper</member>
      <member id="open">0.04</member>
      <member id="closed">0.0</member>
    </member>
  </clone>
</library>
