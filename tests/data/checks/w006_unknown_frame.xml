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
</library>
