<PatternSearchTask Series="IMPACT">
            <SearchLocationID>0</SearchLocationID>
            <SearchLocation>
                <Location3D Series="CMASI">
                    <Latitude>25.290971034998943</Latitude>
                    <Longitude>-80.57917699341992</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </SearchLocation>
            <Pattern>Spiral</Pattern>
            <Extent>500.0</Extent>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.0</GroundSampleDistance>
            <TaskID>36</TaskID>
            <Label>PaS36</Label>
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </PatternSearchTask>
        