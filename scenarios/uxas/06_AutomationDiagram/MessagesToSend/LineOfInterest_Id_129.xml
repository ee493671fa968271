<LineOfInterest Series="IMPACT">
            <LineID>129</LineID>
            <Line>
                <Location3D Series="CMASI">
                    <Latitude>25.234463351222722</Latitude>
                    <Longitude>-80.46377089076172</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
                <Location3D Series="CMASI">
                    <Latitude>25.236282194736802</Latitude>
                    <Longitude>-80.43641359413037</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
                <Location3D Series="CMASI">
                    <Latitude>25.247195255821303</Latitude>
                    <Longitude>-80.43239046227282</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
                <Location3D Series="CMASI">
                    <Latitude>25.255198167283268</Latitude>
                    <Longitude>-80.43681590731613</Longitude>
                    <Altitude>0.0</Altitude>
                    <AltitudeType>MSL</AltitudeType>
                </Location3D>
            </Line>
        </LineOfInterest>
        