#include "motion/preview_walk/zmp_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {
namespace {

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw std::invalid_argument("footstep plan: " + what + " is not a finite number");
}

void check_plan(const FootstepPlan& p) {
  if (!std::isfinite(p.double_support_s) || p.double_support_s <= 0.0)
    throw std::invalid_argument("footstep plan: double_support_s must be a positive number of seconds");
  require_finite(p.start_m.x() + p.start_m.y(), "start_m");
  require_finite(p.end_m.x() + p.end_m.y(), "end_m");
  require_finite(p.end_s, "end_s");
  for (std::size_t i = 0; i < p.supports.size(); ++i) {
    const Support& s = p.supports[i];
    const std::string name = "support " + std::to_string(i);
    require_finite(s.foot_m.x() + s.foot_m.y(), name + "'s foot_m");
    require_finite(s.start_s, name + "'s start_s");
    require_finite(s.roll_m.x() + s.roll_m.y(), name + "'s roll_m");
    if (i > 0 && s.start_s - p.supports[i - 1].start_s < p.double_support_s)
      throw std::invalid_argument("footstep plan: " + name +
                                  " starts less than one double support after the one before");
  }
  if (!p.supports.empty() && p.end_s - p.supports.back().start_s < p.double_support_s)
    throw std::invalid_argument(
        "footstep plan: end_s is less than one double support after the last support starts");
}

}  // namespace

ZmpReference::ZmpReference(FootstepPlan plan) : plan_(std::move(plan)) { check_plan(plan_); }

int ZmpReference::support_at(double t_s) const {
  const auto& s = plan_.supports;
  if (s.empty() || t_s < s.front().start_s || t_s >= plan_.end_s) return -1;
  const auto after = std::upper_bound(s.begin(), s.end(), t_s,
                                      [](double t, const Support& support) { return t < support.start_s; });
  return static_cast<int>(after - s.begin()) - 1;
}

bool ZmpReference::double_support_at(double t_s) const {
  const int i = support_at(t_s);
  if (i < 0) return true;
  const auto next = static_cast<std::size_t>(i) + 1;
  if (next == plan_.supports.size()) return false;  // the last support: on one foot until end_s
  return t_s >= plan_.supports[next].start_s - plan_.double_support_s;
}

Eigen::Vector2d ZmpReference::crossing(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double t_s,
                                       double arrive_s) const {
  const double progress = std::clamp(1.0 - (arrive_s - t_s) / plan_.double_support_s, 0.0, 1.0);
  return from + (to - from) * progress;
}

Eigen::Vector2d ZmpReference::at(double t_s) const {
  const auto& s = plan_.supports;
  if (s.empty()) return plan_.start_m;
  const auto heel = [](const Support& x) -> Eigen::Vector2d { return x.foot_m - 0.5 * x.roll_m; };
  const auto toe = [](const Support& x) -> Eigen::Vector2d { return x.foot_m + 0.5 * x.roll_m; };
  if (t_s < s.front().start_s) return crossing(plan_.start_m, heel(s.front()), t_s, s.front().start_s);
  if (t_s >= plan_.end_s)
    return crossing(toe(s.back()), plan_.end_m, t_s, plan_.end_s + plan_.double_support_s);
  const auto i = static_cast<std::size_t>(support_at(t_s));
  const bool last = i + 1 == s.size();
  const double single_end_s = last ? plan_.end_s : s[i + 1].start_s - plan_.double_support_s;
  if (t_s >= single_end_s) return crossing(toe(s[i]), heel(s[i + 1]), t_s, s[i + 1].start_s);
  const double span_s = single_end_s - s[i].start_s;
  const double progress = span_s > 0.0 ? std::clamp((t_s - s[i].start_s) / span_s, 0.0, 1.0) : 0.0;
  return heel(s[i]) + s[i].roll_m * progress;
}

}  // namespace naoloop::preview_walk
