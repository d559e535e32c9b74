<library>
  <!-- Pushing, waiting for a person, logging (issue 12): clones of force.xml's, idle.xml's
       and assembly.xml's skills. Sign conventions as in force.xml. -->

  <type id="log_script" prototype="script">
    <meta>
      <member id="description">Every `period` s while its skill runs, records `values` (the skill's feature coordinates, fx … tz at its feature frame, force or torque): a line `time: skill: name=value …` in the run's log and, with `file`, a CSV row</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.components.scripts.log</member>
          <member id="class">LogScript</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="values" prototype="string_csv">
        <meta><member id="description">What is recorded: feature coordinates (x …), wrench components (fx … tz), force, torque</member></meta>
        <data>x, y, z, fx, fy, fz</data>
      </type>
      <type id="period" prototype="float">
        <meta>
          <member id="description">Seconds between records (0: every cycle)</member>
          <member id="restrictions"><member id="min">0</member></member>
        </meta>
        <data>0.1</data>
      </type>
      <type id="file" prototype="string">
        <meta><member id="description">A CSV file written while the skill runs (undefined: only the run's log)</member></meta>
      </type>
    </data>
  </type>

  <!-- A force along z of the target moves the tool until it has gone far enough or is stopped. -->
  <clone id="push" prototype="concurrency_skill">
    <meta>
      <member id="description">Pushes the tool along z of `target` with `force` (N; negative: towards -z), the rest held; succeeded once it has travelled `distance` (m, along its own `travel_axis` from where it started), `blocked` (event) once it stops moving (pressing with the force against something)</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame that pushes (e.g. grip_point)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="target" prototype="frame">
      <meta>
        <member id="description">The frame whose z axis the force is along</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="force" prototype="float_csv">
      <meta><member id="description">Force along z of `target` (N): in free space the tool moves at gain × force</member></meta>
      <data>-5</data>
    </type>
    <type id="distance" prototype="float">
      <meta>
        <member id="description">Travel after which the push has succeeded (m)</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>0.02</data>
    </type>
    <type id="gain" prototype="float">
      <meta>
        <member id="description">Admittance gain (m/s per N)</member>
        <member id="restrictions"><member id="min">0</member></member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.002</data>
    </type>
    <type id="travel_axis" prototype="string">
      <meta>
        <member id="description">The axis of the tool's start pose along which the travel is measured</member>
        <member id="visibility">expert</member>
      </meta>
      <data>z</data>
    </type>
    <type id="stall_time" prototype="float">
      <meta>
        <member id="description">Seconds with less than 0.2 mm of progress that mean the push is blocked</member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.5</data>
    </type>
    <type id="blocked" prototype="string">
      <meta>
        <member id="description">The event when the push is blocked</member>
        <member id="visibility">expert</member>
      </meta>
      <data>blocked</data>
    </type>

    <member id="skills">
      <clone id="press" prototype="apply_force">
        <member id="tool" reference_id="tool"/>
        <member id="target" reference_id="target"/>
        <member id="axes">z</member>
        <member id="force" reference_id="force"/>
        <member id="gain" reference_id="gain"/>
        <member id="monitors">
          <clone id="stuck" prototype="stall_monitor">
            <member id="coordinate">z</member>
            <member id="duration" reference_id="stall_time"/>
            <member id="event" reference_id="blocked"/>
          </clone>
        </member>
      </clone>
      <clone id="hold" prototype="hold_pose">
        <member id="tool" reference_id="tool"/>
      </clone>
      <clone id="travelled" prototype="travel_guard">
        <member id="tool" reference_id="tool"/>
        <member id="monitors">
          <clone id="far_enough" prototype="threshold_monitor">
            <member id="coordinate" reference_id="travel_axis"/>
            <member id="comparison">abs_greater</member>
            <member id="threshold" reference_id="distance"/>
            <member id="event">succeeded</member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <!-- A person's go: the panel's or the cell's button is a digital input. -->
  <clone id="user_confirm" prototype="wait_for_input">
    <meta>
      <member id="description">Waits, the robot standing still, until digital input `input` (default user_confirm: a button in the cell, or set from the notebook with session.robot.world.set_input) reads true; not_confirmed after `timeout` seconds</member>
    </meta>
    <type id="input" prototype="string">
      <meta><member id="description">The digital input that confirms</member></meta>
      <data>user_confirm</data>
    </type>
    <type id="timeout" prototype="float">
      <meta>
        <member id="description">Seconds to wait before giving up</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>600</data>
    </type>
    <type id="not_confirmed" prototype="string">
      <meta>
        <member id="description">The event when nobody confirmed in time</member>
        <member id="visibility">expert</member>
      </meta>
      <data>not_confirmed</data>
    </type>
    <member id="monitors">
      <clone id="waited" prototype="duration_monitor">
        <member id="duration" reference_id="timeout"/>
        <member id="event" reference_id="not_confirmed"/>
      </clone>
    </member>
  </clone>

  <!-- The force skill's loop, recorded: run it alongside the skill whose values matter. -->
  <clone id="log" prototype="force">
    <meta>
      <member id="description">No task: records `values` of the tool relative to `target` (default the robot's base) every `period` s in the run's log and, with `file`, a CSV file; no stop condition of its own (run it in a concurrency with the skill observed)</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool frame observed</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="target" reference_id="robot.base_link"/>
    <type id="values" prototype="string_csv">
      <meta><member id="description">What is recorded: x … yaw of the tool in `target`, fx … tz at the tool, force, torque</member></meta>
      <data>x, y, z, fx, fy, fz</data>
    </type>
    <type id="period" prototype="float">
      <meta>
        <member id="description">Seconds between records (0: every cycle)</member>
        <member id="restrictions"><member id="min">0</member></member>
        <member id="visibility">expert</member>
      </meta>
      <data>0.1</data>
    </type>
    <type id="file" prototype="string">
      <meta><member id="description">A CSV file written while the skill runs (undefined: only the run's log)</member></meta>
    </type>
    <member id="scripts">
      <clone id="recorder" prototype="log_script">
        <member id="values" reference_id="values"/>
        <member id="period" reference_id="period"/>
        <member id="file" reference_id="file"/>
      </clone>
    </member>
  </clone>
</library>
