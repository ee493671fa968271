<AssignmentCoordinatorTask Series="UXTASK">
  <TaskID>10000</TaskID>
  <Label>AssignmentCoordinatorTask_10000</Label>
</AssignmentCoordinatorTask>

