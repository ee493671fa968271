<LineOfInterest Series="IMPACT">
  <LineID>1</LineID>
  <Line>
   <Location3D Series="CMASI">
      <Latitude>30.516989920988088</Latitude>
      <Longitude>-87.21349546061415</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
    <Location3D Series="CMASI">
      <Latitude>30.50104206828136</Latitude>
      <Longitude>-87.19719372496662</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
    <Location3D Series="CMASI">
      <Latitude>30.47294347065522</Latitude>
      <Longitude>-87.1941096128171</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
    <Location3D Series="CMASI">
      <Latitude>30.45889417184215</Latitude>
      <Longitude>-87.17075847797064</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
    <Location3D Series="CMASI">
      <Latitude>30.467627519752977</Latitude>
      <Longitude>-87.1385955941255</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
    <Location3D Series="CMASI">
      <Latitude>30.46648838741678</Latitude>
      <Longitude>-87.13771441922565</Longitude>
      <Altitude>0.0</Altitude>
      <AltitudeType>MSL</AltitudeType>
    </Location3D>
  </Line>
</LineOfInterest>

