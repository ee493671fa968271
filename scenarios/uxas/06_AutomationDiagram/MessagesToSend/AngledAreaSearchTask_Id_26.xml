<AngledAreaSearchTask Series="IMPACT">
            <SearchAreaID>126</SearchAreaID>
            <SweepAngle>0.0</SweepAngle>
            <StartPoint>
                <Location3D Series="CMASI">
                    <Latitude>25.336608286056002</Latitude>
                    <Longitude>-80.47436722410175</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </StartPoint>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.2</GroundSampleDistance>
            <TaskID>26</TaskID>
            <Label />
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </AngledAreaSearchTask>
        
        
        
        
        