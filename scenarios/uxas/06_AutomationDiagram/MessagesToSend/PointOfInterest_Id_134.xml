<PointOfInterest Series="IMPACT">
            <PointID>134</PointID>
            <Location>
                <Location3D Series="CMASI">
                    <Latitude>25.31450166483915</Latitude>
                    <Longitude>-80.56869848012519</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </Location>
        </PointOfInterest>
        