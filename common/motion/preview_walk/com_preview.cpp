#include "motion/preview_walk/com_preview.h"

#include <utility>
#include <vector>

namespace naoloop::preview_walk {

ComPreview::ComPreview(const PreviewSettings& settings, ZmpReference reference,
                       const Eigen::Vector2d& initial_com_m)
    : cycle_s_(settings.cycle_s),
      reference_(std::move(reference)),
      x_(settings, solve_preview_gains(settings)),
      y_(x_) {
  x_.reset(Eigen::Vector3d(initial_com_m.x(), 0.0, 0.0));
  y_.reset(Eigen::Vector3d(initial_com_m.y(), 0.0, 0.0));
}

void ComPreview::step() {
  const std::size_t n = x_.preview_length();
  std::vector<double> ref_x(n + 1);
  std::vector<double> ref_y(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    const Eigen::Vector2d p =
        reference_.at(static_cast<double>(cycle_ + static_cast<long long>(j)) * cycle_s_);
    ref_x[j] = p.x();
    ref_y[j] = p.y();
  }
  x_.step(ref_x);
  y_.step(ref_y);
  ++cycle_;
}

Eigen::Vector2d ComPreview::com_m() const { return {x_.state()(0), y_.state()(0)}; }
Eigen::Vector2d ComPreview::com_velocity_mps() const { return {x_.state()(1), y_.state()(1)}; }
Eigen::Vector2d ComPreview::zmp_m() const { return {x_.zmp_m(), y_.zmp_m()}; }

}  // namespace naoloop::preview_walk
