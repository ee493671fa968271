<PointOfInterest Series="IMPACT">
            <PointID>133</PointID>
            <Location>
                <Location3D Series="CMASI">
                    <Latitude>25.329151760019545</Latitude>
                    <Longitude>-80.52222036521432</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </Location>
        </PointOfInterest>
        