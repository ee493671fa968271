<?xml version="1.0"?>
<AutomationRequest Series="CMASI">
  <EntityList>
    <int64>4</int64>
    <int64>6</int64>
  </EntityList>
  <TaskList>
    <int64>23</int64>
    <int64>28</int64>
    <int64>32</int64>
  </TaskList>
  <TaskRelationships/>
  <OperatingRegion>17</OperatingRegion>
  <RedoAllTasks>false</RedoAllTasks>
</AutomationRequest>
