<library>
  <!-- screwdriving (scene screwdriving; DESIGN section 9; paper, Fig. 7): a statechart
       whose states drive one screw each with the held screwdriver, then put the
       screwdriver back in its fixture. Runnable as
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

  <!-- Put the held screwdriver back: bit tip above the fixture, down into it, release,
       hand up. -->
  <clone id="place_screwdriver" prototype="sequence_skill">
    <meta>
      <member id="description">Stores the held screwdriver: bit tip from `above` into `fixture`, gripper open, hand retracted by `retreat`</member>
    </meta>
    <clone id="tool" prototype="frame">grip_point</clone>
    <clone id="fixture" prototype="frame">screwdriver_fixture</clone>
    <clone id="above" prototype="float_csv">0, 0, 0.1, 0, 0, 0</clone>
    <clone id="retreat" prototype="float_csv">0, 0, 0.1, 0, 0, 0</clone>

    <member id="skills">
      <clone id="into_fixture" prototype="approach">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="fixture"/>
        <member id="offsets" reference_id="above"/>
      </clone>
      <clone id="release" prototype="open_gripper"/>
      <clone id="retreat_hand" prototype="relative_lin">
        <member id="tool" reference_id="tool"/>
        <member id="offsets" reference_id="retreat"/>
      </clone>
    </member>
  </clone>

  <!-- The statechart (Fig. 7). The screwdriver starts held, so the initial state is the
       first screw; screws may follow one another, and the screwdriver goes back to the
       fixture last. `screws` documents the screws driven, in order: the statechart's
       states and transitions realise it (a statechart cannot iterate over a list), so
       to drive other screws, edit the states' `screw` or the transitions. -->
  <clone id="screwdriving" prototype="statechart_skill">
    <meta>
      <member id="description">Drives the screws `screws` in order with the held screwdriver (one state each), then places the screwdriver back in its fixture; ends with succeeded, or with screw_timeout if a screw does not tighten</member>
    </meta>
    <type id="screws" prototype="string_csv">
      <meta>
        <member id="description">The screw frames driven, in order (default all three). Informative: realised by the states screw_1..screw_3 and their transitions</member>
      </meta>
      <data>screw_1, screw_2, screw_3</data>
    </type>
    <member id="initial">screw_1</member>

    <member id="skills">
      <clone id="screw_1" prototype="drive_screw">
        <member id="screw">screw_1</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">screw_2</member>
          </clone>
        </member>
      </clone>
      <clone id="screw_2" prototype="drive_screw">
        <member id="screw">screw_2</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">screw_3</member>
          </clone>
        </member>
      </clone>
      <clone id="screw_3" prototype="drive_screw">
        <member id="screw">screw_3</member>
        <member id="transitions">
          <clone prototype="transition">
            <member id="event">succeeded</member>
            <member id="target">place_back</member>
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
