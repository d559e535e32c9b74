<library>
  <!-- W003: the statechart's ends are outcomes, but `again`'s succeeded has no transition -->
  <clone id="forgets_a_transition" prototype="statechart_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="monitors">
          <clone id="late" prototype="duration_monitor">
            <member id="duration">5.0</member>
            <member id="event">late</member>
          </clone>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">again</member>
          </clone>
          <clone prototype="transition">
            <member id="event">late</member>
            <member id="outcome">too_late</member>
          </clone>
        </member>
      </clone>
      <clone id="again" prototype="idle_duration">
        <member id="duration">0.1</member>
        <!-- late is handled for wait, not here; a failure nothing in the statechart names
             (stuck) passes on as its event: no warning -->
        <member id="monitors">
          <clone id="stuck" prototype="duration_monitor">
            <member id="duration">5.0</member>
            <member id="event">stuck</member>
          </clone>
          <clone id="late" prototype="duration_monitor">
            <member id="duration">6.0</member>
            <member id="event">late</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <!-- no warning: a statechart without outcomes ends with its last state's succeeded -->
  <clone id="plain_chart" prototype="statechart_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">again</member>
          </clone>
        </member>
      </clone>
      <clone id="again" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
    </member>
  </clone>
</library>
