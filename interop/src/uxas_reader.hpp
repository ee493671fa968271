// The message reader of the UxAS import: records of what the messages say
// (geodetic, before the local frame is known) and the Reader that collects
// them (uxas_messages.cpp) and builds the scenario (uxas_import.cpp).
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/interop/uxas.hpp"
#include "uxas_records.hpp"

namespace spaplan::interop::detail {

inline std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += sep;
    out += s;
  }
  return out;
}

inline std::string join_ids(const std::vector<long long>& ids) {
  std::vector<std::string> s;
  for (long long id : ids) s.push_back(std::to_string(id));
  return join(s);
}

inline std::string plural(std::size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// ------------------------------------------------------------ records

struct VehicleConfig {
  std::string where;
  double speed = 0;
  std::optional<double> min, max, bank, altitude;
  bool vehicle = true;  // Air/Ground/SurfaceVehicleConfiguration (not a bare EntityConfiguration)
};

struct ZoneRec {
  std::string where;
  Shape boundary;
  double padding = 0;
  std::vector<long long> affected;
  double start = 0, end = 0;
};

struct RegionRec {
  std::string where;
  std::vector<long long> keep_in, keep_out;
};

struct RequestRec {
  std::string where;
  std::string file;
  std::vector<long long> entities, tasks;
  std::string relationships;
  std::string relationships_where;
  std::optional<long long> region;
};

// ------------------------------------------------------------ reading

class Reader {
 public:
  explicit Reader(const ImportOptions& o) : o_(o) {}
  void read(const xml::File& f);
  ImportResult build(const std::string& dir, const std::string& name);
  void set_config(UxasConfig c) { cfg_ = std::move(c); }

 private:
  void warn(std::string w) { warnings_.push_back(std::move(w)); }
  template <class Map, class Rec>
  void store(Map& map, long long id, Rec rec, const char* what);

  void vehicle_config(const xml::File& f, pugi::xml_node n);
  void vehicle_state(const xml::File& f, pugi::xml_node n);
  void task(const xml::File& f, pugi::xml_node n);
  void zone(const xml::File& f, pugi::xml_node n, bool keep_out);
  void region(const xml::File& f, pugi::xml_node n);
  void request(const xml::File& f, pugi::xml_node n);
  const RequestRec* choose_request(const std::string& dir);
  std::vector<long long> select_tasks(const RequestRec* req);
  std::vector<long long> select_vehicles(const RequestRec* req, const std::string& dir);
  void check_relationships(const RequestRec& req, const std::vector<mission::Task>& tasks);
  std::vector<long long> add_zones(mission::Scenario& s, const RequestRec* req, const LocalFrame& frame,
                                   const std::vector<long long>& entity_ids);
  void place_tasks(mission::Scenario& s, const LocalFrame& frame, const std::vector<long long>& entity_ids,
                   const std::vector<long long>& task_ids, const std::vector<long long>& in_ids);

  ImportOptions o_;
  UxasConfig cfg_;
  Interests interests_;
  std::map<long long, EntityPos> towers_;  // RadioTowerConfiguration positions
  std::vector<std::string> warnings_;
  std::map<long long, VehicleConfig> configs_;
  std::map<long long, EntityPos> states_;  // every entity state: vehicles, targets, towers
  std::map<long long, TaskRec> tasks_;
  std::map<long long, ZoneRec> keep_out_, keep_in_;
  std::map<long long, RegionRec> regions_;
  std::vector<RequestRec> requests_;
  std::map<std::string, int> unknown_;
  std::map<long long, std::string> unsupported_tasks_;  // TaskID -> "Type at where"
};

// A later message with the same id replaces an earlier one (UxAS keeps the
// latest), with a warning since it is usually a copy-paste slip.
template <class Map, class Rec>
void Reader::store(Map& map, long long id, Rec rec, const char* what) {
  auto it = map.find(id);
  if (it != map.end()) {
    warn(fmt::format("{} {} is defined twice ({} and {}); using the later one", what, id, it->second.where, rec.where));
    it->second = std::move(rec);
  } else {
    map.emplace(id, std::move(rec));
  }
}

}  // namespace spaplan::interop::detail
