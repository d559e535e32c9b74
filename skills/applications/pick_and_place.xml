<library>
  <!-- pick_and_place (scene tabletop; DESIGN section 9): picks the part at component_1 and
       places it at component_2. The part may lie a few millimetres from where it was
       taught: the centering grasp brings it between the fingers' centres, so it is
       placed where it should be. Runnable as
       workbench run skills/applications/pick_and_place.xml, scene tabletop. -->
  <clone id="pick_and_place" prototype="sequence_skill">
    <meta>
      <member id="description">Picks the part at `pick` from above with a centering grasp (grasp_failed when the fingers close on nothing), lifts it by `lift` (offsets from the grasp pose, tool frame z up), carries it above `place`, sets it down, releases it and retreats</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="pick" prototype="frame">component_1</clone>
    <clone id="place" prototype="frame">component_2</clone>
    <clone id="above" prototype="float_csv">0, 0, 0.1, 0, 0, 0</clone>
    <clone id="lift" prototype="float_csv">0, 0, 0.1, 0, 0, 0</clone>

    <member id="skills">
      <clone id="open" prototype="open_gripper"/>
      <clone id="approach_part" prototype="approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="pick"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="grasp" prototype="grasp"/>
      <!-- closed across the part; now along it after a quarter turn, then across again:
           the part is centred between the fingers even if it lay a few mm off -->
      <clone id="center" prototype="center_in_gripper">
        <member id="tool" reference_id="tool"/>
      </clone>
      <clone id="lift_part" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="lift"/>
      </clone>
      <clone id="carry" prototype="approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="place"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="release" prototype="open_gripper"/>
      <clone id="retreat" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="lift"/>
      </clone>
    </member>
  </clone>
</library>
