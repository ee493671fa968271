// The parts of a UxAS message folder import: geodetic records read from the
// messages (uxas_import.cpp), the field readers they share
// (uxas_fields.cpp), the task readers and the resolution of what tasks name
// by id (uxas_tasks.cpp) and the UxAS configuration file (uxas_cfg.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planar.hpp"
#include "spaplan/interop/geodesy.hpp"
#include "spaplan/mission/scenario.hpp"
#include "xml_util.hpp"

namespace spaplan::interop::detail {

struct Geo {
  LatLon at;
  std::optional<double> alt;
};

struct Shape {
  enum Kind { Polygon, Rectangle, Circle } kind = Polygon;
  std::vector<LatLon> points;
  LatLon centre;
  double width = 0, height = 0, rotation = 0, radius = 0;
};

// A task as read, before the ids it names (points, lines and areas of
// interest, watched or escorted entities) are resolved.
struct TaskRec {
  std::string where;
  std::string type;
  mission::TaskKind kind = mission::TaskKind::Point;
  std::vector<LatLon> points;  // point/loiter: one; line: the polyline
  Shape area;
  double radius = 0;
  std::optional<double> duration;
  std::vector<long long> eligible;
  bool view_constraints = false;  // standoff or view angles (not modelled)
  // What the task names by id; resolved by resolve_tasks.
  std::optional<long long> point_ref, line_ref, area_ref, entity_ref, tower_ref;
  // PatternSearchTask: the disc swept is Extent + 0.55 swath around the point.
  std::optional<double> pattern_extent;
  std::string pattern;
  // Notes for the warning of a simplified model (moving targets...).
  std::string simplification;
  double standoff = 0;  // escort: metres ahead (+) or behind (-) the entity
  // Blockade and multi-vehicle watch: vehicles UxAS sends.
  long long number_vehicles = 1;
};

struct EntityPos {
  std::string where;
  Geo position;
  std::optional<double> heading;
  bool vehicle = false;  // an Air/Ground/SurfaceVehicleState
};

// The named geometry that IMPACT tasks refer to by id.
struct Interests {
  std::map<long long, std::pair<std::string, Geo>> points;                 // PointOfInterest
  std::map<long long, std::pair<std::string, std::vector<LatLon>>> lines;  // LineOfInterest
  std::map<long long, std::pair<std::string, Shape>> areas;                // AreaOfInterest
};

// ---- fields (uxas_fields.cpp)
Geo read_location(const xml::File& f, pugi::xml_node loc);
// An object-typed field holding a Location3D (<SearchLocation><Location3D>).
Geo location_field(const xml::File& f, pugi::xml_node parent, const char* name);
// A list field of Location3D elements (<PointList>, <Line>).
std::vector<LatLon> location_list(const xml::File& f, pugi::xml_node list);
double positive(const xml::File& f, pugi::xml_node parent, const char* name, const char* what);
std::optional<double> non_negative(const xml::File& f, pugi::xml_node parent, const char* name);
Shape read_shape(const xml::File& f, pugi::xml_node parent, const char* field);
planar::Ring to_ring(const Shape& s, const LocalFrame& frame, int sides, bool cover);
// True when the optional object field holds an element (<SearchLocation/>
// counts as absent, as in the UxAS examples).
bool has_object(pugi::xml_node parent, const char* name);

// ---- tasks (uxas_tasks.cpp)
bool is_task_type(const std::string& type);
const char* supported_task_types();
// Reads one task message; warnings (Required false, ...) go to `warn`.
TaskRec read_task(const xml::File& f, pugi::xml_node n, std::vector<std::string>& warnings);
// Reads PointOfInterest, LineOfInterest and AreaOfInterest; false for other types.
bool read_interest(const xml::File& f, pugi::xml_node n, Interests& into, std::vector<std::string>& warnings);
// Fills in the geometry that tasks name by id (throws InputError naming the
// task when the id is not defined) and warns once per simplified model.
void resolve_task(long long id, TaskRec& t, const Interests& in, const std::map<long long, EntityPos>& entities,
                  double swath, std::vector<std::string>& warnings);

// ---- the UxAS configuration file (uxas_cfg.cpp)
struct UxasConfig {
  std::string file;  // "" when none was found
  std::optional<mission::CostKind> objective;
  std::optional<long long> number_nodes_maximum;
  std::string assignment_where;  // where the AssignmentTreeBranchBoundService is
  // SendMessagesService: message file name -> SendTime_ms, latest listing.
  std::map<std::string, long long> send_times;
};
bool is_uxas_cfg(const xml::File& f);
// `cfg`: a file, "none" (use nothing), or "" (look beside the folder).
UxasConfig load_uxas_config(const std::string& dir, const std::string& cfg, std::vector<std::string>& warnings);

}  // namespace spaplan::interop::detail
