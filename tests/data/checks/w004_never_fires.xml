<library>
  <!-- W004: `wait` ends with succeeded, never with the misspelt "succeded" -->
  <clone id="misspelt_event" prototype="statechart_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration">
        <member id="duration">0.1</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeded</member>
            <member id="target">then</member>
          </clone>
        </member>
      </clone>
      <clone id="then" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
    </member>
  </clone>
</library>
