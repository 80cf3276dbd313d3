#include "view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mato::cli {
namespace {

using nlohmann::json;

// 1e-5 m and 1e-5 of a unit quaternion: far below a pixel, and a third of the file.
double rounded(double x) { return std::round(x * 1e5) / 1e5; }

json vec(const Vec3& v) { return json::array({rounded(v.x()), rounded(v.y()), rounded(v.z())}); }

json quat(const Quat& q) {
  const Quat n = q.normalized();
  return json::array({rounded(n.x()), rounded(n.y()), rounded(n.z()), rounded(n.w())});
}

json legs(const motion::LegVectors& m) {
  json out = json::array();
  for (int leg = 0; leg < kNumLegs; ++leg) out.push_back(vec(m.col(leg)));
  return out;
}

json rect(const motion::Rectangle& r) { return json::array({r.x_min, r.x_max, r.y_min, r.y_max}); }

// 2 mm per N: the Mini Cheetah standing (about 22 N a foot) draws 4 cm arrows, a takeoff push of
// 150 N one of 30 cm, which stays on screen.
constexpr double kForceScale = 0.002;
// Ground drawn this far around everything the scene holds.
constexpr double kGroundMargin = 1.0;

struct Extent {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  void add(const motion::Rectangle& r) {
    add(r.x_min, r.y_min);
    add(r.x_max, r.y_max);
  }
};

json terrain_json(const motion::Terrain& terrain, const std::vector<ViewTrack>& tracks) {
  Extent e;
  for (const ViewTrack& t : tracks)
    for (const ViewFrame& f : t.frames) e.add(f.com.x(), f.com.y());
  for (const auto& b : terrain.boxes) e.add(b.area);
  for (const auto& i : terrain.inclines) e.add(i.area);
  for (const auto& g : terrain.gaps) e.add(g.area);  // a hole must lie inside the ground drawn
  json out;
  out["ground"] = nullptr;
  if (terrain.has_ground) {
    json gaps = json::array();
    for (const auto& g : terrain.gaps) gaps.push_back(rect(g.area));
    out["ground"] = {
        {"height", terrain.ground_height},
        {"area",
         {e.x0 - kGroundMargin, e.x1 + kGroundMargin, e.y0 - kGroundMargin, e.y1 + kGroundMargin}},
        {"gaps", gaps}};
  }
  out["boxes"] = json::array();
  for (const auto& b : terrain.boxes) {
    // A box stands on the ground (or, without one, is a 5 cm slab).
    const double bottom =
        terrain.has_ground ? std::min(terrain.ground_height, b.height - 0.005) : b.height - 0.05;
    out["boxes"].push_back({{"area", rect(b.area)}, {"bottom", bottom}, {"top", b.height}});
  }
  out["inclines"] = json::array();
  for (const auto& i : terrain.inclines) {
    const motion::Rectangle& a = i.area;
    json corners = json::array();
    for (const auto& [x, y] : {std::pair{a.x_min, a.y_min},
                               {a.x_max, a.y_min},
                               {a.x_max, a.y_max},
                               {a.x_min, a.y_max}}) {
      corners.push_back({x, y, rounded(i.height_at(x, y))});
    }
    out["inclines"].push_back({{"corners", corners}});
  }
  return out;
}

json track_json(const ViewTrack& track) {
  json time = json::array(), bodies = json::array(), com = json::array(), feet = json::array(),
       forces = json::array(), contacts = json::array(), ellipsoid = json::array();
  for (const ViewFrame& f : track.frames) {
    time.push_back(rounded(f.time));
    json placements = json::array();
    for (const model::SE3& b : f.bodies) {
      const Quat q(b.rotation);
      for (const double x : {b.translation.x(), b.translation.y(), b.translation.z()})
        placements.push_back(rounded(x));
      for (const double x : {q.x(), q.y(), q.z(), q.w()}) placements.push_back(rounded(x));
    }
    bodies.push_back(std::move(placements));
    com.push_back(vec(f.com));
    feet.push_back(legs(f.feet));
    forces.push_back(legs(f.forces));
    json stance = json::array();
    for (bool c : f.contacts) stance.push_back(c ? 1 : 0);
    contacts.push_back(std::move(stance));
    if (f.ellipsoid) {
      ellipsoid.push_back({{"centre", vec(f.ellipsoid->centre)},
                           {"semi_axes", vec(f.ellipsoid->semi_axes)},
                           {"quaternion", quat(f.ellipsoid->orientation)}});
    }
  }
  json out{
      {"name", track.name}, {"source", track.source}, {"time", time},     {"bodies", bodies},
      {"com", com},         {"feet", feet},           {"forces", forces}, {"contacts", contacts}};
  if (!ellipsoid.empty()) {
    out["ellipsoid"] = ellipsoid;
    out["ellipsoid_source"] = track.ellipsoid_source;
  }
  return out;
}

}  // namespace

nlohmann::json view_json(const ViewScene& scene) {
  json shapes = json::array();
  for (const VisualShape& s : scene.shapes) {
    shapes.push_back({{"link", s.link},
                      {"body", s.body},
                      {"kind", shape_kind_name(s.kind)},
                      {"size", vec(s.size)},
                      {"position", vec(s.placement.translation)},
                      {"quaternion", quat(Quat(s.placement.rotation))},
                      {"rgba", s.rgba}});
  }
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  json tracks = json::array();
  for (const ViewTrack& t : scene.tracks) {
    t0 = std::min(t0, t.frames.front().time);
    t1 = std::max(t1, t.frames.back().time);
    tracks.push_back(track_json(t));
  }
  return {{"format", "mato.view"},
          {"version", 1},
          {"title", scene.title},
          {"motion", scene.motion},
          {"robot", scene.robot},
          {"bodies", scene.bodies},
          {"shapes", shapes},
          {"terrain", terrain_json(scene.terrain, scene.tracks)},
          {"force_scale", kForceScale},
          {"time", {rounded(t0), rounded(t1)}},
          {"tracks", tracks}};
}

}  // namespace mato::cli
