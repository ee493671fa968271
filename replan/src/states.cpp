// Vehicle states files (docs/formats.md, "Replanning"):
//   {"vehicles": [{"id": "v1", "position": [x, y], "time": 250, "heading": 90},
//                 {"id": "v3", "lost": true}]}
// Strict like the scenario and plan readers: unknown keys, duplicate ids
// and malformed values are errors naming the file and the JSON path.
#include <fmt/format.h>

#include <unordered_map>

#include "spaplan/mission/json_input.hpp"
#include "spaplan/replan/replan.hpp"

namespace spaplan::replan {

namespace ji = mission::json_input;
using nlohmann::json;

namespace {

const ji::Keys kTopKeys = {"vehicles"};
const ji::Keys kStateKeys = {"id", "position", "time", "heading", "lost"};

States from_json(const json& j, const std::string& source) {
  ji::as_document(j, "vehicle states", kTopKeys);
  States s;
  s.source = source;
  const json& list = ji::as_array(ji::require(j, "", "vehicles"), "vehicles");
  std::unordered_map<std::string, std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = ji::element("vehicles", i);
    const json& o = ji::as_object(list[i], path, kStateKeys);
    VehicleState v;
    v.where = path;
    const std::string id_path = ji::member(path, "id");
    const json& id = ji::require(o, path, "id");
    if (!id.is_string() || id.get_ref<const std::string&>().empty())
      ji::fail(id_path, fmt::format("expected a vehicle id, got {}", ji::describe(id)));
    v.id = id.get<std::string>();
    auto [it, fresh] = seen.emplace(v.id, id_path);
    if (!fresh) ji::fail(id_path, fmt::format("duplicate id {} (also {})", ji::quote(v.id), it->second));
    if (const json* x = ji::find(o, "position")) v.position = ji::get_point(*x, ji::member(path, "position"));
    ji::read_number(o, path, "time", ji::kNonNegative, v.time);
    ji::read_number(o, path, "heading", ji::kFinite, v.heading);
    if (const json* x = ji::find(o, "lost")) v.lost = ji::get_bool(*x, ji::member(path, "lost"));
    if (!v.lost && !v.position && !v.time && !v.heading)
      ji::fail(path, "expected \"position\", \"time\", \"heading\" or \"lost\": true (a state with none says nothing)");
    s.vehicles.push_back(std::move(v));
  }
  return s;
}

}  // namespace

States parse_states_json(const std::string& text, const std::string& source) {
  const json j = ji::parse_text(text, source, true);
  try {
    return from_json(j, source);
  } catch (const mission::InputError& e) {
    throw ji::in_source(e, source);
  }
}

States read_states_file(const std::string& path) {
  return parse_states_json(ji::read_file(path, "vehicle states"), path);
}

}  // namespace spaplan::replan
