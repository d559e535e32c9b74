<library>
  <!-- W006 (with scene tabletop): there is no hole in that scene -->
  <clone id="to_the_hole" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">hole</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
  </clone>
</library>
