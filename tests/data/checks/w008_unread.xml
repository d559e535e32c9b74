<library>
  <!-- W008: `speed` is declared but nothing reads it; `spare_height` neither -->
  <clone id="unused_speed" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
    <clone id="speed" prototype="float">0.1</clone>
  </clone>
  <clone id="spare_height" prototype="float">0.2</clone>
  <!-- no warning: both read by a reference -->
  <clone id="shared_tolerance" prototype="float_csv">0.001</clone>
  <clone id="used_height" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <clone id="height" prototype="float_csv">0.1</clone>
    <member id="offsets" reference_id="height"/>
    <member id="monitors">
      <member id="monitor">
        <member id="errors" reference_id="shared_tolerance"/>
      </member>
    </member>
  </clone>
  <!-- no warning: the template's lift is read by its clone -->
  <clone id="lift_template" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <clone id="lift" prototype="float_csv">0.1</clone>
  </clone>
  <clone id="lift_by_it" prototype="lift_template">
    <member id="offsets" reference_id="lift"/>
  </clone>
</library>
