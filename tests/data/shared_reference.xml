<library>
  <!-- a skill whose tasks are another's, through a reference: edits deep inside refused -->
  <clone id="shared_tasks" prototype="lin_motion"/>
  <clone id="user" prototype="lin_motion">
    <member id="tasks" reference_id="shared_tasks.tasks"/>
  </clone>
</library>
