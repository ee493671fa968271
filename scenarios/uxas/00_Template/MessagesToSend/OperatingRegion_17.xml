<?xml version="1.0"?>
<OperatingRegion Series="CMASI">
  <ID>17</ID>
  <KeepInAreas>
    <int64>11</int64>
    <int64>12</int64>
    <int64>13</int64>
  </KeepInAreas>
  <KeepOutAreas>
    <int64>14</int64>
    <int64>15</int64>
    <int64>16</int64>
  </KeepOutAreas>
</OperatingRegion>
