// The CMASI 3 layouts, written as one line per struct: "Name : Base | field
// field ...", each field "Name:type", "Name:type[]" (an array) and
// optionally "=default". Types are the LMCP primitives, the enums below and
// the structs. The struct number (LMCP's type id) is its position in the
// list, from 1, as in the MDM, or given as "@N" before the name (a series
// of which only some structs are here). Checked byte for byte against AMASE's
// lmcplib.jar by tests/interop/test_lmcp_java.cpp.
#include "lmcp_schema.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace spaplan::interop::lmcp::schema {

namespace {

struct SeriesText {
  const char* name;
  const char* package;
  std::uint16_t version;
  std::vector<const char*> enums;    // "Name A B C" (0, 1, 2) or "Name A=1 B=2"
  std::vector<const char*> structs;  // as described above
};

const SeriesText kCmasi = {
    "CMASI",
    "afrl.cmasi",
    3,
    {
        "WavelengthBand AllAny EO LWIR SWIR MWIR Other",
        "NavigationMode Waypoint Loiter FlightDirector TargetTrack FollowLeader LostComm",
        "FOVOperationMode Continuous Discrete",
        "GimbalPointingMode Unknown AirVehicleRelativeAngle AirVehicleRelativeSlewRate LatLonSlaved "
        "InertialRelativeSlewRate Scan Stowed",
        "ZoneAvoidanceType Physical=1 Regulatory=2 Acoustic=3 Threat=4 Visual=5",
        "LoiterType VehicleDefault Circular Racetrack FigureEight Hover",
        "LoiterDirection VehicleDefault CounterClockwise Clockwise",
        "ServiceStatusType Information Warning Error",
        "SimulationStatusType Stopped Running Paused Reset",
        "SpeedType Airspeed Groundspeed",
        "TurnType TurnShort FlyOver",
        "CommandStatusType Pending Approved InProcess Executed Cancelled",
        "AltitudeType AGL MSL",
        "TravelMode SinglePass ReverseCourse Loop",
        "WaypointTransferMode RequestWaypoints AddWaypoints ClearWaypoints ReportWaypoints",
    },
    {
        "AbstractGeometry |",
        "KeyValuePair | Key:string Value:string",
        "Location3D | Latitude:real64 Longitude:real64 Altitude:real32 AltitudeType:AltitudeType=MSL",
        "PayloadAction : VehicleAction | PayloadID:int64",
        "PayloadConfiguration | PayloadID:int64 PayloadKind:string Parameters:KeyValuePair[]",
        "PayloadState | PayloadID:int64 Parameters:KeyValuePair[]",
        "VehicleAction | AssociatedTaskList:int64[]",
        "Task | TaskID:int64 Label:string EligibleEntities:int64[] RevisitRate:real32 Parameters:KeyValuePair[] "
        "Priority:byte Required:bool=true",
        "SearchTask : Task | DesiredWavelengthBands:WavelengthBand[] DwellTime:int64 GroundSampleDistance:real32",
        "AbstractZone | ZoneID:int64 MinAltitude:real32 MinAltitudeType:AltitudeType=AGL MaxAltitude:real32 "
        "MaxAltitudeType:AltitudeType=MSL AffectedAircraft:int64[] StartTime:int64 EndTime:int64 Padding:real32 "
        "Label:string Boundary:AbstractGeometry",
        "EntityConfiguration | ID:int64 Affiliation:string=Unknown EntityType:string Label:string "
        "NominalSpeed:real32 NominalAltitude:real32 NominalAltitudeType:AltitudeType=AGL "
        "PayloadConfigurationList:PayloadConfiguration[] Info:KeyValuePair[]",
        "FlightProfile | Name:string Airspeed:real32 PitchAngle:real32 VerticalSpeed:real32 MaxBankAngle:real32 "
        "EnergyRate:real32",
        "AirVehicleConfiguration : EntityConfiguration | MinimumSpeed:real32 MaximumSpeed:real32 "
        "NominalFlightProfile:FlightProfile AlternateFlightProfiles:FlightProfile[] "
        "AvailableLoiterTypes:LoiterType[] AvailableTurnTypes:TurnType[] MinimumAltitude:real32 "
        "MinAltitudeType:AltitudeType=AGL MaximumAltitude:real32=1000000 MaxAltitudeType:AltitudeType=MSL",
        "EntityState | ID:int64 u:real32 v:real32 w:real32 udot:real32 vdot:real32 wdot:real32 Heading:real32 "
        "Pitch:real32 Roll:real32 p:real32 q:real32 r:real32 Course:real32 Groundspeed:real32 Location:Location3D "
        "EnergyAvailable:real32 ActualEnergyRate:real32 PayloadStateList:PayloadState[] CurrentWaypoint:int64 "
        "CurrentCommand:int64 Mode:NavigationMode AssociatedTasks:int64[] Time:int64 Info:KeyValuePair[]",
        "AirVehicleState : EntityState | Airspeed:real32 VerticalSpeed:real32 WindSpeed:real32 "
        "WindDirection:real32",
        "Wedge | AzimuthCenterline:real32 VerticalCenterline:real32 AzimuthExtent:real32 VerticalExtent:real32",
        "AreaSearchTask : SearchTask | SearchArea:AbstractGeometry ViewAngleList:Wedge[]",
        "CameraAction : PayloadAction | HorizontalFieldOfView:real32",
        "CameraConfiguration : PayloadConfiguration | SupportedWavelengthBand:WavelengthBand=EO "
        "FieldOfViewMode:FOVOperationMode MinHorizontalFieldOfView:real32 MaxHorizontalFieldOfView:real32 "
        "DiscreteHorizontalFieldOfViewList:real32[] VideoStreamHorizontalResolution:uint32 "
        "VideoStreamVerticalResolution:uint32",
        "GimballedPayloadState : PayloadState | PointingMode:GimbalPointingMode Azimuth:real32 Elevation:real32 "
        "Rotation:real32",
        "CameraState : GimballedPayloadState | HorizontalFieldOfView:real32 VerticalFieldOfView:real32 "
        "Footprint:Location3D[] Centerpoint:Location3D=null",
        "Circle : AbstractGeometry | CenterPoint:Location3D Radius:real32",
        "GimbalAngleAction : PayloadAction | Azimuth:real32 Elevation:real32 Rotation:real32",
        "GimbalConfiguration : PayloadConfiguration | SupportedPointingModes:GimbalPointingMode[] "
        "MinAzimuth:real32=-180 MaxAzimuth:real32=180 IsAzimuthClamped:bool MinElevation:real32=-180 "
        "MaxElevation:real32=180 IsElevationClamped:bool MinRotation:real32 MaxRotation:real32 "
        "IsRotationClamped:bool=true MaxAzimuthSlewRate:real32 MaxElevationSlewRate:real32 MaxRotationRate:real32 "
        "ContainedPayloadList:int64[]",
        "GimbalScanAction : PayloadAction | AzimuthSlewRate:real32 ElevationSlewRate:real32 StartAzimuth:real32 "
        "EndAzimuth:real32 StartElevation:real32 EndElevation:real32 Cycles:uint32",
        "GimbalStareAction : PayloadAction | Starepoint:Location3D Duration:int64",
        "GimbalState : PayloadState | PointingMode:GimbalPointingMode Azimuth:real32 Elevation:real32 "
        "Rotation:real32",
        "GoToWaypointAction : NavigationAction | WaypointNumber:int64",
        "KeepInZone : AbstractZone |",
        "KeepOutZone : AbstractZone | ZoneType:ZoneAvoidanceType=Physical",
        "LineSearchTask : SearchTask | PointList:Location3D[] ViewAngleList:Wedge[] UseInertialViewAngles:bool",
        "NavigationAction : VehicleAction |",
        "LoiterAction : NavigationAction | LoiterType:LoiterType=VehicleDefault Radius:real32 Axis:real32 "
        "Length:real32 Direction:LoiterDirection=VehicleDefault Duration:int64 Airspeed:real32 Location:Location3D",
        "LoiterTask : Task | DesiredAction:LoiterAction",
        "Waypoint : Location3D | Number:int64 NextWaypoint:int64 Speed:real32 SpeedType:SpeedType ClimbRate:real32 "
        "TurnType:TurnType=TurnShort VehicleActionList:VehicleAction[] ContingencyWaypointA:int64 "
        "ContingencyWaypointB:int64 AssociatedTasks:int64[]",
        "MissionCommand : VehicleActionCommand | WaypointList:Waypoint[] FirstWaypoint:int64",
        "MustFlyTask : Task | Position:Location3D UseAltitude:bool=true",
        "OperatorSignal | Signals:KeyValuePair[]",
        "OperatingRegion | ID:int64 KeepInAreas:int64[] KeepOutAreas:int64[]",
        "AutomationRequest | EntityList:int64[] TaskList:int64[] TaskRelationships:string OperatingRegion:int64 "
        "RedoAllTasks:bool",
        "PointSearchTask : SearchTask | SearchLocation:Location3D StandoffDistance:real32 ViewAngleList:Wedge[]",
        "Polygon : AbstractGeometry | BoundaryPoints:Location3D[]",
        "Rectangle : AbstractGeometry | CenterPoint:Location3D Width:real32 Height:real32 Rotation:real32",
        "RemoveTasks | TaskList:int64[]",
        "ServiceStatus | PercentComplete:real32 Info:KeyValuePair[] StatusType:ServiceStatusType",
        "SessionStatus | State:SimulationStatusType StartTime:int64 ScenarioTime:int64 RealTimeMultiple:real32 "
        "Parameters:KeyValuePair[]",
        "VehicleActionCommand | CommandID:int64 VehicleID:int64 VehicleActionList:VehicleAction[] "
        "Status:CommandStatusType",
        "VideoStreamAction : VehicleAction | VideoStreamID:int32 ActiveSensor:int32",
        "VideoStreamConfiguration : PayloadConfiguration | AvailableSensorList:int64[]",
        "VideoStreamState : PayloadState | ActiveSensor:int64",
        "AutomationResponse | MissionCommandList:MissionCommand[] VehicleCommandList:VehicleActionCommand[] "
        "Info:KeyValuePair[]",
        "RemoveZones | ZoneList:int64[]",
        "RemoveEntities | EntityList:int64[]",
        "FlightDirectorAction : NavigationAction | Speed:real32 SpeedType:SpeedType=Airspeed Heading:real32 "
        "Altitude:real32 AltitudeType:AltitudeType=MSL ClimbRate:real32",
        "WeatherReport | Area:AbstractZone=null WindSpeed:real32 WindDirection:real32 Visibility:real32 "
        "CloudCeiling:real32 CloudCoverage:real32",
        "FollowPathCommand : VehicleActionCommand | FirstWaypoint:int64 WaypointList:PathWaypoint[] "
        "StartTime:int64 StopTime:int64 RepeatMode:TravelMode=SinglePass",
        "PathWaypoint : Waypoint | PauseTime:int64",
        "StopMovementAction : VehicleAction | Location:Location3D=null",
        "WaypointTransfer | EntityID:int64 Waypoints:Waypoint[] TransferMode:WaypointTransferMode=AddWaypoints",
        "PayloadStowAction | PayloadID:int64",
    },
};

// IMPACT 14: its types refer to CMASI's by name (a name not defined here
// is CMASI's; "CMASI/Name" says so outright).
const SeriesText kImpact = {
    "IMPACT",
    "afrl.impact",
    14,
    {
        "AreaSearchPattern Spiral Sector Sweep",
        "PowerPlant Gasoline JP5 JP8 FuelCell Hybrid Electric",
        "AreaActionOptions Created Destroyed Modified",
        "ImpactPayloadType Unknown EO FLIR MWIR LFIR Track Tag Megaphone Siren SearchLight FiftyCal M240B Flashbang "
        "TearGas Taser HeatBeam SEGM CommRelay GMTI LaserDesignator LWIR",
    },
    {
        "PowerConfiguration : PayloadConfiguration | NominalPowerConfiguration:PowerPlant=Gasoline",
        "RadioConfiguration : PayloadConfiguration | Range:real32=1500 RallyPoint:Location3D=null Timeout:int64=120000",
        "RadioTowerConfiguration : EntityConfiguration | Position:Location3D Range:real32=1500 Enabled:bool=true",
        "RadioState : PayloadState | Enabled:bool=true InRange:bool",
        "RadioTowerState : EntityState | Enabled:bool=true",
        "ImpactPayloadConfiguration : PayloadConfiguration | AvailablePayloads:ImpactPayloadType[]",
        "DeployImpactPayload : VehicleAction | VehicleID:int64 DeployedPayload:ImpactPayloadType TargetEntityID:int64",
        "PowerPlantState : PayloadState | ActivePowerPlant:PowerPlant=Gasoline",
        "BatchRoutePlanRequest | RequestID:int64 Vehicles:int64[] TaskList:int64[] OperatingRegion:int64 "
        "ComputeTaskToTaskTiming:bool ComputeInterTaskToTaskTiming:bool InterTaskPercentage:real32[]",
        "BatchRoutePlanResponse | ResponseID:int64 VehicleTiming:TaskTimingPair[]",
        "TaskTimingPair | VehicleID:int64 InitialTaskID:int64 InitialTaskPercentage:real32 DestinationTaskID:int64 "
        "TimeToGo:int64",
        "BatchSummaryRequest | RequestID:int64 Vehicles:int64[] TaskList:int64[] TaskRelationships:string "
        "InterTaskPercentage:real32[] OperatingRegion:int64",
        "BatchSummaryResponse | ResponseID:int64 Summaries:TaskSummary[]",
        "TaskSummary | TaskID:int64 PerformingVehicles:VehicleSummary[] BestEffort:real32=100",
        "VehicleSummary | VehicleID:int64 DestinationTaskID:int64 InitialTaskID:int64 InitialTaskPercentage:real32 "
        "EstimateTimeToTaskPercentage:int64 TimeToArrive:int64 TimeOnTask:int64 EnergyRemaining:real32 "
        "BeyondCommRange:bool ConflictsWithROZ:bool ROZIDs:int64[] WaypointList:Waypoint[] FirstWaypoint:int64",
        "SpeedAltPair | VehicleID:int64 TaskID:int64 Speed:real32 Altitude:real32 AltitudeType:AltitudeType=AGL",
        "ImpactAutomationRequest | RequestID:int64 TrialRequest:AutomationRequest "
        "OverridePlanningConditions:SpeedAltPair[] PlayID:int64 SolutionID:int64 Sandbox:bool",
        "ImpactAutomationResponse | ResponseID:int64 TrialResponse:AutomationResponse PlayID:int64 SolutionID:int64 "
        "Sandbox:bool Summaries:TaskSummary[]",
        "PointOfInterest | PointID:int64 Location:Location3D PointAction:AreaActionOptions=Created PointLabel:string "
        "BackgroundBehaviorPoint:bool",
        "LineOfInterest | LineID:int64 Line:Location3D[] LineAction:AreaActionOptions=Created LineLabel:string "
        "BackgroundBehaviorLine:bool",
        "AreaOfInterest | AreaID:int64 Area:AbstractGeometry AreaAction:AreaActionOptions=Created AreaLabel:string "
        "BackgroundBehaviorArea:bool",
        "ImpactPointSearchTask : SearchTask | SearchLocationID:int64 SearchLocation:Location3D=null "
        "StandoffDistance:real32 ViewAngleList:Wedge[] DesiredAction:LoiterAction=null",
        "PatternSearchTask : SearchTask | SearchLocationID:int64 SearchLocation:Location3D=null "
        "Pattern:AreaSearchPattern=Spiral Extent:real32",
        "AngledAreaSearchTask : SearchTask | SearchAreaID:int64 SweepAngle:real32 StartPoint:Location3D=null",
        "ImpactLineSearchTask : SearchTask | LineID:int64 ViewAngleList:Wedge[] UseInertialViewAngles:bool",
        "WatchTask : SearchTask | WatchedEntityID:int64",
        "MultiVehicleWatchTask : SearchTask | WatchedEntityID:int64 NumberVehicles:byte=1",
        "CommRelayTask : Task | SupportedEntityID:int64 DestinationLocation:CMASI/Location3D=null TowerID:int64",
        "CordonTask : Task | CordonLocation:CMASI/Location3D StandoffDistance:real32=100",
        "BlockadeTask : Task | BlockedEntityID:int64 StandoffDistance:real32 NumberVehicles:byte=1 "
        "ProtectedLocation:CMASI/Location3D=null",
        "EscortTask : SearchTask | SupportedEntityID:int64 RouteID:int64 PrescribedWaypoints:CMASI/Waypoint[] "
        "StandoffDistance:real32=100",
        "ConfigurationRequest | VehicleID:int64[]",
        "WaterReport | Area:AbstractGeometry CurrentSpeed:real32 CurrentDirection:real32 WaveDirection:real32 "
        "WaveHeight:real32",
        "WaterZone : CMASI/AbstractZone |",
        "PayloadDropTask : Task | DropLocation:Location3D BDALocation:Location3D",
    },
};

// UxAS's own task series (UXTASK 7, package uxas.messages.task): the three
// structs a planner on the bus needs, at their MDM type numbers ("@N").
const SeriesText kUxTask = {
    "UXTASK",
    "uxas.messages.task",
    7,
    {},
    {
        "@3 PlanningState | EntityID:int64 PlanningPosition:CMASI/Location3D PlanningHeading:real32",
        "@8 UniqueAutomationRequest | RequestID:int64 OriginalRequest:CMASI/AutomationRequest SandBoxRequest:bool "
        "PlanningStates:PlanningState[]",
        "@9 UniqueAutomationResponse | ResponseID:int64 OriginalResponse:CMASI/AutomationResponse "
        "FinalStates:PlanningState[]",
    },
};

// SoI's TemporalAutomationRequest (an AutomationRequest whose
// TaskRelationships may use the timing operators), in a series of
// spaplan's own: no public MDM defines it, so its layout is the fields its
// message files carry, a Label and then AutomationRequest's
// (docs/formats.md, "LMCP on the wire"). Series "TEMPORAL", version 1.
const SeriesText kTemporal = {
    "TEMPORAL",
    "spaplan.temporal",
    1,
    {},
    {
        "TemporalAutomationRequest | Label:string EntityList:int64[] TaskList:int64[] TaskRelationships:string "
        "OperatingRegion:int64 RedoAllTasks:bool",
    },
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

const std::map<std::string, Kind>& primitives() {
  static const std::map<std::string, Kind> m = {
      {"bool", Kind::Bool},     {"byte", Kind::Byte},     {"char", Kind::Char},     {"int16", Kind::Int16},
      {"uint16", Kind::UInt16}, {"int32", Kind::Int32},   {"uint32", Kind::UInt32}, {"int64", Kind::Int64},
      {"real32", Kind::Real32}, {"real64", Kind::Real64}, {"string", Kind::String},
  };
  return m;
}

struct Series {
  std::string name;
  std::uint64_t id = 0;
  std::map<std::string, std::unique_ptr<EnumDef>> enums;
  std::vector<std::unique_ptr<TypeDef>> types;  // in type id order
  std::map<std::string, TypeDef*> by_name;
  std::map<std::uint32_t, TypeDef*> by_type;
};

// Builds a series from its text; a mistake in the table is a bug, so it
// throws std::logic_error (caught by every test that touches the codec).
std::unique_ptr<Series> build(const SeriesText& t, const std::vector<const Series*>& deps) {
  auto s = std::make_unique<Series>();
  s->name = t.name;
  s->id = series_id(t.name);
  for (const char* line : t.enums) {
    auto w = words(line);
    auto e = std::make_unique<EnumDef>();
    e->name = w.at(0);
    std::int32_t next = 0;
    for (std::size_t k = 1; k < w.size(); ++k) {
      const auto eq = w[k].find('=');
      if (eq != std::string::npos) next = std::stoi(w[k].substr(eq + 1));
      e->entries.emplace_back(w[k].substr(0, eq), next++);
    }
    s->enums[e->name] = std::move(e);
  }
  std::vector<std::string> parents;
  for (std::size_t k = 0; k < t.structs.size(); ++k) {
    auto w = words(t.structs[k]);
    auto d = std::make_unique<TypeDef>();
    d->series = t.name;
    d->series_id = s->id;
    d->version = t.version;
    // Type numbers count from 1 in list order, or are given ("@8 Name").
    std::size_t i = 0;
    d->type = s->types.empty() ? 1 : s->types.back()->type + 1;
    if (w.at(0).size() > 1 && w[0][0] == '@') {
      d->type = static_cast<std::uint32_t>(std::stoul(w[0].substr(1)));
      if (!s->types.empty() && d->type <= s->types.back()->type)
        throw std::logic_error(fmt::format("LMCP schema: type numbers of {} must increase", t.name));
      ++i;
    }
    d->name = w.at(i++);
    std::string parent;
    if (w.at(i) == ":") {
      parent = w.at(i + 1);
      i += 2;
    }
    if (w.at(i++) != "|") throw std::logic_error(fmt::format("LMCP schema: bad line for {}", d->name));
    for (; i < w.size(); ++i) {
      FieldDef f;
      const auto colon = w[i].find(':');
      f.name = w[i].substr(0, colon);
      std::string type = w[i].substr(colon + 1);
      if (const auto eq = type.find('='); eq != std::string::npos) {
        f.default_text = type.substr(eq + 1);
        type = type.substr(0, eq);
      }
      if (type.size() > 2 && type.compare(type.size() - 2, 2, "[]") == 0) {
        f.array = true;
        type.resize(type.size() - 2);
      }
      f.ref = type;
      d->own.push_back(std::move(f));
    }
    parents.push_back(parent);
    s->by_name[d->name] = d.get();
    s->by_type[d->type] = d.get();
    s->types.push_back(std::move(d));
  }
  // Resolve names (here first, then in the series this one builds on),
  // then lay out the inherited fields.
  std::vector<const Series*> scope{s.get()};
  scope.insert(scope.end(), deps.begin(), deps.end());
  // "Name" or "SERIES/Name" -> the series to search and the bare name.
  auto split = [](const std::string& ref) {
    const auto slash = ref.find('/');
    return slash == std::string::npos ? std::pair{std::string(), ref} : std::pair{ref.substr(0, slash), ref.substr(slash + 1)};
  };
  auto struct_named = [&](const std::string& ref) -> const TypeDef* {
    const auto [series, name] = split(ref);
    for (const Series* x : scope)
      if (series.empty() || x->name == series)
        if (auto it = x->by_name.find(name); it != x->by_name.end()) return it->second;
    return nullptr;
  };
  auto enum_named = [&](const std::string& ref) -> const EnumDef* {
    const auto [series, name] = split(ref);
    for (const Series* x : scope)
      if (series.empty() || x->name == series)
        if (auto it = x->enums.find(name); it != x->enums.end()) return it->second.get();
    return nullptr;
  };
  for (std::size_t k = 0; k < s->types.size(); ++k) {
    TypeDef& d = *s->types[k];
    if (!parents[k].empty()) {
      d.parent = struct_named(parents[k]);
      if (!d.parent) throw std::logic_error(fmt::format("LMCP schema: {} extends unknown {}", d.name, parents[k]));
    }
    for (FieldDef& f : d.own) {
      if (auto p = primitives().find(f.ref); p != primitives().end()) {
        f.kind = p->second;
      } else if (const EnumDef* e = enum_named(f.ref)) {
        f.kind = Kind::Enum;
        f.en = e;
      } else if (const TypeDef* o = struct_named(f.ref)) {
        f.kind = Kind::Object;
        f.object = o;
        f.null_default = f.default_text == "null";
        f.default_text.clear();
      } else {
        throw std::logic_error(fmt::format("LMCP schema: {}.{} has unknown type {}", d.name, f.name, f.ref));
      }
    }
  }
  for (auto& d : s->types) {
    std::vector<const TypeDef*> chain;
    for (const TypeDef* p = d.get(); p; p = p->parent) chain.insert(chain.begin(), p);
    for (const TypeDef* p : chain)
      for (const FieldDef& f : p->own) d->fields.push_back(&f);
  }
  return s;
}

const std::vector<std::unique_ptr<Series>>& all_series() {
  static const std::vector<std::unique_ptr<Series>> all = [] {
    std::vector<std::unique_ptr<Series>> v;
    v.push_back(build(kCmasi, {}));
    v.push_back(build(kImpact, {v.front().get()}));
    v.push_back(build(kUxTask, {v.front().get()}));
    v.push_back(build(kTemporal, {}));
    return v;
  }();
  return all;
}

const char* package_of(const std::string& series) {
  for (const SeriesText* t : {&kCmasi, &kImpact, &kUxTask, &kTemporal})
    if (series == t->name) return t->package;
  return "";
}

}  // namespace

const std::string* EnumDef::name_of(std::int32_t v) const {
  for (const auto& [n, x] : entries)
    if (x == v) return &n;
  return nullptr;
}

bool EnumDef::value_of(const std::string& n, std::int32_t& v) const {
  for (const auto& [entry, x] : entries) {
    if (entry == n) {
      v = x;
      return true;
    }
  }
  return false;
}

bool TypeDef::is_a(const TypeDef* base) const {
  for (const TypeDef* p = this; p; p = p->parent)
    if (p == base) return true;
  return false;
}

std::string TypeDef::full_name() const { return fmt::format("{}.{}", package_of(series), name); }

const TypeDef* find(std::uint64_t id, std::uint32_t type) {
  for (const auto& s : all_series()) {
    if (s->id != id) continue;
    if (auto it = s->by_type.find(type); it != s->by_type.end()) return it->second;
  }
  return nullptr;
}

const TypeDef* find(const std::string& series, const std::string& name) {
  for (const auto& s : all_series()) {
    if (s->name != series) continue;
    auto it = s->by_name.find(name);
    if (it != s->by_name.end()) return it->second;
  }
  return nullptr;
}

std::vector<std::string> names(const std::string& series) {
  std::vector<std::string> out;
  for (const auto& s : all_series())
    if (s->name == series)
      for (const auto& t : s->types) out.push_back(t->name);
  return out;
}

std::uint64_t series_id(const std::string& name) {
  std::uint64_t id = 0;
  for (std::size_t k = 0; k < 8; ++k) id = (id << 8) | (k < name.size() ? static_cast<unsigned char>(name[k]) : 0U);
  return id;
}

std::string series_name(std::uint64_t id) {
  std::string out;
  for (int k = 7; k >= 0; --k) {
    const auto c = static_cast<unsigned char>((id >> (8 * k)) & 0xff);
    if (c == 0) continue;
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  return out;
}

}  // namespace spaplan::interop::lmcp::schema
