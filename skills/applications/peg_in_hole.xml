<library>
  <!-- peg_in_hole (scene peg_in_hole; DESIGN section 9): the held peg (tool grip_point at
       its tip) is put above the taught hole and brought down until it meets something.
       The hole may not be where it was taught (about a millimetre sideways, two in
       height): a peg that met the block's surface searches for the hole along a spiral,
       pressing down, until it drops in; a peg that met nothing is in the hole already.
       Then it is pushed in, compliant across the hole and in tilt, until it is `end_z`
       below where it was found in the hole: judged by where the peg went, not by the
       taught frame. Fails with hole_not_found (searched `search_radius` without a drop)
       or jammed (stopped going in). Runnable as
       workbench run skills/applications/peg_in_hole.xml, scene peg_in_hole. -->

  <!-- The insertion (library `insert`): press along -z of the hole frame, zero force
       across it and zero torque about x and y (the peg finds the hole's axis), yaw held;
       succeeded once the tip is `end_z` below where the insertion started. -->
  <clone id="compliant_insert" prototype="insert">
    <meta>
      <member id="description">Pushes `tool` into `target` with `force` (N, along -z of the target), with zero force across the axis and zero torque about x and y; succeeded once the tool is `end_z` (m) below where the insertion started, jammed if it stops going in before</member>
    </meta>
  </clone>

  <clone id="peg_in_hole" prototype="statechart_skill">
    <meta>
      <member id="description">Peg into hole: above the taught hole, guarded approach until contact; a spiral search under a pressing force if the peg met the surface; a compliant insertion until the tip is `end_z` below where it entered the hole. Ends with succeeded, hole_not_found or jammed</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="target" prototype="frame">hole</clone>
    <clone id="above" prototype="float_csv">0, 0, 0.02, 0, 0, 0</clone>
    <type id="end_z" prototype="float">
      <meta>
        <member id="description">How far the tip goes in past where it was found in the hole (m, negative: in); 21 mm puts it at least 20 mm deep</member>
        <member id="restrictions"><member id="max">0</member></member>
      </meta>
      <data>-0.021</data>
    </type>
    <type id="entered_z" prototype="float">
      <meta>
        <member id="description">A peg that met nothing is in the hole once its tip is this far below the taught entry (m): more than the hole's height may be off</member>
        <member id="visibility">expert</member>
      </meta>
      <data>-0.004</data>
    </type>
    <type id="search_radius" prototype="float">
      <meta>
        <member id="description">How far from where the peg met the surface the search goes (m)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.002</data>
    </type>
    <member id="initial">above_hole</member>

    <member id="skills">
      <clone id="above_hole" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="above"/>
        <!-- the fit leaves 0.25 mm a side (less the contact margin): align precisely, so
             that a hole where it was taught is entered without touching -->
        <member id="monitors">
          <member id="monitor">
            <member id="errors">0.00002, 0.00002, 0.0001, 0.0005, 0.0005, 0.0005</member>
          </member>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">touch</member>
          </clone>
        </member>
      </clone>
      <!-- down until contact (succeeded: on the surface), or `entered` without one -->
      <clone id="touch" prototype="guarded_approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">z</member>
        <member id="velocity">-0.01</member>
        <member id="threshold">5.0</member>
        <member id="skills">
          <member id="guard">
            <member id="monitors">
              <clone id="entered" prototype="threshold_monitor">
                <member id="coordinate">z</member>
                <member id="comparison">less</member>
                <member id="threshold" reference_id="entered_z"/>
                <member id="event">entered</member>
              </clone>
            </member>
          </member>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">search</member>
          </clone>
          <clone prototype="transition">
            <member id="event">entered</member>
            <member id="target">insert</member>
          </clone>
        </member>
      </clone>
      <clone id="search" prototype="spiral_search">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="radius" reference_id="search_radius"/>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">insert</member>
          </clone>
        </member>
      </clone>
      <clone id="insert" prototype="compliant_insert">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="end_z" reference_id="end_z"/>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="outcome">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
