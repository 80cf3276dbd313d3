#pragma once
// What `mato report` adds to the library's figures (mato::report::figures.hpp) from the motion
// spec and the robot: Fig. 4's ground where a foot-sphere centre is when the foot touches it,
// the plan's flight phases shaded, and Fig. 5's target yaw.
#include <string>

#include "mato/report/figures.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::cli {

// Fig. 4: foot-sphere centres against the line ground_height + foot_radius (a foot whose centre
// is below it is inside the ground), with the intervals where the first plan has no foot on
// the ground shaded as "flight".
report::Figure canter_feet_figure(const std::string& name,
                                  const report::Labelled<motion::Trajectory>& plans,
                                  const std::vector<int>& legs, double ground_height,
                                  double foot_radius);

// Fig. 5: the plans' yaw and the spec's final yaw as a dashed target line over the plans' time.
report::Figure reorientation_yaw_figure(const std::string& name, const std::string& title,
                                        const report::Labelled<motion::Trajectory>& plans,
                                        double target_yaw_deg);

// Writes the figure's gnuplot files into dir (report::write_gnuplot) and runs gnuplot there,
// which draws <name>.png and <name>.svg. Throws mato::Error naming the script when gnuplot
// fails (or is not installed).
void render_figure(const report::Figure& figure, const std::string& dir);

// Fig. 3's idea, the alternation converging: per plan, one residual (`term`: 0 CoM, 1 EE, 2 AM,
// 3 orientation, 4 inertia) of each iteration whose WBD ran divided by that of the first, against
// the iteration number. A plan whose first value is round-off (below
// consensus::kNegligibleResidual, e.g. the zero-g's AM) or not measured (an old record's inertia),
// or that has fewer than two such iterations draws nothing.
report::Figure convergence_figure(const std::string& name, const std::string& title,
                                  const report::Labelled<const report::PlanRecord*>& plans,
                                  int term);

// Intervals [t_a, t_b] of consecutive knots with no foot in contact.
std::vector<report::Figure::Band> flight_bands(const motion::Trajectory& plan,
                                               const std::string& label);

}  // namespace mato::cli
