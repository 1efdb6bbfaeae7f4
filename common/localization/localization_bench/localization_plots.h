// The benchmark's pictures: the field (platform/plot/spl_field.h) with the true path and every
// method's estimated path of seed 1, one PNG per scenario and robot condition
// (paths_<scenario>_<condition>.png).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "localization/field/field_dimensions.h"
#include "localization/localization_bench/localization_benchmark.h"

namespace naoloop::localization_bench {

cv::Mat draw_paths(const PicturedRuns& runs, const std::vector<std::string>& methods,
                   const field::FieldDimensions& field);
// Writes every picture into `dir` (which must exist); returns the paths written.
std::vector<std::string> write_path_plots(const BenchmarkResult& result, const field::FieldDimensions& field,
                                          const std::string& dir);

}  // namespace naoloop::localization_bench
