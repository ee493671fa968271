<?xml version="1.0"?>
<PointSearchTask Series="CMASI">
  <SearchLocation>
    <Location3D Series="CMASI">
      <Latitude>30.525723268898915</Latitude>
      <Longitude>-87.20688664886517</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
  </SearchLocation>
  <StandoffDistance>0.0</StandoffDistance>
  <ViewAngleList/>
  <DesiredWavelengthBands/>
  <DwellTime>0</DwellTime>
  <GroundSampleDistance>0.0</GroundSampleDistance>
  <TaskID>200</TaskID>
  <Label/>
  <EligibleEntities/>
  <RevisitRate>0.0</RevisitRate>
  <Parameters/>
  <Priority>0</Priority>
  <Required>true</Required>
</PointSearchTask>

