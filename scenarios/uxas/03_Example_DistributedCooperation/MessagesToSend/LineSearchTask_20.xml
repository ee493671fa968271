<LineSearchTask Series="CMASI">
<!-- from CMASI::LineSearchTask: -->
  <PointList>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.6529898780936</Longitude><Latitude>-22.75164595107114</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.665458259377</Longitude><Latitude>-22.75203701966352</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.6845234173878</Longitude><Latitude>-22.75489559067056</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.6978101401758</Longitude><Latitude>-22.75110620007631</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.7225687796467</Longitude><Latitude>-22.74951704075627</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.7251389062663</Longitude><Latitude>-22.73988170800823</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.7252968339042</Longitude><Latitude>-22.73934893235569</Latitude></Location3D>
   <Location3D Series="CMASI"><Altitude>10.0</Altitude><Longitude>150.7228480651017</Longitude><Latitude>-22.72602594690996</Latitude></Location3D>
  </PointList>
  <ViewAngleList>
  </ViewAngleList>
  <UseInertialViewAngles>false</UseInertialViewAngles>
<!-- from CMASI::Task: -->
  <TaskID>20</TaskID>
  <Label>LS20</Label>
  <EligibleEntities>
    <int64>1000</int64>
    <int64>2000</int64>
    <int64>3000</int64>
  </EligibleEntities>
  <RevisitRate>0</RevisitRate>
  <Parameters></Parameters>
  <Priority>0</Priority>
  <Required>true</Required>
<!-- from CMASI::SearchTask -->
  <DesiredWavelengthBands><WavelengthBand>AllAny</WavelengthBand></DesiredWavelengthBands>
  <DwellTime>0</DwellTime>
  <GroundSampleDistance>152.399993896484</GroundSampleDistance>
</LineSearchTask>

