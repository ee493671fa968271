<PointOfInterest Series="IMPACT">
            <PointID>138</PointID>
            <Location>
                <Location3D Series="CMASI">
                    <Latitude>25.239556113062154</Latitude>
                    <Longitude>-80.48308192367797</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </Location>
        </PointOfInterest>
        