<library>
  <!-- W005: a second task of the same skill on z, which the first already constrains -->
  <clone id="z_twice" prototype="lin_motion">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="axes">z</member>
    <member id="offsets">0.1</member>
    <member id="tasks">
      <clone id="lower_z" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">0.05</member>
        <member id="controller_assignments">
          <clone id="position" prototype="controller_assignment">
            <member id="controller"><clone prototype="position_controller"/></member>
          </clone>
        </member>
      </clone>
      <!-- no warning: a bound on z, inequality rows beside the task's -->
      <clone id="floor" prototype="bound_task">
        <member id="coordinates">z</member>
        <member id="lower">0.02</member>
      </clone>
    </member>
  </clone>
</library>
