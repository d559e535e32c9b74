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
        <member id="transitions">
          <!-- W004: `then` is never reached -->
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="outcome">done</member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="transitions">
      <!-- W004: wait's own transition on "succeded" is taken first -->
      <clone prototype="transition">
        <member id="source">wait</member>
        <member id="event">succeded</member>
        <member id="target">wait</member>
      </clone>
      <!-- no warning: wait's own succeeded leads out -->
      <clone prototype="transition">
        <member id="source">wait</member>
        <member id="event">succeeded</member>
        <member id="outcome">succeeded</member>
      </clone>
    </member>
  </clone>
</library>
