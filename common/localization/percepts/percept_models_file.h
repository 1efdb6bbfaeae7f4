// The percept covariance models' parameters from a file (config/localization/percept_models.yaml).
#pragma once

#include <string>

#include "localization/percepts/covariance_model.h"

namespace naoloop::percepts {

struct PerceptModels {
  CalibrationAwareParameters calibration_aware;
  FixedCovarianceParameters fixed;
  double intersection_orientation_stddev_rad = 0.1;
};

// Every key of the shipped file is required (a file states its models in full); standard deviations
// finite and >= 0 (pixel noise and the floor below 100 px and 1 m, angles below 1 rad); lists of
// exactly their length; unknown keys refused. Throws util::InputError naming the file and the field.
PerceptModels load_percept_models(const std::string& path);
PerceptModels parse_percept_models(const std::string& text, const std::string& source);
// config/localization/percept_models.yaml.
std::string default_percept_models_path();

}  // namespace naoloop::percepts
