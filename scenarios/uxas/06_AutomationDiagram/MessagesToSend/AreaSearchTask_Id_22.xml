<AreaSearchTask Series="CMASI">
            <SearchArea>
                <Rectangle Series="CMASI">
                    <CenterPoint>
                        <Location3D Series="CMASI">
                            <Latitude>25.282872831222768</Latitude>
                            <Longitude>-80.46661747964097</Longitude>
                            <Altitude>0.0</Altitude>
                            <AltitudeType>MSL</AltitudeType>
                        </Location3D>
                    </CenterPoint>
                    <Width>1974.5673</Width>
                    <Height>1051.035</Height>
                    <Rotation>30.0</Rotation>
                </Rectangle>
            </SearchArea>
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
            <TaskID>22</TaskID>
            <Label>AS22</Label>
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </AreaSearchTask>
        