<AutomationRequest Series="CMASI">
  <EntityList>
  <int64>103</int64>
  </EntityList>
  <TaskList>
  <int64>300</int64>
  </TaskList>
  <TaskRelationships></TaskRelationships>
  <OperatingRegion>0</OperatingRegion>
  <RedoAllTasks>false</RedoAllTasks>
</AutomationRequest>

