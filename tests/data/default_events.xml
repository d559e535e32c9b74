<library>
  <!-- A user's own monitor types on the workbench's classes, leaving `event` undefined:
       they raise their class's default, a threshold monitor threshold_reached, a frame
       list monitor next and done. Every transition here fires; nothing is unhandled. -->
  <type id="my_force_watch" prototype="monitor">
    <meta>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.threshold</member>
          <member id="class">ThresholdMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="coordinate" prototype="string">fz</clone>
      <clone id="threshold" prototype="float">5</clone>
    </data>
  </type>
  <type id="my_list_watch" prototype="monitor">
    <meta>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.monitors.frame_list</member>
          <member id="class">FrameListMonitor</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="string">slot</clone>
    </data>
  </type>

  <clone id="defaults_taken" prototype="statechart_skill">
    <member id="skills">
      <clone id="press" prototype="idle">
        <member id="monitors">
          <clone id="pressed" prototype="my_force_watch"/>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">threshold_reached</member>
            <member id="target">choose</member>
          </clone>
        </member>
      </clone>
      <clone id="choose" prototype="idle">
        <member id="monitors">
          <clone id="choice" prototype="my_list_watch"/>
        </member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">next</member>
            <member id="target">press</member>
          </clone>
          <clone prototype="transition">
            <member id="event">done</member>
            <member id="outcome">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
