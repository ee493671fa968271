<PointOfInterest Series="IMPACT">
            <PointID>137</PointID>
            <Location>
                <Location3D Series="CMASI">
                    <Latitude>25.274438265258787</Latitude>
                    <Longitude>-80.50058730550906</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </Location>
        </PointOfInterest>
        