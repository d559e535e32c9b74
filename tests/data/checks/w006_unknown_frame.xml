<library>
  <!-- W006 (with scene tabletop): there is no hole in that scene -->
  <clone id="to_the_hole" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">hole</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
  </clone>
  <!-- no warning: relative_lin_start is the frame relative_lin's script makes -->
  <clone id="up_from_here" prototype="relative_lin">
    <member id="tool">grip_point</member>
    <member id="axes">z</member>
    <member id="offsets">0.05</member>
  </clone>
  <!-- W006: nor component_3, one of a frame list's frames -->
  <clone id="visit_parts" prototype="idle_duration">
    <member id="scripts">
      <clone prototype="frame_list_script">
        <member id="frames">component_1, component_3</member>
        <member id="frame">current_part</member>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
  </clone>
</library>
