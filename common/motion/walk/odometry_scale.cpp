#include "motion/walk/odometry_scale.h"

#include "platform/config/yaml_fields.h"

namespace naoloop::walk {

void read_odometry_scale(const config::Fields& root, OdometryScale& scale) {
  const auto f = root.optional_map("odometry_scale");
  if (!f) return;
  f->allow_only({"forward", "left"});
  const config::Range share = config::Range::positive(2.0);
  scale.forward = f->number_or("forward", scale.forward, share);
  scale.left = f->number_or("left", scale.left, share);
}

}  // namespace naoloop::walk
