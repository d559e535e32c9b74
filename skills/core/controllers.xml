<library>
  <!-- Controllers besides position_controller (task.xml); workbench.control.controllers. -->
  <type id="velocity_feedforward_controller" prototype="controller">
    <meta>
      <member id="description">Velocity feed-forward: the desired velocity of each coordinate is `velocity`, whatever the error</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.controllers.velocity</member>
          <member id="class">VelocityFeedforwardController</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="velocity" prototype="float_csv">
        <meta>
          <member id="description">Desired coordinate velocity (m/s or rad/s): one for all coordinates, or one per coordinate</member>
        </meta>
        <data>0.0</data>
      </type>
    </data>
  </type>

  <type id="force_controller" prototype="controller">
    <meta>
      <member id="description">Admittance force control: desired velocity = gain × (desired − measured force), zero inside the deadband, bounded by max_velocity. The desired value is a force (N) or torque (Nm) at the feature frame, in the sensor's sign (a tool pressing down reads a downward force)</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.control.controllers.force</member>
          <member id="class">ForceController</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="gain" prototype="float">
        <meta>
          <member id="description">Admittance gain (m/s per N, rad/s per Nm)</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>0.002</data>
      </type>
      <type id="deadband" prototype="float">
        <meta>
          <member id="description">Force errors smaller than this count as zero (N or Nm)</member>
          <member id="restrictions"><member id="min">0</member></member>
          <member id="visibility">expert</member>
        </meta>
        <data>0.0</data>
      </type>
      <type id="max_velocity" prototype="float">
        <meta>
          <member id="description">Bound on the commanded coordinate velocity (m/s or rad/s)</member>
          <member id="restrictions"><member id="min">0</member></member>
          <member id="visibility">expert</member>
        </meta>
        <data>0.05</data>
      </type>
    </data>
  </type>
</library>
