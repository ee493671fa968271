#include "routing.hpp"

#include <fmt/format.h>

// GCC 12 reports a false "may be used uninitialized" inside Boost.Geometry
// 1.74's envelope strategy (a box filled in by its first expand) once it is
// inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <algorithm>
#include <bit>
#include <boost/geometry.hpp>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#ifdef SPAPLAN_HAVE_OMPL
#include <ompl/base/spaces/DubinsStateSpace.h>
#endif

namespace spaplan::mission {

namespace bg = boost::geometry;

namespace {

using BPoint = bg::model::d2::point_xy<double>;
using BPoly = bg::model::polygon<BPoint>;  // clockwise, closed
using BMulti = bg::model::multi_polygon<BPoly>;
using BLine = bg::model::linestring<BPoint>;
using BBox = bg::model::box<BPoint>;
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGravity = 9.80665;  // m/s^2

BPoly to_bpoly(const std::vector<Point>& outer, const std::vector<std::vector<Point>>& holes = {}) {
  BPoly poly;
  for (Point p : outer) bg::append(poly.outer(), BPoint(p.x, p.y));
  for (const auto& h : holes) {
    poly.inners().emplace_back();
    for (Point p : h) bg::append(poly.inners().back(), BPoint(p.x, p.y));
  }
  bg::correct(poly);  // orientation and closing point as the model expects
  return poly;
}

std::vector<Point> open_ring(const bg::model::ring<BPoint>& r) {
  std::vector<Point> out;
  for (const BPoint& p : r) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

}  // namespace

std::vector<PaddedZone> padded_zones(const Scenario& s) {
  std::vector<PaddedZone> out;
  for (const Zone& z : s.keep_out) {
    const BPoly poly = to_bpoly(z.polygon);
    if (s.zone_padding <= 0) {
      out.push_back({z.id, open_ring(poly.outer()), {}});
      continue;
    }
    // Round joins are drawn as chords of a circle; growing by d / cos(pi/n)
    // puts the chords' midpoints, the nearest points, at the padding.
    const double d = s.zone_padding / std::cos(std::numbers::pi / routing::kCirclePoints);
    BMulti grown;
    bg::buffer(poly, grown, bg::strategy::buffer::distance_symmetric<double>(d), bg::strategy::buffer::side_straight(),
               bg::strategy::buffer::join_round(routing::kCirclePoints), bg::strategy::buffer::end_round(routing::kCirclePoints),
               bg::strategy::buffer::point_circle(routing::kCirclePoints));
    for (const BPoly& g : grown) {
      PaddedZone pz{z.id, open_ring(g.outer()), {}};
      for (const auto& in : g.inners()) pz.holes.push_back(open_ring(in));
      out.push_back(std::move(pz));
    }
  }
  return out;
}

double turn_radius(double speed, double bank_deg) {
  return speed * speed / (kGravity * std::tan(bank_deg * std::numbers::pi / 180));
}

namespace routing {

std::size_t PointHash::operator()(Point p) const {
  // +0.0 for -0.0, which compares equal.
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v); };
  const std::uint64_t h = bits(p.x) * 0x9E3779B97F4A7C15ULL ^ (bits(p.y) + 0x7F4A7C159E3779B9ULL + (bits(p.x) << 6));
  return static_cast<std::size_t>(h ^ (h >> 29));
}

std::size_t PairHash::operator()(const std::pair<Point, Point>& ab) const {
  const std::size_t h = PointHash()(ab.first);
  return h ^ (PointHash()(ab.second) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2));
}

// ------------------------------------------------------------ visibility

struct Visibility::Impl {
  struct Obstacle {
    BPoly poly;
    BBox box;
    std::string id;
  };
  std::vector<Obstacle> obstacles;
  std::vector<Point> nodes;  // corners, then keys
  std::size_t corners = 0;
  std::vector<std::tuple<std::size_t, std::size_t, double>> corner_edges;
  std::unordered_map<Point, std::size_t, PointHash> key_index;  // into keys (node corners + k)
  std::size_t keys = 0;
  std::vector<double> table;                 // keys x keys
  std::vector<std::vector<std::size_t>> pred;  // by key: predecessor of every node

  const Obstacle* inside(Point p) const {
    const BPoint q(p.x, p.y);
    for (const Obstacle& o : obstacles)
      if (bg::within(q, o.poly)) return &o;
    return nullptr;
  }

  bool free(Point a, Point b) const {
    if (a == b) return inside(a) == nullptr;
    const BLine line{BPoint(a.x, a.y), BPoint(b.x, b.y)};
    const double lox = std::min(a.x, b.x), hix = std::max(a.x, b.x), loy = std::min(a.y, b.y), hiy = std::max(a.y, b.y);
    for (const Obstacle& o : obstacles) {
      if (hix < o.box.min_corner().x() || lox > o.box.max_corner().x() || hiy < o.box.min_corner().y() ||
          loy > o.box.max_corner().y())
        continue;
      // Touching the boundary (flying along an edge, round a corner) is
      // fine; the interiors must not meet.
      if (bg::relate(line, o.poly, bg::de9im::mask("T********"))) return false;
    }
    return true;
  }

  // Dijkstra over nodes [0, n) with the given edges, from `source`.
  static void shortest(const Graph& g, std::size_t source, std::vector<double>& dist, std::vector<std::size_t>& pred) {
    const std::size_t n = boost::num_vertices(g);
    dist.assign(n, kInf);
    pred.assign(n, 0);
    boost::dijkstra_shortest_paths(
        g, source,
        boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)))
            .distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g)))
            .distance_inf(kInf));
  }

  static std::vector<Point> unwind(const std::vector<Point>& at, const std::vector<std::size_t>& pred, std::size_t from,
                                   std::size_t to) {
    std::vector<Point> path;
    for (std::size_t n = to;; n = pred[n]) {
      path.push_back(at[n]);
      if (n == from || pred[n] == n) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // A query between points that are not both keys: a graph of the corners
  // plus a and b.
  std::pair<double, std::vector<Point>> query(Point a, Point b) const {
    if (free(a, b)) return {mission::distance(a, b), {a, b}};
    for (Point p : {a, b}) {
      if (const Obstacle* o = inside(p)) {
        throw InputError("travel", fmt::format("({:.1f}, {:.1f}) is inside keep-out zone {}, where no travel can reach",
                                               p.x, p.y, o->id));
      }
    }
    std::vector<Point> at(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(corners));
    at.push_back(a);
    at.push_back(b);
    Graph g(at.size());
    for (const auto& [i, j, w] : corner_edges) boost::add_edge(i, j, w, g);
    for (std::size_t end = corners; end < corners + 2; ++end)
      for (std::size_t c = 0; c < corners; ++c)
        if (free(at[end], at[c])) boost::add_edge(end, c, mission::distance(at[end], at[c]), g);
    std::vector<double> dist;
    std::vector<std::size_t> p;
    shortest(g, corners, dist, p);
    if (!(dist[corners + 1] < kInf)) {
      throw InputError("travel", fmt::format("no path from ({:.1f}, {:.1f}) to ({:.1f}, {:.1f}) avoids the keep-out zones",
                                             a.x, a.y, b.x, b.y));
    }
    return {dist[corners + 1], unwind(at, p, corners, corners + 1)};
  }
};

Visibility::Visibility(const std::vector<PaddedZone>& zones, const std::vector<Key>& keys) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  for (const PaddedZone& z : zones) {
    Impl::Obstacle o{to_bpoly(z.outer, z.holes), {}, z.id};
    bg::envelope(o.poly, o.box);
    m.obstacles.push_back(std::move(o));
  }
  // Corners: convex ones of the outer rings (clockwise after correct: a
  // right turn), all of the holes; none inside another obstacle.
  std::unordered_map<Point, std::size_t, PointHash> seen;
  auto add_corner = [&](Point p) {
    if (seen.count(p) || m.inside(p)) return;
    seen.emplace(p, m.nodes.size());
    m.nodes.push_back(p);
  };
  for (const Impl::Obstacle& o : m.obstacles) {
    const std::vector<Point> ring = open_ring(o.poly.outer());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
      if (cross < 0) add_corner(b);
    }
    for (const auto& in : o.poly.inners())
      for (Point p : open_ring(in)) add_corner(p);
  }
  m.corners = m.nodes.size();
  // Keys (deduplicated; the first label names a point).
  std::vector<std::string> labels;
  for (const Key& k : keys) {
    if (m.key_index.count(k.p)) continue;
    if (const Impl::Obstacle* o = m.inside(k.p)) {
      throw InputError(k.label, fmt::format("({:.1f}, {:.1f}) is inside keep-out zone {} (or its padding), where no "
                                            "travel can reach",
                                            k.p.x, k.p.y, o->id));
    }
    m.key_index.emplace(k.p, m.keys++);
    m.nodes.push_back(k.p);
    labels.push_back(k.label);
  }
  const std::size_t n = m.nodes.size();
  Graph g(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!m.free(m.nodes[i], m.nodes[j])) continue;
      const double w = mission::distance(m.nodes[i], m.nodes[j]);
      boost::add_edge(i, j, w, g);
      if (j < m.corners) m.corner_edges.emplace_back(i, j, w);
    }
  }
  m.table.assign(m.keys * m.keys, kInf);
  m.pred.resize(m.keys);
  std::vector<double> dist;
  for (std::size_t k = 0; k < m.keys; ++k) {
    Impl::shortest(g, m.corners + k, dist, m.pred[k]);
    for (std::size_t j = 0; j < m.keys; ++j) {
      m.table[k * m.keys + j] = dist[m.corners + j];
      if (!(dist[m.corners + j] < kInf)) {
        throw InputError(labels[k], fmt::format("no travel path to {} avoids the keep-out zones", labels[j]));
      }
    }
  }
}

Visibility::~Visibility() = default;

double Visibility::distance(Point a, Point b) const {
  const auto ia = impl_->key_index.find(a), ib = impl_->key_index.find(b);
  if (ia != impl_->key_index.end() && ib != impl_->key_index.end()) return impl_->table[ia->second * impl_->keys + ib->second];
  return impl_->query(a, b).first;
}

std::vector<Point> Visibility::path(Point a, Point b) const {
  const Impl& m = *impl_;
  const auto ia = m.key_index.find(a), ib = m.key_index.find(b);
  if (ia != m.key_index.end() && ib != m.key_index.end()) {
    if (a == b) return {a, b};
    return Impl::unwind(m.nodes, m.pred[ia->second], m.corners + ia->second, m.corners + ib->second);
  }
  return m.query(a, b).second;
}

bool Visibility::free(Point a, Point b) const { return impl_->free(a, b); }

// ------------------------------------------------------------ Dubins

#ifdef SPAPLAN_HAVE_OMPL
namespace {
namespace ob = ompl::base;

// OMPL states for a pair of poses; freed with the space.
struct DubinsQuery {
  std::shared_ptr<ob::DubinsStateSpace> space;
  ob::State* from;
  ob::State* to;
  DubinsQuery(Pose a, Pose b, double radius)
      : space(std::make_shared<ob::DubinsStateSpace>(radius)), from(space->allocState()), to(space->allocState()) {
    auto set = [](ob::State* s, Pose p) {
      auto* se2 = s->as<ob::SE2StateSpace::StateType>();
      se2->setXY(p.p.x, p.p.y);
      se2->setYaw(p.yaw);
    };
    set(from, a);
    set(to, b);
  }
  ~DubinsQuery() {
    space->freeState(from);
    space->freeState(to);
  }
  DubinsQuery(const DubinsQuery&) = delete;
  DubinsQuery& operator=(const DubinsQuery&) = delete;
};
}  // namespace

bool have_dubins() { return true; }

double dubins_length(Pose a, Pose b, double radius) {
  const DubinsQuery q(a, b, radius);
  return q.space->distance(q.from, q.to);
}

std::vector<Point> dubins_path(Pose a, Pose b, double radius) {
  const DubinsQuery q(a, b, radius);
  ob::DubinsStateSpace::DubinsPath path = q.space->dubins(q.from, q.to);
  const double total = path.length();  // in units of the radius
  std::vector<Point> out{a.p};
  if (total <= 0) {
    out.push_back(b.p);
    return out;
  }
  ob::State* s = q.space->allocState();
  bool first = true;
  double done = 0;
  constexpr double kStep = 10 * std::numbers::pi / 180;  // radians of turn per sample
  for (int seg = 0; seg < 3; ++seg) {
    const double len = path.length_[seg];
    if (len <= 0) continue;
    const bool straight = path.type_[seg] == ob::DubinsStateSpace::DUBINS_STRAIGHT;
    const int steps = straight ? 1 : std::max(1, static_cast<int>(std::ceil(len / kStep)));
    for (int k = 1; k <= steps; ++k) {
      const double t = (done + len * k / steps) / total;
      if (t >= 1) break;
      q.space->interpolate(q.from, q.to, t, first, path, s);
      const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
      out.push_back({se2->getX(), se2->getY()});
    }
    done += len;
  }
  q.space->freeState(s);
  out.push_back(b.p);
  return out;
}
#else
bool have_dubins() { return false; }
double dubins_length(Pose a, Pose b, double) { return mission::distance(a.p, b.p); }
std::vector<Point> dubins_path(Pose a, Pose b, double) { return {a.p, b.p}; }
#endif

}  // namespace routing

// ------------------------------------------------------------ Mission

namespace {

// Heading of the first (or last) non-degenerate segment of a path, as yaw.
std::optional<double> path_yaw(const std::vector<Point>& path, bool at_end) {
  if (path.size() < 2) return std::nullopt;
  if (!at_end) {
    for (std::size_t i = 1; i < path.size(); ++i)
      if (!(path[i] == path[0])) return std::atan2(path[i].y - path[0].y, path[i].x - path[0].x);
  } else {
    const Point last = path.back();
    for (std::size_t i = path.size() - 1; i-- > 0;)
      if (!(path[i] == last)) return std::atan2(last.y - path[i].y, last.x - path[i].x);
  }
  return std::nullopt;
}

// Point -> yaw, where a point that two options give different headings (or
// one gives none) has no heading at all.
class Headings {
 public:
  void add(Point p, std::optional<double> yaw) {
    auto [it, fresh] = map_.emplace(p, yaw);
    if (!fresh && (!it->second || !yaw || std::abs(std::remainder(*it->second - *yaw, 2 * std::numbers::pi)) > 1e-9)) {
      it->second.reset();
    }
  }
  std::optional<double> at(Point p) const {
    auto it = map_.find(p);
    return it == map_.end() ? std::nullopt : it->second;
  }
  // The points with a heading (or, headless = true, those without).
  std::vector<Point> points(bool headless = false) const {
    std::vector<Point> out;
    for (const auto& [p, y] : map_)
      if (y.has_value() != headless) out.push_back(p);
    // Sorted, so building is deterministic whatever the hash order.
    std::sort(out.begin(), out.end(), [](Point a, Point b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    return out;
  }

 private:
  std::unordered_map<Point, std::optional<double>, routing::PointHash> map_;
};

bool clear_of_zones(const routing::Visibility& vis, const std::vector<Point>& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!vis.free(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace

std::shared_ptr<const Mission::Router> Mission::Router::build(const Mission& m) {
  auto r = std::make_shared<Router>();
  const Scenario& s = m.scenario();
  if (!s.keep_out.empty()) {
    std::vector<routing::Key> keys;
    for (int v = 0; v < m.vehicle_count(); ++v) {
      keys.push_back({m.vehicle(v).position, fmt::format("vehicles[{}] (\"{}\") position", v, m.vehicle(v).id)});
    }
    for (int t = 0; t < m.task_count(); ++t) {
      for (int v : m.eligible_vehicles(t)) {
        for (const TaskOption& o : m.options(t, v)) {
          const std::string name = fmt::format("tasks[{}] (\"{}\") {}", t, m.task(t).id, o.label);
          keys.push_back({o.entry, name + " entry"});
          keys.push_back({o.exit, name + " exit"});
        }
      }
    }
    r->visibility = std::make_unique<routing::Visibility>(padded_zones(s), keys);
  }
  if (m.travel_model() != TravelModel::Dubins) return r;
  if (!routing::have_dubins()) {
    throw InputError("travel", "the dubins travel model needs OMPL (Debian: libompl-dev), which this build lacks");
  }
  Headings entries, exits;
  for (int t = 0; t < m.task_count(); ++t) {
    const bool oriented = m.task(t).kind == TaskKind::Line || m.task(t).kind == TaskKind::Area;
    for (int v : m.eligible_vehicles(t)) {
      for (const TaskOption& o : m.options(t, v)) {
        entries.add(o.entry, oriented ? path_yaw(o.path, false) : std::nullopt);
        exits.add(o.exit, oriented ? path_yaw(o.path, true) : std::nullopt);
      }
    }
  }
  const std::vector<Point> arrive = entries.points(), depart = exits.points();
  // A vehicle with a heading turns to reach a point too: the shortest path
  // there with the arrival heading free (docs/formats.md, travel models).
  const std::vector<Point> arrive_free = entries.points(true);
  r->dubins.resize(m.vehicle_count());
  for (int v = 0; v < m.vehicle_count(); ++v) {
    const Vehicle& veh = m.vehicle(v);
    const double radius = turn_radius(veh.speed, veh.max_bank);
    std::vector<routing::Pose> from;
    // UxAS headings: degrees clockwise from north.
    if (veh.heading) from.push_back({veh.position, (90 - *veh.heading) * std::numbers::pi / 180});
    for (Point p : depart) from.push_back({p, *exits.at(p)});
    for (const routing::Pose& a : from) {
      for (std::size_t k = 0; k < arrive.size() + arrive_free.size(); ++k) {
        const bool free = k >= arrive.size();
        const Point b = free ? arrive_free[k - arrive.size()] : arrive[k];
        if (a.p == b) continue;
        const routing::Pose to{b, free ? routing::free_arrival_yaw(a, b, radius) : *entries.at(b)};
        if (r->dubins[v].count({a.p, b})) continue;  // the start wins over an exit at the same place
        const double length = routing::dubins_length(a, to, radius);
        if (r->visibility && !clear_of_zones(*r->visibility, routing::dubins_path(a, to, radius))) {
          // The shortest path around the zones, with the turn onto its
          // first straight: a start heading still costs its turn.
          const std::vector<Point> around = r->visibility->path(a.p, b);
          if (around.size() < 3) continue;  // straight and blocked: not reached
          const routing::Pose corner{around[1], routing::free_arrival_yaw(a, around[1], radius)};
          if (!clear_of_zones(*r->visibility, routing::dubins_path(a, corner, radius))) continue;
          const double turn = routing::dubins_length(a, corner, radius);
          r->dubins[v].emplace(std::pair{a.p, b},
                               DubinsLeg{turn + r->visibility->distance(around[1], b), a, corner, b});
          continue;
        }
        r->dubins[v].emplace(std::pair{a.p, b}, DubinsLeg{length, a, to, std::nullopt});
      }
    }
  }
  return r;
}

double Mission::travel_distance(Point a, Point b) const {
  if (router_ && router_->visibility) return router_->visibility->distance(a, b);
  return distance(a, b);
}

double Mission::travel_distance(int v, Point a, Point b) const {
  if (router_ && !router_->dubins.empty()) {
    const auto& legs = router_->dubins[v];
    if (auto it = legs.find({a, b}); it != legs.end()) return it->second.length;
  }
  return travel_distance(a, b);
}

std::vector<Point> Mission::travel_path(Point a, Point b) const {
  if (router_ && router_->visibility) return router_->visibility->path(a, b);
  return {a, b};
}

std::vector<Point> Mission::travel_path(int v, Point a, Point b) const {
  if (router_ && !router_->dubins.empty()) {
    const auto& legs = router_->dubins[v];
    if (auto it = legs.find({a, b}); it != legs.end()) {
      const Vehicle& veh = s_.vehicles[v];
      std::vector<Point> path =
          routing::dubins_path(it->second.from, it->second.to, turn_radius(veh.speed, veh.max_bank));
      if (it->second.end) {
        const std::vector<Point> rest = travel_path(it->second.to.p, *it->second.end);
        path.insert(path.end(), rest.begin() + 1, rest.end());
      }
      return path;
    }
  }
  return travel_path(a, b);
}

}  // namespace spaplan::mission
