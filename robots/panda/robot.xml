<library>
  <!-- The Franka-Panda-like arm (robots/panda/panda.xml). Limits are the
       published Panda values, in rad, rad/s and Nm. The tool body
       (panda_hand, child of the F/T sensor body panda_ft_sensor) carries the
       parallel gripper; scene tool frames are attached to it. -->
  <clone id="robot" prototype="robot_description">
    <member id="name">panda</member>
    <member id="model">panda.xml</member>
    <member id="base_link">panda_link0</member>
    <member id="ee_link">panda_flange</member>
    <member id="joints">panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7</member>
    <member id="home">0, -0.785, 0, -2.356, 0, 1.571, 0.785</member>
    <member id="position_lower">-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973</member>
    <member id="position_upper">2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973</member>
    <member id="velocity_limit">2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61</member>
    <member id="effort_limit">87, 87, 87, 87, 12, 12, 12</member>
    <member id="acceleration_limit">15, 7.5, 10, 12.5, 15, 20, 20</member>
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
