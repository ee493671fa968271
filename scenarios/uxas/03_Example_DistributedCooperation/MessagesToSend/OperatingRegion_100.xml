<!-- [From:ctnidGCCA To:ctnidCCA, :0 RemoteConnectionID:0] -->
<OperatingRegion Series="CMASI">
  <ID>100</ID>
	 <KeepInAreas>
	 </KeepInAreas>
	 <KeepOutAreas>
	    <uint32>10</uint32>
	    <uint32>11</uint32>
	 </KeepOutAreas>
</OperatingRegion>

