<PatternSearchTask Series="IMPACT">
            <SearchLocationID>138</SearchLocationID>
            <SearchLocation>
                
                <Location3D Series="CMASI">
                    <Latitude>25.274438265258787</Latitude>
                    <Longitude>-80.50058730550906</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </SearchLocation>
            <Pattern>Spiral</Pattern>
            <Extent>500.0</Extent>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.0</GroundSampleDistance>
            <TaskID>38</TaskID>
            <Label />
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </PatternSearchTask>
        
        
        