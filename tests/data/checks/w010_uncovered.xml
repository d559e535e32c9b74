<library>
  <!-- orientation has no controller: axes left to all six coordinates -->
  <clone id="all_six" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="monitors">
      <clone prototype="control_error_monitor">
        <member id="coordinates" reference_id="axes"/>
        <member id="errors">0.001</member>
      </clone>
    </member>
    <member id="tasks">
      <clone id="tracking_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="offsets"/>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="coordinates">x, y, z</member>
            <member id="controller">
              <clone prototype="position_controller"/>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
  <!-- near miss: the same task on z only is covered -->
  <clone id="z_only" prototype="cartesian_tracking">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="monitors">
      <clone prototype="control_error_monitor">
        <member id="coordinates" reference_id="axes"/>
        <member id="errors">0.001</member>
      </clone>
    </member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
    <member id="tasks">
      <clone id="tracking_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="offsets"/>
        <member id="controller_assignments">
          <clone prototype="controller_assignment">
            <member id="coordinates">x, y, z</member>
            <member id="controller">
              <clone prototype="position_controller"/>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
