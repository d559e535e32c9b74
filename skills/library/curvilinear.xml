<library>
  <!-- Skills with cylindrical and spherical feature coordinates, built like `cartesian`. -->
  <clone id="cylindrical" prototype="skill">
    <meta>
      <member id="description">A tool moved relative to a target in cylindrical coordinates (radius, angle, height about the target's z): the loop the cylindrical skills constrain</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <member id="kinematic_elements">
      <clone prototype="kinematic_loop">
        <member id="robot_chains">
          <reference reference_id="robot.chain"/>
          <clone id="ch_tool" prototype="cartesian_chain">
            <member id="base" reference_id="robot.ee_link"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
        <member id="feature_chains">
          <clone id="ch_target" prototype="cartesian_chain">
            <member id="base" reference_id="robot.base_link"/>
            <member id="tip" reference_id="target"/>
          </clone>
          <clone id="ch_feature" prototype="cylindrical_chain">
            <member id="coordinate_type">feature</member>
            <member id="base" reference_id="target"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="spherical" prototype="skill">
    <meta>
      <member id="description">A tool moved relative to a target in spherical coordinates (radius, azimuth, elevation about the target's origin): the loop the spherical skills constrain</member>
    </meta>
    <clone id="tool" prototype="frame"/>
    <clone id="target" prototype="frame"/>
    <member id="kinematic_elements">
      <clone prototype="kinematic_loop">
        <member id="robot_chains">
          <reference reference_id="robot.chain"/>
          <clone id="ch_tool" prototype="cartesian_chain">
            <member id="base" reference_id="robot.ee_link"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
        <member id="feature_chains">
          <clone id="ch_target" prototype="cartesian_chain">
            <member id="base" reference_id="robot.base_link"/>
            <member id="tip" reference_id="target"/>
          </clone>
          <clone id="ch_feature" prototype="spherical_chain">
            <member id="coordinate_type">feature</member>
            <member id="base" reference_id="target"/>
            <member id="tip" reference_id="tool"/>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
