<library>
  <!-- Motions in cylindrical and spherical feature coordinates (issue 12; pitasc:
       cylindrical and spherical tracking, velocity, helix; pivot about a tool point):
       clones of curvilinear.xml's base skills, controlled like cartesian.xml's. -->

  <clone id="cylindrical_tracking" prototype="cylindrical">
    <meta>
      <member id="description">Keeps the tool at `offsets` in cylindrical coordinates about the z axis of `target` (r m, theta rad, z m, then roll, pitch, yaw of the tool in the target) on `axes` (undefined: all six); no stop condition of its own</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates controlled, among r, theta, z, roll, pitch, yaw (undefined: all)</member></meta>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta>
        <member id="description">Their desired values (m, rad), one per axis</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="tasks">
      <clone id="tracking_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="offsets"/>
        <member id="controller_assignments">
          <clone id="lengths" prototype="controller_assignment">
            <member id="coordinates">r, z</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">0.25</member>
              </clone>
            </member>
          </clone>
          <clone id="angles" prototype="controller_assignment">
            <member id="coordinates">theta, roll, pitch, yaw</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">1.0</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="cylindrical_velocity" prototype="cylindrical">
    <meta>
      <member id="description">Moves the tool with `velocity` (m/s, rad/s; one for all of `axes` or one per axis) along cylindrical coordinates `axes` (default theta: around the z axis of `target`) for `duration` seconds; the other coordinates are free</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved, among r, theta, z, roll, pitch, yaw</member></meta>
      <data>theta</data>
    </type>
    <type id="velocity" prototype="float_csv">
      <meta><member id="description">Velocity along `axes` (m/s, rad/s)</member></meta>
      <data>0.2</data>
    </type>
    <type id="duration" prototype="float">
      <meta>
        <member id="description">Seconds the motion lasts</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>1.0</data>
    </type>
    <member id="tasks">
      <clone id="velocity_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="controller_assignments">
          <clone id="feedforward" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity" reference_id="velocity"/>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="monitors">
      <clone id="elapsed" prototype="duration_monitor">
        <member id="duration" reference_id="duration"/>
      </clone>
    </member>
  </clone>

  <!-- Angle and height together, radius and orientation held: a screw's or a search's path. -->
  <clone id="helix" prototype="cylindrical_velocity">
    <meta>
      <member id="description">Moves the tool along a helix about the z axis of `target`: `velocity` in theta (rad/s) and z (m/s) together for `duration` seconds, the radius and the tool's orientation in the target held as they were at the start</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta>
        <member id="description">The coordinates driven by `velocity`</member>
        <member id="visibility">expert</member>
      </meta>
      <data>theta, z</data>
    </type>
    <type id="velocity" prototype="float_csv">
      <meta><member id="description">Angular velocity about the axis (rad/s) and axial velocity (m/s): their ratio times 2π is the pitch</member></meta>
      <data>0.5, -0.002</data>
    </type>
    <type id="held" prototype="string_csv">
      <meta>
        <member id="description">The coordinates kept at their start values</member>
        <member id="visibility">expert</member>
      </meta>
      <data>r, roll, pitch, yaw</data>
    </type>
    <member id="tasks">
      <clone id="hold_task" prototype="task">
        <member id="coordinates" reference_id="held"/>
        <member id="controller_assignments">
          <clone id="held" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">10.0</member>
                <member id="max_velocity">0.5</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="scripts">
      <clone id="from_start" prototype="relative_desired_script"/>
    </member>
  </clone>

  <clone id="spherical_tracking" prototype="spherical">
    <meta>
      <member id="description">Keeps the tool at `offsets` in spherical coordinates about the origin of `target` (r m, azimuth and elevation rad, then roll, pitch, yaw of the tool in the target) on `axes` (undefined: all six); no stop condition of its own</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates controlled, among r, azimuth, elevation, roll, pitch, yaw (undefined: all)</member></meta>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta>
        <member id="description">Their desired values (m, rad), one per axis</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <member id="tasks">
      <clone id="tracking_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="desired" reference_id="offsets"/>
        <member id="controller_assignments">
          <clone id="length" prototype="controller_assignment">
            <member id="coordinates">r</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">0.25</member>
              </clone>
            </member>
          </clone>
          <clone id="angles" prototype="controller_assignment">
            <member id="coordinates">azimuth, elevation, roll, pitch, yaw</member>
            <member id="controller">
              <clone prototype="position_controller">
                <member id="gain">5.0</member>
                <member id="max_velocity">1.0</member>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
  </clone>

  <clone id="spherical_velocity" prototype="spherical">
    <meta>
      <member id="description">Moves the tool with `velocity` (m/s, rad/s; one for all of `axes` or one per axis) along spherical coordinates `axes` (default azimuth: around the z axis through the origin of `target`) for `duration` seconds; the other coordinates are free</member>
    </meta>
    <type id="axes" prototype="string_csv">
      <meta><member id="description">The coordinates moved, among r, azimuth, elevation, roll, pitch, yaw</member></meta>
      <data>azimuth</data>
    </type>
    <type id="velocity" prototype="float_csv">
      <meta><member id="description">Velocity along `axes` (m/s, rad/s)</member></meta>
      <data>0.2</data>
    </type>
    <type id="duration" prototype="float">
      <meta>
        <member id="description">Seconds the motion lasts</member>
        <member id="restrictions"><member id="min">0</member></member>
      </meta>
      <data>1.0</data>
    </type>
    <member id="tasks">
      <clone id="velocity_task" prototype="task">
        <member id="coordinates" reference_id="axes"/>
        <member id="controller_assignments">
          <clone id="feedforward" prototype="controller_assignment">
            <member id="controller">
              <clone prototype="velocity_feedforward_controller">
                <member id="velocity" reference_id="velocity"/>
              </clone>
            </member>
          </clone>
        </member>
      </clone>
    </member>
    <member id="monitors">
      <clone id="elapsed" prototype="duration_monitor">
        <member id="duration" reference_id="duration"/>
      </clone>
    </member>
  </clone>

  <!-- relative_lin's feature frame is the tool point: turning it alone pivots about it. -->
  <clone id="pivot" prototype="relative_lin">
    <meta>
      <member id="description">Turns the tool about its own origin (a tool point, e.g. a pen's tip or a peg's end) by `offsets`' roll, pitch, yaw (rad, in the axes of the tool's start pose), the point kept where it was</member>
    </meta>
    <type id="tool" prototype="frame">
      <meta>
        <member id="description">The tool point pivoted about (its frame's origin)</member>
        <member id="visibility">required</member>
      </meta>
    </type>
    <type id="offsets" prototype="float_csv">
      <meta><member id="description">The point's offset (kept 0, 0, 0: m) and the turn (roll, pitch, yaw: rad)</member></meta>
      <data>0, 0, 0, 0, 0.2, 0</data>
    </type>
    <!-- turned slowly: the arm lags a fast turn and swings the point off (5 mm at 1 rad/s) -->
    <member id="tasks">
      <member id="tracking_task">
        <member id="controller_assignments">
          <member id="orientation"><member id="controller"><member id="max_velocity">0.2</member></member></member>
        </member>
      </member>
    </member>
  </clone>
</library>
