<library>
  <!-- Kinematic elements (paper, section II; DESIGN section 5). -->
  <type id="frame" prototype="string">
    <meta>
      <member id="description">Name of a frame in the frame tree: a robot link, a taught frame of the scene, a tool frame, or a temporary frame</member>
    </meta>
  </type>

  <type id="chain" prototype="dictionary">
    <meta>
      <member id="description">A kinematic chain from frame `base` to frame `tip`</member>
    </meta>
    <data>
      <type id="coordinate_type" prototype="string">
        <meta>
          <member id="description">object: a known transform; feature: provides feature coordinates</member>
          <member id="restrictions">
            <member id="enum">object, feature</member>
          </member>
        </meta>
        <data>object</data>
      </type>
      <clone id="base" prototype="frame"/>
      <clone id="tip" prototype="frame"/>
      <type id="coordinate_names" prototype="string_csv">
        <meta>
          <member id="description">Names of the feature coordinates the chain provides</member>
          <member id="visibility">hidden</member>
        </meta>
      </type>
    </data>
  </type>

  <type id="cartesian_chain" prototype="chain">
    <meta>
      <member id="description">Cartesian coordinates of tip in base: x, y, z and roll, pitch, yaw</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.kinematics.chains</member>
          <member id="class">CartesianChain</member>
        </clone>
      </member>
    </meta>
    <member id="coordinate_names">x, y, z, roll, pitch, yaw</member>
  </type>

  <type id="cylindrical_chain" prototype="chain">
    <meta>
      <member id="description">Cylindrical coordinates of tip in base (r, theta, z about base's z axis) and roll, pitch, yaw</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.kinematics.chains</member>
          <member id="class">CylindricalChain</member>
        </clone>
      </member>
    </meta>
    <member id="coordinate_names">r, theta, z, roll, pitch, yaw</member>
  </type>

  <type id="spherical_chain" prototype="chain">
    <meta>
      <member id="description">Spherical coordinates of tip in base (r, azimuth, elevation) and roll, pitch, yaw</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.kinematics.chains</member>
          <member id="class">SphericalChain</member>
        </clone>
      </member>
    </meta>
    <member id="coordinate_names">r, azimuth, elevation, roll, pitch, yaw</member>
  </type>

  <type id="joint_chain" prototype="chain">
    <meta>
      <member id="description">A robot's chain of links from base to tip, moved by `joints`; its coordinates are the joint positions</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.kinematics.chains</member>
          <member id="class">JointChain</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="joints" prototype="string_csv"/>
      <member id="coordinate_names" reference_id="joints"/>
    </data>
  </type>

  <type id="kinematic_loop" prototype="dictionary">
    <meta>
      <member id="description">Robot chains and feature chains closing a loop; yields the feature coordinates and their Jacobian</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.kinematics.loop</member>
          <member id="class">KinematicLoop</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="robot_chains" prototype="list"/>
      <clone id="feature_chains" prototype="list"/>
    </data>
  </type>
</library>
