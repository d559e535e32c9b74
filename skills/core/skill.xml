<library>
  <!-- Skills: containers of kinematic elements, tasks, monitors, scripts and sub-skills,
       and states of a hierarchical statechart (paper, section IV; DESIGN section 7). -->
  <type id="skill" prototype="dictionary">
    <meta>
      <member id="description">A skill: kinematic elements, tasks, monitors (stop conditions), transitions, scripts and sub-skills</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.coordination.skill</member>
          <member id="class">Skill</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="kinematic_elements" prototype="list">
        <meta><member id="description">Kinematic loops, chains and links defining the skill's coordinates</member></meta>
      </type>
      <type id="tasks" prototype="list">
        <meta><member id="description">Constraints on the coordinates, with controllers</member></meta>
      </type>
      <type id="monitors" prototype="list">
        <meta><member id="description">Stop conditions: each raises an event</member></meta>
      </type>
      <type id="transitions" prototype="list">
        <meta><member id="description">Which event leads to which next skill (statechart skills)</member></meta>
      </type>
      <type id="scripts" prototype="list">
        <meta><member id="description">Supporting functions started and stopped with the skill</member></meta>
      </type>
      <type id="skills" prototype="list">
        <meta><member id="description">Sub-skills (sequence, concurrency or statechart)</member></meta>
      </type>
    </data>
  </type>

  <type id="sequence_skill" prototype="skill">
    <meta>
      <member id="description">Runs its sub-skills one after another; the last one's succeeded is its own; any other event ends it with that event</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.coordination.sequence</member>
          <member id="class">SequenceSkill</member>
        </clone>
      </member>
    </meta>
  </type>

  <type id="concurrency_skill" prototype="skill">
    <meta>
      <member id="description">Runs all sub-skills at once, prioritized by their order; the first event raised inside ends it</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.coordination.concurrency</member>
          <member id="class">ConcurrencySkill</member>
        </clone>
      </member>
    </meta>
  </type>

  <type id="statechart_skill" prototype="skill">
    <meta>
      <member id="description">Sub-skills are states; transitions map a state's event to the next state or to an outcome</member>
      <member id="implementation">
        <clone prototype="python">
          <member id="module">workbench.coordination.statechart</member>
          <member id="class">StatechartSkill</member>
        </clone>
      </member>
    </meta>
    <data>
      <type id="initial" prototype="string">
        <meta><member id="description">Id of the first state (default: the first sub-skill)</member></meta>
      </type>
    </data>
  </type>

  <type id="transition" prototype="dictionary">
    <meta>
      <member id="description">On `event` of the state it belongs to, go to state `target` (a sibling's id) or end the statechart with `outcome`</member>
    </meta>
    <data>
      <clone id="source" prototype="string"/>
      <clone id="event" prototype="string"/>
      <clone id="target" prototype="string"/>
      <clone id="outcome" prototype="string"/>
    </data>
  </type>
</library>
