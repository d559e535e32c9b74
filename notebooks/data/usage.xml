<library>
<!-- The usages of Listings 4 and 6, verbatim, on the library's own skills. -->
<!-- Using the lin_motion skill -->
<clone id="my_lin_motion" prototype="lin_motion">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">z</member>
  <member id="offsets">0.1</member>
</clone>

<!-- Simple usage of the approach skill -->
<clone id="my_approach" prototype="approach">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="offsets">0, 0, 0.1, 0, 0, 0</member>
</clone>
</library>
