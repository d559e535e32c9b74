<library>
  <!-- W002: the sequence waits for `stay`, a tracking skill without a monitor -->
  <clone id="never_ends" prototype="sequence_skill">
    <member id="skills">
      <clone id="up" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">z</member>
        <member id="offsets">0.1</member>
      </clone>
      <clone id="stay" prototype="cartesian_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
      </clone>
    </member>
  </clone>
  <!-- no warning: the tracking runs beside a motion that ends the concurrency -->
  <clone id="ends_beside" prototype="concurrency_skill">
    <member id="skills">
      <clone id="up" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">z</member>
        <member id="offsets">0.1</member>
      </clone>
      <clone id="stay" prototype="cartesian_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">x, y</member>
      </clone>
    </member>
  </clone>
  <!-- W002: none of the concurrency's sub-skills ends -->
  <clone id="holds_forever" prototype="concurrency_skill">
    <member id="skills">
      <clone id="stay" prototype="cartesian_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
      </clone>
    </member>
  </clone>
  <!-- W002: the statechart's one state never ends -->
  <clone id="stays_in_its_state" prototype="statechart_skill">
    <member id="skills">
      <clone id="stay" prototype="cartesian_tracking">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
      </clone>
    </member>
  </clone>
</library>
