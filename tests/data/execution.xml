<library>
  <!-- Small applications for the execution tests (loaded on the whole library). -->
  <clone id="hold_grip" prototype="hold_pose">
    <member id="tool">grip_point</member>
  </clone>

  <clone id="up_5cm" prototype="relative_lin">
    <member id="tool">grip_point</member>
    <member id="offsets">0, 0, 0.05, 0, 0, 0</member>
  </clone>

  <clone id="half_second" prototype="idle_duration">
    <member id="duration">0.5</member>
  </clone>

  <clone id="wait_ready" prototype="wait_for_input">
    <member id="input">part_ready</member>
  </clone>

  <clone id="lamp_on" prototype="set_output">
    <member id="output">lamp</member>
  </clone>

  <!-- a monitor raising an event nobody handles ends the whole application -->
  <clone id="oops_app" prototype="sequence_skill">
    <member id="skills">
      <clone id="first" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
      <clone id="trouble" prototype="idle">
        <member id="monitors">
          <clone id="alarm" prototype="duration_monitor">
            <member id="duration">0.05</member>
            <member id="event">oops</member>
          </clone>
        </member>
      </clone>
      <clone id="never" prototype="idle_duration"/>
    </member>
  </clone>

  <clone id="chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="a" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">b</member>
          </clone>
        </member>
      </clone>
      <clone id="b" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
    </member>
    <member id="transitions">
      <clone prototype="transition">
        <member id="source">b</member>
        <member id="event">succeeded</member>
        <member id="outcome">done</member>
      </clone>
    </member>
  </clone>

  <clone id="side_by_side" prototype="concurrency_skill">
    <member id="skills">
      <clone id="slow" prototype="idle_duration">
        <member id="duration">0.3</member>
      </clone>
      <clone id="fast" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors">
          <member id="timer">
            <member id="event">fast_done</member>
          </member>
        </member>
      </clone>
    </member>
  </clone>
</library>
