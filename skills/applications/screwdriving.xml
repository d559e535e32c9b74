<library>
  <!-- screwdriving (scene screwdriving; DESIGN section 9; paper, Fig. 7): the screwdriver
       stands in its fixture. The statechart picks it (screwdriver_grip), then chooses
       between the next screw of `screws` and putting the screwdriver back: each screw is
       driven (approach, screwdriver on, wait until tight or screw_timeout, off, retract),
       and once `screws` is done the screwdriver goes back into its fixture. No transition
       leads to the pick: the screwdriver cannot be picked twice. Runnable as
       workbench run skills/applications/screwdriving.xml, scene screwdriving. -->

  <!-- One screw: bit tip above the screw, onto it, screwdriver on, wait until tight
       (screw_timeout after `tighten_timeout` s), screwdriver off, retract. -->
  <clone id="drive_screw" prototype="sequence_skill">
    <meta>
      <member id="description">Drives the screw at frame `screw` with the held screwdriver (tool `tool` at its bit tip): approach from `above`, output `output` on, wait for input `input`, output off, retract; screw_timeout if the screw is not tight within `tighten_timeout` s</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="screw" prototype="frame"/>
    <clone id="above" prototype="float_csv">0, 0, 0.05, 0, 0, 0</clone>
    <clone id="output" prototype="string">screwdriver_on</clone>
    <clone id="input" prototype="string">screw_tight</clone>
    <clone id="tighten_timeout" prototype="float">3.0</clone>

    <member id="skills">
      <clone id="approach_screw" prototype="approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="screw"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="screwdriver_on" prototype="set_output">
        <member id="output" reference_id="output"/>
        <member id="value">true</member>
      </clone>
      <clone id="wait_tight" prototype="wait_for_input">
        <member id="input" reference_id="input"/>
        <member id="value">true</member>
        <member id="monitors">
          <clone id="timeout" prototype="duration_monitor">
            <member id="duration" reference_id="tighten_timeout"/>
            <member id="event">screw_timeout</member>
          </clone>
        </member>
      </clone>
      <clone id="screwdriver_off" prototype="set_output">
        <member id="output" reference_id="output"/>
        <member id="value">false</member>
      </clone>
      <clone id="retract" prototype="lin_motion">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="screw"/>
        <member id="offsets" reference_id="above"/>
      </clone>
    </member>
  </clone>

  <!-- Take the screwdriver out of its fixture: grip_point is the bit tip of the held
       screwdriver, 100 mm below where the fingers close on the handle. -->
  <clone id="pick_screwdriver" prototype="pick">
    <meta>
      <member id="description">Takes the screwdriver from its fixture: the fingers close on the handle at `target` (grip_point, the bit tip once held, at `at` from it), then the hand lifts the shaft out by `lift`; grasp_failed when there is nothing to hold</member>
    </meta>
    <member id="tool">grip_point</member>
    <member id="target">screwdriver_grip</member>
    <member id="above">0, 0, 0.02, 0, 0, 0</member>
    <member id="at">0, 0, -0.1, 0, 0, 0</member>
    <member id="lift">0, 0, 0.1, 0, 0, 0</member>
  </clone>

  <!-- Put the held screwdriver back: bit tip from above into the fixture, release, hand up. -->
  <clone id="place_screwdriver" prototype="place">
    <meta>
      <member id="description">Stores the held screwdriver: bit tip from `above` into `target` (the fixture), gripper open, hand retracted by `retreat`</member>
    </meta>
    <member id="tool">grip_point</member>
    <member id="target">screwdriver_fixture</member>
  </clone>

  <!-- The statechart (Fig. 7): pick; then, each time, the choice between the next screw
       of `screws` (the frame current_screw stands for it) and putting the screwdriver
       back. -->
  <clone id="screwdriving" prototype="statechart_skill">
    <meta>
      <member id="description">Picks the screwdriver from its fixture, drives the screws `screws` in that order (each: approach, screwdriver on, wait until tight, off, retract), then puts the screwdriver back; ends with succeeded, grasp_failed if there is no screwdriver to pick, or screw_timeout if a screw does not tighten</member>
    </meta>
    <type id="screws" prototype="string_csv">
      <meta>
        <member id="description">The screw frames to drive, in that order (default all three)</member>
      </meta>
      <data>screw_1, screw_2, screw_3</data>
    </type>
    <member id="initial">pick</member>
    <member id="scripts">
      <clone id="screw_list" prototype="frame_list_script">
        <member id="frames" reference_id="screws"/>
        <member id="frame">current_screw</member>
        <member id="parent" reference_id="robot.base_link"/>
      </clone>
    </member>

    <member id="skills">
      <clone id="pick" prototype="pick_screwdriver">
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">next_screw</member>
          </clone>
        </member>
      </clone>
      <!-- the choice: the next screw, or none left -->
      <clone id="next_screw" prototype="next_frame">
        <member id="frame">current_screw</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">next</member>
            <member id="target">drive</member>
          </clone>
          <clone prototype="transition">
            <member id="event">done</member>
            <member id="target">place_back</member>
          </clone>
        </member>
      </clone>
      <clone id="drive" prototype="drive_screw">
        <member id="screw">current_screw</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">next_screw</member>
          </clone>
        </member>
      </clone>
      <clone id="place_back" prototype="place_screwdriver">
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="outcome">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>
</library>
