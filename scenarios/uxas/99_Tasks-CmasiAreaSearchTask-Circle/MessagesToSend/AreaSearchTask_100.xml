<?xml version="1.0"?>
<AreaSearchTask Series="CMASI">
  <SearchArea>
    <Circle Series="CMASI">
      <CenterPoint>
        <Location3D Series="CMASI">
          <Latitude>30.494586985042933</Latitude>
          <Longitude>-87.13374913217626</Longitude>
          <Altitude>0.0</Altitude>
          <AltitudeType>MSL</AltitudeType>
        </Location3D>
      </CenterPoint>
      <Radius>2000.00</Radius>
    </Circle>
  </SearchArea>
  <ViewAngleList/>
  <DesiredWavelengthBands/>
  <DwellTime>0</DwellTime>
  <GroundSampleDistance>0.0</GroundSampleDistance>
  <TaskID>100</TaskID>
  <Label/>
  <EligibleEntities/>
  <RevisitRate>0.0</RevisitRate>
  <Parameters/>
  <Priority>0</Priority>
  <Required>true</Required>
</AreaSearchTask>

