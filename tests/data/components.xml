<library>
  <!-- Skills exercising each monitor and script on the simulated robot. -->
  <clone id="down_until_low" prototype="concurrency_skill">
    <member id="skills">
      <clone id="move" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="axes">z</member>
        <member id="offsets">0.02</member>
      </clone>
      <clone id="watch" prototype="cartesian">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
        <member id="monitors">
          <clone id="low" prototype="threshold_monitor">
            <member id="coordinate">z</member>
            <member id="comparison">less</member>
            <member id="threshold">0.08</member>
            <member id="event">low_enough</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="near_part" prototype="concurrency_skill">
    <member id="skills">
      <clone id="move" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_1</member>
      </clone>
      <clone id="watch" prototype="idle">
        <member id="monitors">
          <clone id="close" prototype="distance_monitor">
            <member id="frame">grip_point</member>
            <member id="reference">component_1</member>
            <member id="distance">0.05</member>
            <member id="event">near</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="into_box" prototype="concurrency_skill">
    <member id="skills">
      <clone id="move" prototype="lin_motion">
        <member id="tool">grip_point</member>
        <member id="target">component_2</member>
      </clone>
      <clone id="watch" prototype="idle">
        <member id="monitors">
          <clone id="arrived" prototype="frame_in_box_monitor">
            <member id="frame">grip_point</member>
            <member id="reference">component_2</member>
            <member id="lower">-0.02, -0.02, 0.0</member>
            <member id="upper">0.02, 0.02, 0.03</member>
            <member id="event">in_box</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="close_then_open" prototype="sequence_skill">
    <member id="skills">
      <clone id="close" prototype="close_gripper"/>
      <clone id="open" prototype="open_gripper"/>
    </member>
  </clone>

  <clone id="push_and_feel" prototype="concurrency_skill">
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

  <clone id="wait_then_tare" prototype="sequence_skill">
    <member id="skills">
      <clone id="wait" prototype="idle_duration">
        <member id="duration">0.1</member>
      </clone>
      <clone id="tare" prototype="tare"/>
    </member>
  </clone>

  <clone id="bad_threshold" prototype="cartesian">
    <member id="tool">grip_point</member>
    <member id="target">component_1</member>
    <member id="monitors">
      <clone id="what" prototype="threshold_monitor">
        <member id="coordinate">q</member>
        <member id="threshold">1</member>
      </clone>
    </member>
  </clone>
</library>
