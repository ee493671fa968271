<WatchTask Series="IMPACT">
            <WatchedEntityID>1</WatchedEntityID>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.0</GroundSampleDistance>
            <TaskID>39</TaskID>
            <Label>W39</Label>
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </WatchTask>
        