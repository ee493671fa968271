<EntityConfiguration Series="CMASI">
            <ID>1</ID>
            <Affiliation>Unknown</Affiliation>
            <EntityType />
            <Label>G1</Label>
            <NominalSpeed>11.0</NominalSpeed>
            <NominalAltitude>0.0</NominalAltitude>
            <NominalAltitudeType>AGL</NominalAltitudeType>
            <PayloadConfigurationList />
            <Info />
        </EntityConfiguration>
        