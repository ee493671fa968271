<AreaOfInterest Series="IMPACT">
  <AreaID>1</AreaID>
  <Area>
   <Polygon Series="CMASI">
     <BoundaryPoints>
      <Location3D Series="CMASI">
        <Latitude>30.507261</Latitude>
        <Longitude>-87.16115</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.528317</Latitude>
        <Longitude>-87.12984</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.516778</Latitude>
        <Longitude>-87.101248</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.513785</Latitude>
        <Longitude>-87.100738</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.511517</Latitude>
        <Longitude>-87.098659</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.504634</Latitude>
        <Longitude>-87.098794</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.500292</Latitude>
        <Longitude>-87.102251</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.489177</Latitude>
        <Longitude>-87.101149</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.483855</Latitude>
        <Longitude>-87.102315</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.479527</Latitude>
        <Longitude>-87.100355</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.476642</Latitude>
        <Longitude>-87.096208</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.474571</Latitude>
        <Longitude>-87.098399</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.471332</Latitude>
        <Longitude>-87.099868</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.465307</Latitude>
        <Longitude>-87.099581</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.460366</Latitude>
        <Longitude>-87.101158</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.457674</Latitude>
        <Longitude>-87.104282</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.45247</Latitude>
        <Longitude>-87.105235</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.446018</Latitude>
        <Longitude>-87.10733</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.442703</Latitude>
        <Longitude>-87.105372</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.439928</Latitude>
        <Longitude>-87.102065</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.439211</Latitude>
        <Longitude>-87.100929</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.439569</Latitude>
        <Longitude>-87.099891</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.436346</Latitude>
        <Longitude>-87.095554</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.431428</Latitude>
        <Longitude>-87.092573</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.417211</Latitude>
        <Longitude>-87.180844</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.427507</Latitude>
        <Longitude>-87.170822</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.434322</Latitude>
        <Longitude>-87.169176</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.441866</Latitude>
        <Longitude>-87.170437</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.450233</Latitude>
        <Longitude>-87.167231</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.458253</Latitude>
        <Longitude>-87.161211</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.462585</Latitude>
        <Longitude>-87.159654</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.468999</Latitude>
        <Longitude>-87.156118</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.47255</Latitude>
        <Longitude>-87.158721</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.478688</Latitude>
        <Longitude>-87.161625</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.482018</Latitude>
        <Longitude>-87.160567</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.48649</Latitude>
        <Longitude>-87.156199</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.490042</Latitude>
        <Longitude>-87.150043</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.491433</Latitude>
        <Longitude>-87.149449</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.493546</Latitude>
        <Longitude>-87.155614</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.49581</Latitude>
        <Longitude>-87.158105</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
      <Location3D Series="CMASI">
        <Latitude>30.501298</Latitude>
        <Longitude>-87.159006</Longitude>
        <Altitude>0</Altitude>
        <AltitudeType>MSL</AltitudeType>
      </Location3D>
     </BoundaryPoints>
   </Polygon>
  </Area>
</AreaOfInterest>

