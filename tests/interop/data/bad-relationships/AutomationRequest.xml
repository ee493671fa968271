<AutomationRequest Series="CMASI">
  <EntityList><int64>1</int64></EntityList>
  <TaskList><int64>1</int64><int64>2</int64></TaskList>
  <TaskRelationships>|(p1 .(p2)</TaskRelationships>
</AutomationRequest>
