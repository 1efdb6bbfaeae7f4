// The team simulation's pictures (8-bit BGR, drawn with common/platform/plot): the field with the robots,
// their roles and the ball (like the report's Figures 2.1 and 2.2), and the synchronisation rate against
// packet loss.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "platform/plot/plot.h"
#include "team/core/field_geometry.h"
#include "team/team_sim/in_process_run.h"
#include "team/team_sim/team_benchmark.h"

namespace naoloop::team_sim {

// Field lines (SPL geometry), our robots as filled circles in their role's colour with heading,
// "<player> <role>" and a line to the target of their own decision (a cross), the opponents as grey
// circles, the ball; `title` and the game state on top. 80 px per metre, the border strip included.
cv::Mat draw_field_snapshot(const FieldSnapshot& snapshot, const team::FieldGeometry& field,
                            const std::string& title);

// The colour of a role in every team picture.
cv::Scalar role_colour(team::Role role);

// View sync rate (thick, dots) and valid claims rate (thin, squares), 0..1, against loss (%) for each
// method of the result.
cv::Mat draw_sync_vs_loss(const TeamBenchmarkResult& result);

// Writes a PNG; throws std::runtime_error when it cannot (the plotting library's one writer).
using plot::write_png;

// The pictures of `naoloop bench-team --plots DIR`, written into an existing directory:
// formation_ready.png and formation_playing.png (an in-process run of `config`, loss as configured:
// the team at the end of READY on our kick-off and 3 s into PLAYING, like the report's Figures 2.1
// and 2.2) and, when `result` is given, sync_vs_loss.png. Returns the paths written.
std::vector<std::string> write_team_figures(const std::string& directory, const InProcessConfig& config,
                                            const TeamBenchmarkResult* result);

}  // namespace naoloop::team_sim
