<library>
  <!-- Bounds (issue 12; pitasc's bound variants): coordinates kept inside [lower, upper] as
       inequality constraints (core task.xml's bound_task) at the skill's priority level.
       In a concurrency_skill a bound listed before a motion ranks above it: the motion moves
       freely inside the interval and is stopped at its edge. Strict priorities need the
       hierarchical method (the default); the sequential and weighted ones refuse a bound. -->

  <!-- The base: a bound on `axes` of the tool relative to `target`. -->
  <clone id="cartesian_bound" prototype="cartesian">
    <meta>
      <member id="description">Keeps `axes` of the tool relative to `target` within [`lower`, `upper`] (one value per axis or one for all) while other skills of a concurrency move; inside the interval it changes nothing. No stop condition of its own</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The bounded coordinates (x, y, z, roll, pitch, yaw of the target frame)</member></meta>
      <data>z</data>
    </type>
    <type id="lower" prototype="float_csv">
      <meta><member id="description">Lower ends on `axes` (m, rad; -inf: none)</member></meta>
      <data>-inf</data>
    </type>
    <type id="upper" prototype="float_csv">
      <meta><member id="description">Upper ends on `axes` (m, rad; inf: none)</member></meta>
      <data>inf</data>
    </type>
    <type id="gain" prototype="float">
      <meta>
        <member id="description">Damper gain (1/s): a coordinate nears a bound at most at gain × its distance, so it brakes at up to gain × its speed: a gain the robot's acceleration limits cannot follow lets a fast approach overshoot</member>
        <member id="restrictions"><member id="min">0</member></member>
        <member id="visibility">expert</member>
      </meta>
      <data>5.0</data>
    </type>

    <member id="tasks">
      <clone id="bound" prototype="bound_task">
        <member id="coordinates" reference_id="axes"/>
        <member id="lower" reference_id="lower"/>
        <member id="upper" reference_id="upper"/>
        <member id="gain" reference_id="gain"/>
      </clone>
    </member>
  </clone>

  <!-- The tool above a height (over the robot's base by default), whatever else moves. -->
  <clone id="keep_above" prototype="cartesian_bound">
    <meta>
      <member id="description">Keeps the tool's z relative to `target` (default the robot's base) at or above `height` while other skills of a concurrency move (listed after it); no stop condition of its own</member>
    </meta>
    <member id="target" reference_id="robot.base_link"/>
    <type id="height" prototype="float_csv">
      <meta><member id="description">The lowest z of the tool in `target` (m)</member></meta>
      <data>0.1</data>
    </type>
    <member id="axes">z</member>
    <member id="lower" reference_id="height"/>
  </clone>

  <!-- lin_motion under a bound: the motion stops at the bound's edge. -->
  <clone id="bounded_lin" prototype="concurrency_skill">
    <meta>
      <member id="description">lin_motion of `tool` to `offsets` on `axes` relative to `target`, with `bound_axes` of the tool (same target) kept within [`lower`, `upper`] above it in priority: a target outside the interval is approached only up to its edge (the motion then does not end by itself). Succeeded when the motion is</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame that is moved (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">The frame the tool moves and is bounded relative to</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved (undefined: all six)</member></meta>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta><member id="description">Where the tool goes on `axes` relative to `target` (m, rad)</member></meta>
    </type>
    <type id="bound_axes" prototype="string_csv">
      <meta><member id="description">The bounded coordinates</member></meta>
      <data>z</data>
    </type>
    <type id="lower" prototype="float_csv">
      <meta><member id="description">Lower ends on `bound_axes` (m, rad; -inf: none)</member></meta>
      <data>-inf</data>
    </type>
    <type id="upper" prototype="float_csv">
      <meta><member id="description">Upper ends on `bound_axes` (m, rad; inf: none)</member></meta>
      <data>inf</data>
    </type>

    <member id="skills">
      <clone id="bound" prototype="cartesian_bound">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="bound_axes"/>
        <member id="lower" reference_id="lower"/>
        <member id="upper" reference_id="upper"/>
      </clone>
      <clone id="motion" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes" reference_id="axes"/>
        <member id="offsets" reference_id="offsets"/>
      </clone>
    </member>
  </clone>
</library>
