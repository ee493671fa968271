// Vehicles, tasks and geometry of a mission, and the scenario file format.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spaplan::mission {

struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point&, const Point&) = default;
};

double distance(Point a, Point b);

// Fixed-wing power model P(v) = a v^3 + b / v (watts, v in m/s); see
// docs/formats.md for the defaults.
struct PowerModel {
  double a = 0.01;
  double b = 4000.0;
};

struct Vehicle {
  std::string id;
  Point position;
  double speed = 20;      // nominal m/s
  double min_speed = 0;   // defaults to speed
  double max_speed = 0;   // defaults to speed
  double start_time = 0;  // s
  std::optional<double> heading;  // degrees, clockwise from north (UxAS)
  double max_bank = 30;   // degrees, for the turn radius
  double altitude = 0;    // m, carried through to UxAS output
  PowerModel power;
};

enum class TaskKind { Point, Line, Area, Loiter };

struct Task {
  std::string id;
  TaskKind kind = TaskKind::Point;
  Point position;                 // point, loiter
  std::vector<Point> path;        // line: polyline
  std::vector<Point> polygon;     // area
  double swath = 0;               // area sweep width, m
  double radius = 0;              // loiter radius, m
  std::optional<double> duration; // s; derived from geometry when absent
  std::vector<std::string> vehicles;  // eligible vehicles; empty = all
};

// A polygon the vehicles must not enter (padding already applied or not, see
// Scenario::zone_padding).
struct Zone {
  std::string id;
  std::vector<Point> polygon;
};

enum class CostKind { Cumulative, Minmax };
enum class DotSemantics { Completion, Assignment };
// How vehicles travel between tasks: straight lines; shortest paths around
// the keep-out zones (a visibility graph); or, in addition, Dubins paths
// (turns at the vehicle's turn radius) on legs whose both ends have a
// heading. Auto: visibility when there are keep-out zones, else euclid.
enum class TravelModel { Auto, Euclid, Visibility, Dubins };

const char* to_string(CostKind);
const char* to_string(DotSemantics);
const char* to_string(TravelModel);
const char* to_string(TaskKind);
// The inverses of to_string (the words of the file format and the CLI);
// nullopt for any other word.
std::optional<CostKind> cost_kind_from_string(const std::string&);
std::optional<DotSemantics> dot_from_string(const std::string&);
std::optional<TravelModel> travel_from_string(const std::string&);

struct Scenario {
  std::string name;
  std::vector<Vehicle> vehicles;
  std::vector<Task> tasks;
  std::string spec;
  CostKind objective = CostKind::Cumulative;
  DotSemantics dot = DotSemantics::Completion;
  std::vector<Zone> keep_out;
  double zone_padding = 0;
  TravelModel travel = TravelModel::Auto;
  // Geodetic origin of the local frame when the scenario came from UxAS.
  std::optional<double> origin_lat;
  std::optional<double> origin_lon;
  double origin_alt = 0;
};

// Bad input: a message naming the place (a JSON path such as
// `tasks[2].position`, or a file and element) and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what);
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// Reads and validates a scenario (JSON). Throws InputError.
Scenario read_scenario_file(const std::string& path);
Scenario parse_scenario_json(const std::string& text, const std::string& source = "scenario");
std::string write_scenario_json(const Scenario& s);

// Semantic checks shared by every reader: unique ids, finite non-negative
// numbers, speeds > 0, min <= speed <= max, eligible vehicles exist.
void validate(const Scenario& s);

}  // namespace spaplan::mission
