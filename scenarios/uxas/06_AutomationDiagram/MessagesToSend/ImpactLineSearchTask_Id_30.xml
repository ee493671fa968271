<ImpactLineSearchTask Series="IMPACT">
            <LineID>130</LineID>
            <ViewAngleList />
            <UseInertialViewAngles>true</UseInertialViewAngles>
            <DesiredWavelengthBands />
            <DwellTime>0</DwellTime>
            <GroundSampleDistance>0.0</GroundSampleDistance>
            <TaskID>30</TaskID>
            <Label />
            <EligibleEntities />
            <RevisitRate>0.0</RevisitRate>
            <Parameters />
            <Priority>0</Priority>
            <Required>true</Required>
        </ImpactLineSearchTask>
        
        
        
        
        