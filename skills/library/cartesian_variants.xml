<library>
  <!-- The Cartesian family's variants (issue 12; pitasc: lin, relative, partial, velocity):
       each a clone of a skill of cartesian.xml or force.xml adding only what it needs. -->

  <!-- lin_motion on some axes only: the others are left to the solver (free). -->
  <clone id="partial_lin" prototype="lin_motion">
    <meta>
      <member id="description">lin_motion of only `axes` (default z) of the tool relative to `target` to `offsets` (one per axis); the other coordinates are free: the robot moves them only as little as it must</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved (x, y, z, roll, pitch, yaw of the target frame)</member></meta>
      <data>z</data>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta><member id="description">Where the tool goes on `axes`, relative to `target` (m, rad; one per axis)</member></meta>
      <data>0.1</data>
    </type>
  </clone>

  <!-- relative_lin on some axes only. -->
  <clone id="relative_partial_lin" prototype="relative_lin">
    <meta>
      <member id="description">relative_lin of only `axes` (default z, of the tool's start pose) by `offsets`; the other coordinates are free</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame that is moved (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved, in the axes of the tool's start pose</member></meta>
      <data>z</data>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta><member id="description">How far the tool moves on `axes` (m, rad; one per axis)</member></meta>
      <data>-0.02</data>
    </type>
  </clone>

  <!-- velocity_feedforward with an end: a duration. -->
  <clone id="cartesian_velocity" prototype="velocity_feedforward">
    <meta>
      <member id="description">Moves the tool with the constant velocity `velocity` (m/s, rad/s; one for all of `axes` or one per axis) along `axes` of the target frame for `duration` seconds; the other coordinates are free</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved (x, y, z, roll, pitch, yaw of the target frame)</member></meta>
      <data>z</data>
    </type>
    <type id="velocity" prototype="float_csv">
      <meta><member id="description">Velocity along `axes` (m/s, rad/s)</member></meta>
      <data>0.02</data>
    </type>
    <type id="duration" prototype="float">
      <meta>
        <member id="description">Seconds the motion lasts</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>1.0</data>
    </type>
    <member id="monitors">
      <clone id="elapsed" prototype="duration_monitor">
        <member id="duration" reference_id="duration"/>
      </clone>
    </member>
  </clone>
</library>
