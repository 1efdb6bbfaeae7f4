#include "motion/preview_walk/walk_observer.h"

namespace naoloop::preview_walk {

ObserverSettings WalkObserver::settings(const ObserverParameters& p, double cycle_s, double com_height_m) {
  ObserverSettings s;
  s.cycle_s = cycle_s;
  s.com_height_m = com_height_m;
  s.delay_cycles = p.delay_cycles;
  s.com_noise_m = p.com_noise_m;
  s.zmp_noise_m = p.zmp_noise_m;
  s.jerk_noise_m_s3 = p.jerk_noise_m_s3;
  return s;
}

WalkObserver::WalkObserver(const ObserverParameters& parameters, double cycle_s, double com_height_m)
    : x_(settings(parameters, cycle_s, com_height_m)), y_(settings(parameters, cycle_s, com_height_m)) {}

void WalkObserver::reset(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  x_.reset(x);
  y_.reset(y);
}

void WalkObserver::predict(const Eigen::Vector2d& jerk_m_s3) {
  x_.predict(jerk_m_s3.x());
  y_.predict(jerk_m_s3.y());
}

void WalkObserver::correct(const Eigen::Vector2d& kinematic_com_m,
                           const std::optional<Eigen::Vector2d>& zmp_m) {
  if (!zmp_m) return;
  x_.correct(kinematic_com_m.x(), zmp_m->x());
  y_.correct(kinematic_com_m.y(), zmp_m->y());
}

}  // namespace naoloop::preview_walk
