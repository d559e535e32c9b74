<library>
  <!-- W009: three velocities for the two axes x, y -->
  <clone id="three_for_two" prototype="cartesian_velocity">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">x, y</member>
    <member id="velocity">0.01, 0.02, 0.03</member>
  </clone>
  <!-- no warning: one velocity for all the axes -->
  <clone id="one_for_two" prototype="cartesian_velocity">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">x, y</member>
    <member id="velocity">0.01</member>
  </clone>
  <!-- W009: three velocity limits of a trajectory for two axes (of six coordinates) -->
  <clone id="limits_for_three" prototype="lin_trajectory">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">x, y</member>
    <member id="offsets">0.1, 0.1</member>
    <member id="max_velocity">0.1, 0.1, 0.1</member>
  </clone>
</library>
