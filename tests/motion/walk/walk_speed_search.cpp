// walk_speed_search [seconds] [--max-heading-rad R] [controller...]: the fastest forward speed (steps of
// 0.025 m/s) each balance controller walks for `seconds` (default 30) on the physics-simulated NAO, with the
// shipped walk.yaml (max_forward_mps lifted so the request is not clamped). "Walks" = does not fall and keeps
// its heading within R (default 0.5 rad; a robot spinning on its slipping feet is up but not walking). Prints
// one line per speed tried, then the fastest.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "motion/walk/closed_loop.h"

using namespace naoloop::walk;
using namespace naoloop::walk::testing;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 30.0;
  double max_heading_rad = 0.5;
  std::vector<std::string> controllers;
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--max-heading-rad" && i + 1 < argc) {
      max_heading_rad = std::atof(argv[++i]);
    } else {
      controllers.push_back(argv[i]);
    }
  }
  if (controllers.empty()) controllers = naoloop::stability::balance_controller_names();
  for (const std::string& name : controllers) {
    ClosedLoopOptions o;
    o.controller = name;
    o.parameters.max_forward_mps = 0.6;
    double best = 0;
    for (double v = 0.1; v <= 0.6 + 1e-9; v += 0.025) {
      const ClosedLoopResult r = run_closed_loop({{stand_request(), 1.5}, {walk_request(v), seconds}}, o);
      const bool walked = !r.fell && std::abs(r.heading_change_rad) < max_heading_rad;
      std::printf(
          "%-8s v %.3f m/s: %-6s  distance %.2f m (%.3f m/s over the ground)  heading %.2f rad  step %.3f "
          "s\n",
          name.c_str(), v,
          r.fell   ? "fell"
          : walked ? "walks"
                   : "turned",
          r.distance_m, r.distance_m / seconds, r.heading_change_rad, r.mean_step_s);
      std::fflush(stdout);
      if (!walked) break;
      best = v;
    }
    std::printf("%-8s fastest speed walked for %.0f s: %.3f m/s\n", name.c_str(), seconds, best);
  }
  return 0;
}
