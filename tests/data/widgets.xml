<library>
<!-- A lin_motion with members of the kinds the panel's other tests do not meet in the
     library: a float bounded on both sides, a bool (tests/test_widgets.py). -->
<clone id="tuned_lin_motion" prototype="lin_motion">
  <member id="tool">grip_point</member>
  <member id="target">component_1</member>
  <member id="axes">z</member>
  <member id="offsets">0.1</member>
  <type id="speed" prototype="float">
    <meta>
      <member id="description">A fraction of the tool's top speed</member>
      <member id="restrictions"><member id="min">0</member><member id="max">1</member></member>
    </meta>
    <data>0.5</data>
  </type>
  <type id="verbose" prototype="bool">
    <meta><member id="description">Say more</member></meta>
    <data>false</data>
  </type>
</clone>
</library>
