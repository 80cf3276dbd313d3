#pragma once
// The data of one `mato view` page as JSON (format "mato.view", version 1): the robot's shapes
// on its bodies, the terrain as drawable pieces, and the tracks (plan, flight) as frames of
// body placements. The page (services/cli/web/viewer.js) composes nothing but these transforms.
//   {"format": "mato.view", "version": 1, "title", "motion", "robot",
//    "bodies": [names], "shapes": [{"link", "body", "kind", "size", "position", "quaternion" (x y z
//    w), "rgba"}], "terrain": {"ground": null | {"height", "area": [x0, x1, y0, y1], "gaps": [[x0,
//    x1, y0, y1]]},
//                "boxes": [{"area", "bottom", "top"}], "inclines": [{"corners": [[x, y, z] x 4]}]},
//    "force_scale": m per N, "time": [t0, t1],
//    "tracks": [{"name", "source", "time": [N], "bodies": [N][7 x bodies] (x y z qx qy qz qw),
//                "com": [N][3], "feet": [N][4][3], "forces": [N][4][3], "contacts": [N][4] (0/1),
//                "ellipsoid": [N]{"centre", "semi_axes", "quaternion"}, "ellipsoid_source": "cen" |
//                "icrb" (plans only: semi-axes of the plan record's CEN solution, or of the fit of
//                I_crb(q))}]}
// Lengths in m, rounded to 0.01 mm; the page reads no other units.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mato/model/model.hpp"
#include "mato/motion/terrain.hpp"
#include "robot_visuals.hpp"
#include "view_tracks.hpp"

namespace mato::cli {

struct ViewScene {
  std::string title;
  std::string motion;
  std::string robot;
  std::vector<std::string> bodies;  // the model's body names
  std::vector<VisualShape> shapes;
  motion::Terrain terrain;
  std::vector<ViewTrack> tracks;
};

nlohmann::json view_json(const ViewScene& scene);

}  // namespace mato::cli
