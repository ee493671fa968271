// Field readers shared by the UxAS message readers: locations, shapes and
// numbers, each failing with the file, line:column and element path.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "uxas_records.hpp"

namespace spaplan::interop::detail {

using mission::Point;
using xml::File;

Geo read_location(const File& f, pugi::xml_node loc) {
  if (std::string(loc.name()) != "Location3D") f.fail(loc, "expected a <Location3D>");
  const double lat = f.number(loc, "Latitude");
  if (lat < -90 || lat > 90) f.fail(f.require(loc, "Latitude"), fmt::format("expected a latitude from -90 to 90 degrees, got {}", lat));
  const double lon = f.number(loc, "Longitude");
  if (lon < -180 || lon > 180) {
    f.fail(f.require(loc, "Longitude"), fmt::format("expected a longitude from -180 to 180 degrees, got {}", lon));
  }
  return {{lat, lon}, f.optional_number(loc, "Altitude")};
}

// An object-typed field holding a Location3D (<SearchLocation><Location3D>).
Geo location_field(const File& f, pugi::xml_node parent, const char* name) {
  return read_location(f, f.object(f.require(parent, name)));
}

double positive(const File& f, pugi::xml_node parent, const char* name, const char* what) {
  const double v = f.number(parent, name);
  if (!(v > 0)) f.fail(f.require(parent, name), fmt::format("expected {} above 0, got {}", what, v));
  return v;
}

std::optional<double> non_negative(const File& f, pugi::xml_node parent, const char* name) {
  auto v = f.optional_number(parent, name);
  if (v && *v < 0) f.fail(f.require(parent, name), fmt::format("expected a value of at least 0, got {}", *v));
  return v;
}

Shape read_shape(const File& f, pugi::xml_node parent, const char* field) {
  const pugi::xml_node g = f.object(f.require(parent, field));
  const std::string type = g.name();
  Shape s;
  if (type == "Polygon") {
    s.kind = Shape::Polygon;
    const pugi::xml_node list = f.require(g, "BoundaryPoints");
    for (pugi::xml_node c : list.children())
      if (c.type() == pugi::node_element) s.points.push_back(read_location(f, c).at);
    // Closed rings (last point = first) are common; count distinct corners.
    std::vector<LatLon> distinct = s.points;
    if (distinct.size() > 1 && distinct.front().lat == distinct.back().lat && distinct.front().lon == distinct.back().lon)
      distinct.pop_back();
    if (distinct.size() < 3) f.fail(list, fmt::format("expected at least 3 boundary points, got {}", distinct.size()));
  } else if (type == "Rectangle") {
    s.kind = Shape::Rectangle;
    s.centre = location_field(f, g, "CenterPoint").at;
    s.width = positive(f, g, "Width", "a width in metres");
    s.height = positive(f, g, "Height", "a height in metres");
    s.rotation = f.optional_number(g, "Rotation").value_or(0);
  } else if (type == "Circle") {
    s.kind = Shape::Circle;
    s.centre = location_field(f, g, "CenterPoint").at;
    s.radius = positive(f, g, "Radius", "a radius in metres");
  } else {
    f.fail(g, "unsupported geometry (expected Polygon, Rectangle or Circle)");
  }
  return s;
}

// The shape in local metres. Rectangles: Width east-west and Height
// north-south before the Rotation (degrees clockwise, from north towards
// east). Circles: a regular polygon, circumscribed when `cover` (so a
// keep-out polygon contains the whole circle), else inscribed.
planar::Ring to_ring(const Shape& s, const LocalFrame& frame, int sides, bool cover) {
  planar::Ring r;
  switch (s.kind) {
    case Shape::Polygon:
      for (const LatLon& g : s.points) r.push_back(frame.to_local(g));
      break;
    case Shape::Rectangle: {
      const Point c = frame.to_local(s.centre);
      const double th = s.rotation * std::numbers::pi / 180;
      const double hw = s.width / 2, hh = s.height / 2;
      for (auto [e, n] : {std::pair{-hw, -hh}, std::pair{hw, -hh}, std::pair{hw, hh}, std::pair{-hw, hh}}) {
        r.push_back({c.x + e * std::cos(th) + n * std::sin(th), c.y - e * std::sin(th) + n * std::cos(th)});
      }
      break;
    }
    case Shape::Circle: {
      const Point c = frame.to_local(s.centre);
      const double rr = cover ? s.radius / std::cos(std::numbers::pi / sides) : s.radius;
      for (int k = 0; k < sides; ++k) {
        const double a = 2 * std::numbers::pi * k / sides;
        r.push_back({c.x + rr * std::cos(a), c.y + rr * std::sin(a)});
      }
      break;
    }
  }
  return planar::clean(r);
}

std::vector<LatLon> location_list(const File& f, pugi::xml_node list) {
  std::vector<LatLon> out;
  for (pugi::xml_node c : list.children())
    if (c.type() == pugi::node_element) out.push_back(read_location(f, c).at);
  return out;
}

bool has_object(pugi::xml_node parent, const char* name) {
  const pugi::xml_node field = File::find(parent, name);
  if (!field) return false;
  for (pugi::xml_node c : field.children())
    if (c.type() == pugi::node_element) return true;
  return false;
}

}  // namespace spaplan::interop::detail
