#include "team/core/field_geometry.h"

#include <algorithm>
#include <cmath>

namespace naoloop::team {

bool FieldGeometry::inside(double x_m, double y_m) const {
  return std::abs(x_m) <= half_length_m() && std::abs(y_m) <= half_width_m();
}

void FieldGeometry::clamp_inside(double* x_m, double* y_m, double margin_m) const {
  const double hx = std::max(0.0, half_length_m() - margin_m);
  const double hy = std::max(0.0, half_width_m() - margin_m);
  *x_m = std::clamp(*x_m, -hx, hx);
  *y_m = std::clamp(*y_m, -hy, hy);
}

}  // namespace naoloop::team
