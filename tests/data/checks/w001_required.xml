<library>
  <!-- W001: lin_motion's target is required, and left undefined -->
  <clone id="no_target" prototype="lin_motion">
    <member id="tool">grip_point</member>
  </clone>
  <!-- no warning: a template its clone completes -->
  <clone id="from_grip_point" prototype="lin_motion">
    <member id="tool">grip_point</member>
  </clone>
  <clone id="to_the_part" prototype="from_grip_point">
    <member id="target">component_1</member>
  </clone>
</library>
