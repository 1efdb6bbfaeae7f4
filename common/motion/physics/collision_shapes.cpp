#include "motion/physics/collision_shapes.h"

#include <map>
#include <sstream>
#include <vector>

#include "motion/physics/foot_geometry.h"

namespace naoloop::physics {
namespace {

struct Shape {
  std::string type;  // box, capsule, sphere
  std::string attributes;
};

// The named shapes: the feet (the contacts the sensor model reads).
std::string name_of(const std::string& link) {
  if (link == "l_ankle") return kLeftFootGeom;
  if (link == "r_ankle") return kRightFootGeom;
  return "";
}

std::string foot_box() {
  std::ostringstream out;
  const double center_x = 0.5 * (kFootFrontM - kFootBackM);
  const double half_x = 0.5 * (kFootFrontM + kFootBackM);
  const double half_z = 0.5 * kFootBoxThicknessM;
  out << "pos=\"" << center_x << " 0 " << -kSoleBelowAnkleM + half_z << "\" size=\"" << half_x << " "
      << kFootHalfWidthM << " " << half_z << "\" condim=\"6\" friction=\"" << kFootSlidingFriction << " "
      << kFootTorsionalFrictionM << " " << kFootRollingFrictionM << "\"";
  return out.str();
}

// Sizes in metres, left side; the right side mirrors y.
const std::map<std::string, std::vector<Shape>>& shapes() {
  static const std::map<std::string, std::vector<Shape>> table = {
      {"torso", {{"box", "pos=\"-0.01 0 0.03\" size=\"0.05 0.07 0.085\""}}},
      {"Head", {{"sphere", "pos=\"0 0 0.05\" size=\"0.07\""}}},
      {"LThigh", {{"capsule", "fromto=\"0 0 -0.015 0 0 -0.085\" size=\"0.03\""}}},
      {"RThigh", {{"capsule", "fromto=\"0 0 -0.015 0 0 -0.085\" size=\"0.03\""}}},
      {"LTibia", {{"capsule", "fromto=\"0 0 -0.01 0 0 -0.09\" size=\"0.027\""}}},
      {"RTibia", {{"capsule", "fromto=\"0 0 -0.01 0 0 -0.09\" size=\"0.027\""}}},
      {"l_ankle", {{"box", foot_box()}}},
      {"r_ankle", {{"box", foot_box()}}},
      {"LBicep", {{"capsule", "fromto=\"0.01 0 0 0.09 0.015 0\" size=\"0.025\""}}},
      {"RBicep", {{"capsule", "fromto=\"0.01 0 0 0.09 -0.015 0\" size=\"0.025\""}}},
      {"LForeArm", {{"capsule", "fromto=\"0 0 0 0.05 0 0\" size=\"0.022\""}}},
      {"RForeArm", {{"capsule", "fromto=\"0 0 0 0.05 0 0\" size=\"0.022\""}}},
      {"l_wrist", {{"capsule", "fromto=\"0 0 0 0.06 0 -0.01\" size=\"0.022\""}}},
      {"r_wrist", {{"capsule", "fromto=\"0 0 0 0.06 0 -0.01\" size=\"0.022\""}}},
  };
  return table;
}

}  // namespace

std::string collision_geoms(const std::string& link, const std::string& indent, const std::string& geom_class,
                            const std::string& name_prefix) {
  const auto found = shapes().find(link);
  if (found == shapes().end()) return "";
  std::string out;
  for (const Shape& shape : found->second) {
    const std::string name = name_of(link).empty() ? "" : "name=\"" + name_prefix + name_of(link) + "\" ";
    out += indent + "<geom class=\"" + geom_class + "\" type=\"" + shape.type + "\" " + name +
           shape.attributes + "/>\n";
  }
  return out;
}

}  // namespace naoloop::physics
