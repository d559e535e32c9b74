<library>
<!-- Notebook 03's usages of the force skills (skills/library/force.xml), on the
     tabletop scene: component_2's frame lies on the table top, z up. -->

<!-- From 3 cm above the table, down at 10 mm/s until the fingers touch it:
     guarded_approach ends with succeeded once |f| exceeds its threshold (5 N). -->
<clone id="touch_table" prototype="sequence_skill">
  <member id="skills">
    <clone id="above" prototype="lin_motion">
      <member id="tool">grip_point</member>
      <member id="target">component_2</member>
      <member id="offsets">0, 0, 0.03, 0, 0, 0</member>
    </clone>
    <clone id="touch" prototype="guarded_approach">
      <member id="tool">grip_point</member>
      <member id="target">component_2</member>
      <member id="velocity">-0.01</member>
      <member id="threshold">5.0</member>
    </clone>
  </member>
</clone>

<!-- Touch gently (1 N), then press on the table with 10 N for 2 s: apply_force
     along z (pressing down is a negative fz), everything else held. -->
<clone id="press_table" prototype="sequence_skill">
  <member id="skills">
    <clone id="above" prototype="lin_motion">
      <member id="tool">grip_point</member>
      <member id="target">component_2</member>
      <member id="offsets">0, 0, 0.005, 0, 0, 0</member>
    </clone>
    <clone id="touch" prototype="guarded_approach">
      <member id="tool">grip_point</member>
      <member id="target">component_2</member>
      <member id="velocity">-0.005</member>
      <member id="threshold">1.0</member>
    </clone>
    <clone id="press" prototype="concurrency_skill">
      <member id="skills">
        <clone id="force" prototype="apply_force">
          <member id="tool">grip_point</member>
          <member id="target">component_2</member>
          <member id="axes">z</member>
          <member id="force">-10</member>
        </clone>
        <clone id="hold" prototype="hold_pose">
          <member id="tool">grip_point</member>
        </clone>
        <clone id="timer" prototype="idle_duration">
          <member id="duration">2</member>
        </clone>
      </member>
    </clone>
  </member>
</clone>
</library>
