<library>
  <!-- Composed skills (paper, Listing 6). -->
  <clone id="approach" prototype="sequence_skill">
    <meta>
      <member id="description">A sequence: above the target at `offsets`, then onto it (paper, Listing 6)</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <clone id="offsets" prototype="float_csv"/>

    <member id="skills">
      <clone id="above" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="offsets" reference_id="offsets"/>
      </clone>
      <clone id="onto" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
      </clone>
    </member>
  </clone>
</library>
