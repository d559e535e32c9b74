<library>
  <!-- The library's monitors (paper, Listing 1 and section IV). -->
  <type id="control_error_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event once the control errors of `coordinates` stay below `errors` for `samples` consecutive cycles</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.control_error</member>
          <member id="class">ControlErrorMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="coordinates" prototype="string_csv">
        <meta><member id="description">Coordinates watched (undefined: all of the skill's task coordinates)</member></meta>
      </type>
      <type id="errors" prototype="float_csv">
        <meta>
          <member id="description">Error thresholds: one per coordinate watched, or one per coordinate of the feature chain</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
      </type>
      <type id="samples" prototype="int">
        <meta>
          <member id="description">Consecutive cycles below the thresholds</member>
          <member id="restrictions"><member id="min">1</member></member>
        </meta>
        <data>10</data>
      </type>
      <member id="event">succeeded</member>
    </data>
  </type>

  <type id="duration_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event after the skill has run for `duration` seconds</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.duration</member>
          <member id="class">DurationMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="duration" prototype="float">
        <meta>
          <member id="description">Seconds</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>1.0</data>
      </type>
      <member id="event">succeeded</member>
    </data>
  </type>

  <type id="threshold_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event when a measured coordinate (position, or force/torque at the feature frame) compares to `threshold` for `samples` cycles</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.threshold</member>
          <member id="class">ThresholdMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="coordinate" prototype="string">
        <meta><member id="description">A feature coordinate (x, …) or a wrench component (fx, fy, fz, tx, ty, tz, or |f|)</member></meta>
      </type>
      <type id="comparison" prototype="string">
        <meta><member id="restrictions"><member id="enum">greater, less, abs_greater, abs_less</member></member></meta>
        <data>abs_greater</data>
      </type>
      <clone id="threshold" prototype="float"/>
      <type id="samples" prototype="int">
        <meta><member id="restrictions"><member id="min">1</member></member></meta>
        <data>1</data>
      </type>
      <member id="event">threshold_reached</member>
    </data>
  </type>

  <type id="digital_input_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event when digital input `input` reads `value`</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.digital_input</member>
          <member id="class">DigitalInputMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="input" prototype="string"/>
      <clone id="value" prototype="bool">true</clone>
      <member id="event">succeeded</member>
    </data>
  </type>
  <type id="distance_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event when the distance between frames `frame` and `reference` is less (or greater) than `distance`</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.distance</member>
          <member id="class">DistanceMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="frame"/>
      <clone id="reference" prototype="frame"/>
      <type id="distance" prototype="float">
        <meta>
          <member id="description">Metres</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>0.01</data>
      </type>
      <type id="comparison" prototype="string">
        <meta><member id="restrictions"><member id="enum">less, greater</member></member></meta>
        <data>less</data>
      </type>
      <member id="event">succeeded</member>
    </data>
  </type>

  <type id="frame_in_box_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event while frame `frame`'s origin, in `reference`, lies in the box [lower, upper] (or, inside false, once it leaves it)</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.frame_in_box</member>
          <member id="class">FrameInBoxMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="frame"/>
      <clone id="reference" prototype="frame"/>
      <clone id="lower" prototype="float_csv">-0.01, -0.01, -0.01</clone>
      <clone id="upper" prototype="float_csv">0.01, 0.01, 0.01</clone>
      <clone id="inside" prototype="bool">true</clone>
      <member id="event">succeeded</member>
    </data>
  </type>

  <type id="gripper_monitor" prototype="monitor">
    <meta>
      <member id="description">Raises its event once the gripper's fingers have stopped moving (or `missed_event` when they closed on nothing)</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.gripper</member>
          <member id="class">GripperMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="settle" prototype="float">0.05</clone>
      <type id="min_opening" prototype="float">
        <meta>
          <member id="description">If defined: fingers that stopped closer than this (m) found nothing to hold, and `missed_event` is raised instead</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
      </type>
      <clone id="missed_event" prototype="string">grasp_failed</clone>
      <member id="event">succeeded</member>
    </data>
  </type>
</library>
