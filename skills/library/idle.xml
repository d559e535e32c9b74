<library>
  <!-- Skills without a task (paper, Fig. 4). -->
  <clone id="idle" prototype="skill">
    <meta>
      <member id="description">A skill with nothing to move: the base of waiting, IO and script skills</member>
    </meta>
  </clone>

  <clone id="idle_duration" prototype="idle">
    <meta>
      <member id="description">Waits `duration` seconds, the robot held by the skills beside it (or still)</member>
    </meta>
    <type id="duration" prototype="float">
      <meta>
        <member id="description">Seconds to idle</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>1.0</data>
    </type>
    <member id="monitors">
      <clone id="timer" prototype="duration_monitor">
        <member id="duration" reference_id="duration"/>
      </clone>
    </member>
  </clone>

  <type id="set_output_script" prototype="script">
    <meta>
      <member id="description">At start, writes `value` to the robot's digital output `output`</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.set_output</member>
          <member id="class">SetOutputScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="output" prototype="string"/>
      <clone id="value" prototype="bool">true</clone>
    </data>
  </type>

  <clone id="set_output" prototype="idle">
    <meta>
      <member id="description">Sets the digital output `output` to `value`, then succeeds</member>
    </meta>
    <clone id="output" prototype="string"/>
    <clone id="value" prototype="bool">true</clone>
    <member id="scripts">
      <clone id="writer" prototype="set_output_script">
        <member id="output" reference_id="output"/>
        <member id="value" reference_id="value"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="done" prototype="duration_monitor">
        <member id="duration">0</member>
      </clone>
    </member>
  </clone>

  <clone id="wait_for_input" prototype="idle">
    <meta>
      <member id="description">Waits until the digital input `input` reads `value`</member>
    </meta>
    <clone id="input" prototype="string"/>
    <clone id="value" prototype="bool">true</clone>
    <member id="monitors">
      <clone id="watch" prototype="digital_input_monitor">
        <member id="input" reference_id="input"/>
        <member id="value" reference_id="value"/>
      </clone>
    </member>
  </clone>
</library>
