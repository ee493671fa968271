<AngledAreaSearchTask Series="IMPACT">
            <SearchAreaID>125</SearchAreaID>
            <SweepAngle>70.0</SweepAngle>
            <StartPoint>
                <Location3D Series="CMASI">
                    <Latitude>25.24966464365606</Latitude>
                    <Longitude>-80.58218715788415</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </StartPoint>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.2</GroundSampleDistance>
            <TaskID>25</TaskID>
            <Label>AAS25</Label>
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </AngledAreaSearchTask>
        