<PointSearchTask Series="CMASI">
   <SearchLocation>
      <Location3D Series="CMASI">
         <Latitude>25.237608707487087</Latitude>
         <Longitude>-80.53992114654127</Longitude>
         <Altitude>0.0</Altitude>
         <AltitudeType>MSL</AltitudeType>
      </Location3D>
   </SearchLocation>
   <StandoffDistance>150.0</StandoffDistance>
   <ViewAngleList>
      <Wedge Series="CMASI">
         <AzimuthCenterline>45.0</AzimuthCenterline>
         <VerticalCenterline>-80.0</VerticalCenterline>
         <AzimuthExtent>15.0</AzimuthExtent>
         <VerticalExtent>10.0</VerticalExtent>
      </Wedge>
   </ViewAngleList>
   <DesiredWavelengthBands />
   <DwellTime>0</DwellTime>
   <GroundSampleDistance>0.0</GroundSampleDistance>
   <TaskID>31</TaskID>
   <Label>PS31</Label>
   <EligibleEntities />
   <RevisitRate>0.0</RevisitRate>
   <Parameters />
   <Priority>0</Priority>
   <Required>true</Required>
</PointSearchTask>
        
