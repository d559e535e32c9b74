<library>
  <!-- Monitors and scripts (paper, sections III and IV.A). -->
  <type id="monitor" prototype="dictionary">
    <meta>
      <member id="description">A stop condition: watches the running skill each cycle and raises `event` when its condition holds</member>
    </meta>
    <data>
      <type id="event" prototype="string">
        <meta><member id="description">Name of the event (undefined: succeeded)</member></meta>
      </type>
    </data>
  </type>

  <type id="script" prototype="dictionary">
    <meta>
      <member id="description">A supporting function, started when its skill starts and stopped when it stops</member>
    </meta>
  </type>

  <type id="temp_frame_script" prototype="script">
    <meta>
      <member id="description">At start, copies frame `source` as the new frame `frame`, fixed to `parent`; at stop, removes it</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.temp_frame</member>
          <member id="class">TempFrameScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <clone id="frame" prototype="frame"/>
      <clone id="source" prototype="frame"/>
      <clone id="parent" prototype="frame"/>
    </data>
  </type>
</library>
