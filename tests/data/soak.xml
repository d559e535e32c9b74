<library>
  <!-- A statechart that loops forever (the soak of issue 14: 100,000 cycles in one
       process): the tool goes up to 15 cm above component_1, then 5 cm down from
       where it stands (a temporary frame each time), then up again, ... A force
       guard on each state (never reached in free motion) is sampled every cycle. -->
  <clone id="soak" prototype="statechart_skill">
    <member id="skills">
      <clone id="up" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="offsets">0, 0, 0.15, 0, 0, 0</member>
        <member id="monitors">
          <clone id="guard" prototype="threshold_monitor">
            <member id="coordinate">force</member>
            <member id="comparison">greater</member>
            <member id="threshold">100</member>
            <member id="event">collision</member>
          </clone>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">down</member>
          </clone>
        </member>
      </clone>
      <clone id="down" prototype="relative_lin">
        <member id="tool">grip_point</member>
        <member id="offsets">0, 0, -0.05, 0, 0, 0</member>
        <member id="monitors">
          <clone id="guard" prototype="threshold_monitor">
            <member id="coordinate">force</member>
            <member id="comparison">greater</member>
            <member id="threshold">100</member>
            <member id="event">collision</member>
          </clone>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">up</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
