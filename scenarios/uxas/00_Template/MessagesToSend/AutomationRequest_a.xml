<?xml version="1.0"?>
<AutomationRequest Series="CMASI">
  <EntityList>
    <int64>3</int64>
    <int64>5</int64>
  </EntityList>
  <TaskList>
    <int64>21</int64>
    <int64>22</int64>
    <int64>27</int64>
    <int64>31</int64>
  </TaskList>
  <TaskRelationships/>
  <OperatingRegion/>
  <RedoAllTasks>false</RedoAllTasks>
</AutomationRequest>
