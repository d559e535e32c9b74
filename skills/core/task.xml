<library>
  <!-- Task description (iTaSC): constraints on coordinates, with controllers. -->
  <type id="task" prototype="dictionary">
    <meta>
      <member id="description">Constrains `coordinates` of the skill's kinematic loop to `desired` values, with a controller per coordinate group</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.task</member>
          <member id="class">Task</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="coordinates" prototype="string_csv">
        <meta><member id="description">The constrained coordinates (undefined: all coordinates of the feature chain)</member></meta>
      </type>
      <type id="desired" prototype="float_csv">
        <meta><member id="description">Desired values, one per coordinate (undefined: zeros)</member></meta>
      </type>
      <type id="controller_assignments" prototype="list">
        <meta><member id="description">Which controller drives which of the coordinates</member></meta>
      </type>
    </data>
  </type>

  <!-- Bounds (issue 12): inequality constraints at the task's priority level. -->
  <type id="bound_task" prototype="task">
    <meta>
      <member id="description">Keeps `coordinates` of the skill's kinematic loop within [`lower`, `upper`] as inequality constraints at its priority level (a velocity damper: nearing a bound, a coordinate slows down at `gain`); inside the interval it changes nothing, and a higher-priority task that pulls a coordinate out wins. No controllers: `desired` and `controller_assignments` are not read</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.bound_task</member>
          <member id="class">BoundTask</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="lower" prototype="float_csv">
        <meta><member id="description">Lower ends, one per coordinate or one for all (m, rad; undefined or -inf: no lower bound)</member></meta>
      </type>
      <type id="upper" prototype="float_csv">
        <meta><member id="description">Upper ends, one per coordinate or one for all (m, rad; undefined or inf: no upper bound)</member></meta>
      </type>
      <type id="gain" prototype="float">
        <meta>
          <member id="description">Damper gain (1/s): a coordinate nears a bound at most at gain × its distance, so it brakes at up to gain × its speed: a gain the robot's acceleration limits cannot follow lets a fast approach overshoot</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>5.0</data>
      </type>
      <type id="max_velocity" prototype="float">
        <meta>
          <member id="description">The fastest a coordinate outside its interval is sent back (m/s or rad/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
          <member id="visibility">expert</member>
        </meta>
        <data>0.25</data>
      </type>
    </data>
  </type>

  <type id="controller" prototype="dictionary">
    <meta>
      <member id="description">A controller: computes the desired coordinate velocities of its coordinates</member>
    </meta>
  </type>

  <type id="controller_assignment" prototype="dictionary">
    <meta>
      <member id="description">Assigns `controller` to the coordinates listed</member>
    </meta>
    <data>
      <clone id="coordinates" prototype="string_csv"/>
      <type id="controller" prototype="nested">
        <meta>
          <member id="description">The controller for these coordinates</member>
          <member id="type">controller</member>
        </meta>
      </type>
    </data>
  </type>

  <type id="position_controller" prototype="controller">
    <meta>
      <member id="description">Proportional position control: desired velocity = gain × error, bounded by max_velocity</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.controllers.position</member>
          <member id="class">PositionController</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="gain" prototype="float">
        <meta>
          <member id="description">Proportional gain (1/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>5.0</data>
      </type>
      <type id="max_velocity" prototype="float">
        <meta>
          <member id="description">Bound on the commanded coordinate velocity (m/s or rad/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
          <member id="visibility">expert</member>
        </meta>
        <data>0.25</data>
      </type>
    </data>
  </type>
</library>
