<library>
  <!-- peg_in_hole (scene peg_in_hole; DESIGN section 9): the held peg (tool grip_point at
       its tip) is put above the hole, brought down to contact with guarded_approach, then
       inserted under force control, compliant across the hole, until its tip is 20 mm
       (`end_z` = -0.021 in the taught frame, the held peg lags its tool frame by about 0.25 mm under the insertion force) below the hole entry. Runnable as
       workbench run skills/applications/peg_in_hole.xml, scene peg_in_hole. -->

  <!-- Insertion: press down along the hole axis, zero force across it and zero torque
       about the lateral axes (the peg finds the hole and straightens in it), yaw held;
       ends when the tip is deeper than `end_z` (measured in the taught hole frame). -->
  <clone id="compliant_insert" prototype="concurrency_skill">
    <meta>
      <member id="description">Pushes `tool` into `target` with `force` (N, along -z of the target), with zero force across the axis and zero torque about x and y; ends with succeeded once the tool's z in the target frame is below `end_z` (m; -0.021: 21 mm deep)</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <clone id="force" prototype="float_csv">0, 0, -25, 0, 0</clone>
    <clone id="end_z" prototype="float">-0.021</clone>

    <member id="skills">
      <clone id="press" prototype="apply_force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">x, y, z, roll, pitch</member>
        <member id="force" reference_id="force"/>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
      <clone id="deep" prototype="force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="monitors">
          <clone id="depth_reached" prototype="threshold_monitor">
            <member id="coordinate">z</member>
            <member id="comparison">less</member>
            <member id="threshold" reference_id="end_z"/>
            <member id="samples">5</member>
            <member id="event">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="peg_in_hole" prototype="sequence_skill">
    <meta>
      <member id="description">Peg into hole: above the hole, guarded approach to contact, compliant insertion until the tip's z in the hole frame is below `end_z` (m; -0.021: 21 mm deep)</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="target" prototype="frame">hole</clone>
    <clone id="above" prototype="float_csv">0, 0, 0.02, 0, 0, 0</clone>
    <clone id="end_z" prototype="float">-0.021</clone>

    <member id="skills">
      <clone id="above_hole" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="above"/>
        <!-- the fit leaves 0.25 mm a side (less the contact margin): align precisely -->
        <member id="monitors">
          <member id="monitor">
            <member id="errors">0.00002, 0.00002, 0.0001, 0.0005, 0.0005, 0.0005</member>
          </member>
        </member>
      </clone>
      <!-- down to contact; a well-aligned peg enters without touching: then the approach
           ends once the tip is 2 mm inside, and the force-controlled insertion takes over -->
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
                <member id="threshold">-0.002</member>
                <member id="event">succeeded</member>
              </clone>
            </member>
          </member>
        </member>
      </clone>
      <clone id="insert" prototype="compliant_insert">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="end_z" reference_id="end_z"/>
      </clone>
    </member>
  </clone>
</library>
