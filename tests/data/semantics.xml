<library>
  <!-- Skills pinning the coordination rules of workbench.coordination (loaded on the whole
       library). Durations are multiples of 0.1 s so that events of different skills fall in
       the same cycle at 250 Hz. -->

  <!-- a finishes and ends the concurrency; b's b_done of the same cycle is stale -->
  <clone id="stale_after_stop" prototype="sequence_skill">
    <member id="skills">
      <clone id="both" prototype="concurrency_skill">
        <member id="skills">
          <clone id="a" prototype="idle_duration">
            <member id="duration">0.1</member>
          </clone>
          <clone id="b" prototype="idle_duration">
            <member id="duration">0.1</member>
            <member id="monitors"><member id="timer"><member id="event">b_done</member></member>
            </member>
          </clone>
        </member>
      </clone>
      <clone id="next" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
    </member>
  </clone>

  <!-- a's succeeded re-enters the state `pair` in the cycle b raises b_done: b was
       restarted, so its b_done belongs to the run before and is dropped -->
  <clone id="stale_after_restart" prototype="statechart_skill">
    <member id="monitors">
      <clone id="enough" prototype="duration_monitor">
        <member id="duration">0.25</member>
        <member id="event">enough</member>
      </clone>
    </member>
    <member id="skills">
      <clone id="pair" prototype="concurrency_skill">
        <member id="skills">
          <clone id="a" prototype="idle_duration">
            <member id="duration">0.1</member>
          </clone>
          <clone id="b" prototype="idle_duration">
            <member id="duration">0.1</member>
            <member id="monitors"><member id="timer"><member id="event">b_done</member></member>
            </member>
          </clone>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">pair</member>
          </clone>
          <clone prototype="transition">
            <member id="event">b_done</member>
            <member id="outcome">b_out</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- the sequence's own alarm and its sub-skill's succeeded fall in the same cycle -->
  <clone id="parent_and_child" prototype="sequence_skill">
    <member id="monitors">
      <clone id="alarm" prototype="duration_monitor">
        <member id="duration">0.1</member>
        <member id="event">alarm</member>
      </clone>
    </member>
    <member id="skills">
      <clone id="only" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
    </member>
  </clone>

  <!-- depth-first: deep (inside `nest`) comes before its parent's next sibling `flat` -->
  <clone id="deep_then_flat" prototype="concurrency_skill">
    <member id="skills">
      <clone id="nest" prototype="sequence_skill">
        <member id="skills">
          <clone id="deep" prototype="idle_duration">
            <member id="duration">0.1</member>
            <member id="monitors"><member id="timer"><member id="event">deep_done</member></member>
            </member>
          </clone>
        </member>
      </clone>
      <clone id="flat" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors"><member id="timer"><member id="event">flat_done</member></member>
        </member>
      </clone>
    </member>
  </clone>

  <!-- two sequences step on in the same cycle; the second one's step is not the first
       event of that cycle -->
  <clone id="two_steps" prototype="concurrency_skill">
    <member id="skills">
      <clone id="left" prototype="sequence_skill">
        <member id="skills">
          <clone id="l1" prototype="idle_duration"><member id="duration">0.1</member></clone>
          <clone id="l2" prototype="idle_duration"><member id="duration">0.3</member></clone>
        </member>
      </clone>
      <clone id="right" prototype="sequence_skill">
        <member id="skills">
          <clone id="r1" prototype="idle_duration"><member id="duration">0.1</member></clone>
          <clone id="r2" prototype="idle_duration">
            <member id="duration">0.1</member>
            <member id="monitors"><member id="timer"><member id="event">right_done</member></member>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- state `a` handles its own succeeded (to b); the statechart's transition for the same
       source and event (to c) is shadowed. a's `tick` is handled only by the statechart. -->
  <clone id="own_first" prototype="statechart_skill">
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
      <clone id="b" prototype="idle_duration"><member id="duration">0.1</member></clone>
      <clone id="c" prototype="idle_duration"><member id="duration">0.1</member></clone>
    </member>
    <member id="transitions">
      <clone prototype="transition">
        <member id="source">a</member>
        <member id="event">succeeded</member>
        <member id="target">c</member>
      </clone>
      <clone prototype="transition">
        <member id="source">b</member>
        <member id="event">succeeded</member>
        <member id="outcome">via_b</member>
      </clone>
      <clone prototype="transition">
        <member id="source">c</member>
        <member id="event">succeeded</member>
        <member id="outcome">via_c</member>
      </clone>
    </member>
  </clone>

  <!-- `a` raises `tick`; its own transition is for `tock` (never raised), the statechart's
       for `tick`: a state's own transitions do not hide the statechart's for other events -->
  <clone id="chart_level_for_other_events" prototype="statechart_skill">
    <member id="skills">
      <clone id="a" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors"><member id="timer"><member id="event">tick</member></member>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">tock</member>
            <member id="target">b</member>
          </clone>
        </member>
      </clone>
      <clone id="b" prototype="idle_duration"><member id="duration">0.1</member></clone>
      <clone id="c" prototype="idle_duration"><member id="duration">0.1</member></clone>
    </member>
    <member id="transitions">
      <clone prototype="transition">
        <member id="source">a</member>
        <member id="event">tick</member>
        <member id="target">c</member>
      </clone>
      <clone prototype="transition">
        <member id="source">b</member>
        <member id="event">succeeded</member>
        <member id="outcome">via_b</member>
      </clone>
      <clone prototype="transition">
        <member id="source">c</member>
        <member id="event">succeeded</member>
        <member id="outcome">via_c</member>
      </clone>
    </member>
  </clone>

  <!-- a succeeds, b rings, c succeeds: a breakpoint on `ring` pauses once, at 0.2 s -->
  <clone id="ring_chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="a" prototype="idle_duration"><member id="duration">0.1</member></clone>
      <clone id="b" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors"><member id="timer"><member id="event">ring</member></member>
        </member>
      </clone>
      <clone id="c" prototype="idle_duration"><member id="duration">0.1</member></clone>
    </member>
    <member id="transitions">
      <clone prototype="transition">
        <member id="source">a</member><member id="event">succeeded</member>
        <member id="target">b</member>
      </clone>
      <clone prototype="transition">
        <member id="source">b</member><member id="event">ring</member>
        <member id="target">c</member>
      </clone>
      <clone prototype="transition">
        <member id="source">c</member><member id="event">succeeded</member>
        <member id="outcome">done</member>
      </clone>
    </member>
  </clone>

  <!-- A concurrency with a task of its own: z of the tool 3 cm above where it started.
       Its sub-skill wants the same coordinate 3 cm below; the parent's task has the higher
       priority. Ends after 1 s (the error has decayed to e^-5 of 3 cm). -->
  <type id="tracking_concurrency" prototype="cartesian_tracking">
    <meta>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.coordination.concurrency</member>
          <member id="class">ConcurrencySkill</member>
        </clone>
      </member>
    </meta>
  </type>

  <clone id="tug_of_war" prototype="tracking_concurrency">
    <member id="tool">grip_point</member>
    <member id="target">tug_start</member>
    <member id="axes">z</member>
    <member id="offsets">0.03</member>
    <member id="scripts">
      <clone prototype="temp_frame_script">
        <member id="frame">tug_start</member>
        <member id="source">grip_point</member>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>
    <member id="monitors">
      <clone id="time_up" prototype="duration_monitor">
        <member id="duration">1.0</member>
      </clone>
    </member>
    <member id="skills">
      <clone id="down" prototype="cartesian_tracking">
        <member id="tool">grip_point</member>
        <member id="target">tug_start</member>
        <member id="axes">z</member>
        <member id="offsets">-0.03</member>
      </clone>
    </member>
  </clone>

  <!-- holds still and feels: `pushed` after 3 cycles in a row above 10 N -->
  <clone id="feel_pushes" prototype="concurrency_skill">
    <member id="skills">
      <clone id="hold" prototype="hold_pose">
        <member id="tool">grip_point</member>
      </clone>
      <clone id="feel" prototype="cartesian">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="monitors">
          <clone id="pushed" prototype="threshold_monitor">
            <member id="coordinate">force</member>
            <member id="comparison">greater</member>
            <member id="threshold">10</member>
            <member id="samples">3</member>
            <member id="event">pushed</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
