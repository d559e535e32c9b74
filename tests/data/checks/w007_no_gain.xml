<library>
  <!-- W007: the position controller's gain set to zero: x, y, z never move -->
  <clone id="stuck" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="offsets">0, 0, 0.1, 0, 0, 0</member>
    <member id="tasks">
      <member id="tracking_task">
        <member id="controller_assignments">
          <member id="position"><member id="controller">
            <member id="gain">0</member>
          </member></member>
        </member>
      </member>
    </member>
  </clone>
</library>
