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
      <!-- W005: a bound below the task on z: sacrificed to it, so it never bounds z
           (the skill's monitor reads the task's error) -->
      <clone id="floor" prototype="bound_task">
        <member id="coordinates">z</member>
        <member id="lower">0.02</member>
      </clone>
    </member>
  </clone>
  <!-- no warning: a bound first, then the task moving within it -->
  <clone id="bounded_rise" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="tasks">
      <clone id="ceiling" prototype="bound_task">
        <member id="coordinates">z</member>
        <member id="upper">0.2</member>
      </clone>
      <clone id="rise" prototype="task">
        <member id="coordinates">z</member>
        <member id="desired">0.3</member>
        <member id="controller_assignments">
          <clone id="position" prototype="controller_assignment">
            <member id="controller"><clone prototype="position_controller"/></member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="monitors">
      <clone id="enough" prototype="duration_monitor">
        <member id="duration">1.0</member>
      </clone>
    </member>
  </clone>
</library>
