<library>
  <!-- top_hat_rail (scene top_hat_rail; DESIGN section 9; paper, Fig. 6): the held terminal
       block (tool grip_point at its latch point) is put above the rail at the clip
       position and brought down onto the rail's lips with guarded_approach; then a
       guarded_slide (velocity feed-forward along the rail, a pressing force down onto
       it with no force across it: the jaws' chamfers centre the block on the rail; the
       rest held) until the block latches: its jaws spring over the lips and it settles
       on them, sunk at least `latch_travel` below where it met the rail. Then the
       gripper releases it and the hand retreats. Runnable as
       workbench run skills/applications/top_hat_rail.xml, scene top_hat_rail. -->
  <clone id="top_hat_rail" prototype="sequence_skill">
    <meta>
      <member id="description">Clips the held block onto the rail at `clip` (offsets in the rail frame: x along the rail): down onto the rail until the force along its normal exceeds `contact_force` (N), then slides it along the rail at `slide_velocity` (m/s) pressing with `press_force` (N, across and along the normal) until it latches (settled `latch_travel` m below where it met the rail; latched is checked first); press_failed if it stops sinking sooner, or if the force along the rail exceeds `max_force` (N); then releases it and retreats by `retreat` (offsets from the release pose)</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="target" prototype="frame">rail</clone>
    <clone id="above" prototype="float_csv">0.1, 0, 0.03, 0, 0, 0</clone>
    <clone id="contact_force" prototype="float">2.0</clone>
    <type id="slide_velocity" prototype="float_csv">
      <meta><member id="description">Velocity along the rail while pressing (m/s)</member></meta>
      <data>0.005</data>
    </type>
    <type id="press_force" prototype="float_csv">
      <meta><member id="description">Force across the rail (y) and along its normal (z) while sliding (N): the jaws give at 10-15 N</member></meta>
      <data>0, -50</data>
    </type>
    <type id="latch_travel" prototype="float">
      <meta>
        <member id="description">How far the block sinks from where it met the rail until it sits latched on the lips (m; about 4 mm here)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.0025</data>
    </type>
    <clone id="max_force" prototype="float">70.0</clone>
    <clone id="retreat" prototype="float_csv">0, 0, 0.1, 0, 0, 0</clone>

    <member id="skills">
      <clone id="above_clip" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="touch" prototype="guarded_approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">z</member>
        <member id="velocity">-0.01</member>
        <member id="coordinate">fz</member>
        <member id="threshold" reference_id="contact_force"/>
      </clone>
      <!-- Fig. 6: slide along the rail (x) pressing onto it (z), free across it (y), the
           rest held; the jaws spring open over the lips and snap under them, and the
           block settles on the lips: it stops sinking (latched) -->
      <clone id="press" prototype="guarded_slide">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">x</member>
        <member id="velocity" reference_id="slide_velocity"/>
        <member id="force_axes">y, z</member>
        <member id="force" reference_id="press_force"/>
        <member id="stop_coordinate">fx</member>
        <member id="threshold" reference_id="max_force"/>
        <member id="event">press_failed</member>
        <member id="skills">
          <!-- when the jaws give, the block follows at most at 10 mm/s: it settles on the
               lips instead of slamming onto them -->
          <member id="press">
            <member id="tasks">
              <member id="force_task">
                <member id="controller_assignments">
                  <member id="admittance">
                    <member id="controller"><member id="max_velocity">0.01</member></member>
                  </member>
                </member>
              </member>
            </member>
          </member>
          <member id="guard">
            <member id="monitors">
              <clone id="latched" prototype="stall_monitor">
                <member id="coordinate">z</member>
                <member id="distance">0.0001</member>
                <member id="duration">0.1</member>
                <member id="min_travel" reference_id="latch_travel"/>
                <member id="event">succeeded</member>
              </clone>
              <clone id="stuck" prototype="stall_monitor">
                <member id="coordinate">z</member>
                <member id="distance">0.0001</member>
                <member id="duration">0.5</member>
                <member id="event">press_failed</member>
              </clone>
            </member>
          </member>
        </member>
      </clone>
      <clone id="release" prototype="open_gripper"/>
      <clone id="back" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="retreat"/>
      </clone>
    </member>
  </clone>
</library>
