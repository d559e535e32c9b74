<library>
  <!-- top_hat_rail (scene top_hat_rail; DESIGN section 9): the held terminal block (tool
       grip_point at its latch point) is put above the rail at the clip position, brought
       down to the lips with guarded_approach, pressed on until it latches, released and the hand retreats. Runnable as
       workbench run skills/applications/top_hat_rail.xml, scene top_hat_rail. -->
  <clone id="top_hat_rail" prototype="sequence_skill">
    <meta>
      <member id="description">Clips the held block onto the rail at `clip` (offsets in the rail frame: x along the rail), pressing down at 5 mm/s until it latches (the tool's height above the rail drops below `latched_z`, m: the jaws snapped under the lips; ends with press_failed if the force along the rail normal exceeds `max_force`, N, first), then releases it and retreats by `retreat` (offsets from the release pose)</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="target" prototype="frame">rail</clone>
    <clone id="above" prototype="float_csv">0.1, 0, 0.03, 0, 0, 0</clone>
    <clone id="contact_force" prototype="float">2.0</clone>
    <clone id="max_force" prototype="float">70.0</clone>
    <clone id="latched_z" prototype="float">0.0085</clone>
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
      <!-- pushing the jaws over the lips takes about 40 N; once they snap under the lips the
           force drops and the block drops about 2.5 mm onto the lips: the tool's height in
           the rail frame says "latched"; more than `max_force` without latching is
           press_failed -->
      <clone id="press" prototype="guarded_approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">z</member>
        <member id="velocity">-0.005</member>
        <member id="coordinate">fz</member>
        <member id="threshold" reference_id="max_force"/>
        <member id="event">press_failed</member>
        <member id="skills">
          <member id="guard">
            <member id="monitors">
              <clone id="latched" prototype="threshold_monitor">
                <member id="coordinate">z</member>
                <member id="comparison">less</member>
                <member id="threshold" reference_id="latched_z"/>
                <member id="samples">3</member>
                <member id="event">succeeded</member>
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
