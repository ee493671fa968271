<?xml version="1.0"?>
<RendezvousTask Series="UXTASK">
  <!--Rendezvous Task Fields-->
  <NumberOfParticipants>3</NumberOfParticipants>
  <Heading>0</Heading>
  <MultiLocationRendezvous>true</MultiLocationRendezvous>
  <RendezvousStates>
    <PlanningState Series="UXTASK">
      <EntityID>101</EntityID>
      <PlanningPosition>
        <Location3D Series="CMASI">
          <Latitude>30.525723268898915</Latitude>
          <Longitude>-87.20688664886517</Longitude>
          <Altitude>0.0</Altitude>
          <AltitudeType>MSL</AltitudeType>
        </Location3D>
      </PlanningPosition>
      <PlanningHeading>0</PlanningHeading>
    </PlanningState>
    <PlanningState Series="UXTASK">
      <EntityID>102</EntityID>
      <PlanningPosition>
        <Location3D Series="CMASI">
          <Latitude>30.525723268898915</Latitude>
          <Longitude>-87.20688664886517</Longitude>
          <Altitude>0.0</Altitude>
          <AltitudeType>MSL</AltitudeType>
        </Location3D>
      </PlanningPosition>
      <PlanningHeading>0</PlanningHeading>
    </PlanningState>
    <PlanningState Series="UXTASK">
      <EntityID>103</EntityID>
      <PlanningPosition>
        <Location3D Series="CMASI">
          <Latitude>30.525723268898915</Latitude>
          <Longitude>-87.20688664886517</Longitude>
          <Altitude>0.0</Altitude>
          <AltitudeType>MSL</AltitudeType>
        </Location3D>
      </PlanningPosition>
      <PlanningHeading>0</PlanningHeading>
    </PlanningState>
  </RendezvousStates>

  <!--Task Specific Fields-->
  <TaskID>100</TaskID>
  <Label/>
  <EligibleEntities>
    <int64>101</int64>
    <int64>102</int64>
    <int64>103</int64>
  </EligibleEntities>
  <RevisitRate>0.0</RevisitRate>
  <Parameters/>
  <Priority>0</Priority>
  <Required>true</Required>
</RendezvousTask>

