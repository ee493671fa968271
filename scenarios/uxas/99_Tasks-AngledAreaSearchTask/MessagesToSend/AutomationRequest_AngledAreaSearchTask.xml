<AutomationRequest Series="CMASI">
  <EntityList>
  <int64>101</int64>
  </EntityList>
  <TaskList>
  <int64>100</int64>
  </TaskList>
  <TaskRelationships></TaskRelationships>
  <OperatingRegion>0</OperatingRegion>
  <RedoAllTasks>false</RedoAllTasks>
</AutomationRequest>

