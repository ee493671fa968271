// Importing a folder of UxAS (LMCP XML) messages as a scenario.
//
// The folder holds what a UxAS user sends: AirVehicleConfiguration and
// AirVehicleState per vehicle (or their Ground/Surface forms), the CMASI
// and IMPACT tasks of the OpenUxAS examples with the PointOfInterest,
// LineOfInterest and AreaOfInterest they name, zones (KeepOutZone,
// KeepInZone), OperatingRegion, and AutomationRequests or
// TemporalAutomationRequests (also inside a UniqueAutomationRequest's
// OriginalRequest or an ImpactAutomationRequest's TrialRequest); beside it,
// the UxAS configuration file. docs/formats.md, "UxAS messages", describes
// every field read and every choice made.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/mission/scenario.hpp"

namespace spaplan::interop {

// What to do with a task point (point or loiter position, end of a line)
// that lies inside a keep-out zone, where no travel can reach it.
enum class InsideZone {
  Move,   // move it to just outside the zone (and its padding), with a warning
  Error,  // refuse the folder
};

struct ImportOptions {
  // Sweep width of area searches, m. UxAS derives it from the camera
  // footprint, which this tool does not model.
  double area_swath = 500;
  // Sides of the polygon standing in for a circle.
  int circle_sides = 32;
  InsideZone inside_zone = InsideZone::Move;
  // The UxAS configuration file: "" finds `*cfg*.xml` (a <UxAS> element) in
  // the folder, or beside it for a MessagesToSend folder; "none" uses none;
  // else its path.
  std::string uxas_cfg;
  // Which automation request to plan when there are several: a file name
  // ("": the one the cfg sends last).
  std::string request;
};

struct ImportResult {
  mission::Scenario scenario;
  // One line each: skipped message types, ignored fields, moved points.
  std::vector<std::string> warnings;
  // The file holding the automation request ("" when there is none), for
  // messages about its TaskRelationships.
  std::string request_file;
  // The UxAS configuration used ("" when none), and its
  // AssignmentTreeBranchBoundService NumberNodesMaximum: UxAS stops its
  // search once that many nodes were visited and an assignment was found
  // (negative: never), which is spaplan's node limit (`--node-limit`).
  // The scenario file cannot hold it; `solve` applies it.
  std::string cfg_file;
  std::optional<long long> node_limit;
};

// Reads every *.xml file under `dir` (recursively, in sorted path order;
// UxAS configuration files, whose root is <UxAS>, are not messages). The
// scenario is named after the folder, or after its parent when the folder
// is a MessagesToSend (the OpenUxAS examples' layout).
// Throws mission::InputError naming the file, line:column and element path
// of malformed XML, missing required elements and bad values.
ImportResult import_uxas(const std::string& dir, const ImportOptions& options = {});

}  // namespace spaplan::interop
