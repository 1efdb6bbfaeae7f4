#include "motion/physics/link_masses.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "platform/config/yaml_fields.h"

namespace naoloop::physics {
namespace {

LinkInertial read_link(const config::Fields& fields) {
  fields.allow_only({"mass_kg", "com_m", "inertia_kg_m2"});
  LinkInertial link;
  link.mass_kg = fields.number("mass_kg", config::Range::positive(100.0));
  const std::vector<double> com = fields.numbers("com_m", 3, 3, config::Range::closed(-1.0, 1.0));
  link.com_m = Eigen::Vector3d(com[0], com[1], com[2]);

  const config::Fields inertia = fields.map("inertia_kg_m2");
  inertia.allow_only({"xx", "yy", "zz", "xy", "xz", "yz"});
  const double xx = inertia.number("xx", config::Range::positive(1.0));
  const double yy = inertia.number("yy", config::Range::positive(1.0));
  const double zz = inertia.number("zz", config::Range::positive(1.0));
  const double xy = inertia.number("xy", config::Range::closed(-1.0, 1.0));
  const double xz = inertia.number("xz", config::Range::closed(-1.0, 1.0));
  const double yz = inertia.number("yz", config::Range::closed(-1.0, 1.0));
  link.inertia_kg_m2 << xx, xy, xz, xy, yy, yz, xz, yz, zz;

  // A physical inertia tensor: positive principal moments obeying the triangle inequality.
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.inertia_kg_m2).eigenvalues();
  const double slack = 1e-12;
  if (principal.minCoeff() <= 0.0 || principal[0] + principal[1] < principal[2] - slack) {
    throw fields.error("inertia_kg_m2", "is not a physical inertia tensor (principal moments " +
                                            std::to_string(principal[0]) + ", " +
                                            std::to_string(principal[1]) + ", " +
                                            std::to_string(principal[2]) + " kg m^2)");
  }
  return link;
}

}  // namespace

double LinkMasses::total_kg() const {
  double total = 0.0;
  for (const auto& [name, link] : links) total += link.mass_kg;
  return total;
}

LinkMasses load_link_masses(const std::string& path) {
  const config::YamlFile file = config::YamlFile::load(path);
  const config::Fields root = file.root();
  root.allow_only({"total_mass_kg", "links"});
  LinkMasses masses;
  masses.source = path;
  masses.declared_total_kg = root.number("total_mass_kg", config::Range::positive(100.0));
  const config::Fields links = root.map("links");
  for (const std::string& name : links.keys()) {
    masses.links[name] = read_link(links.map(name));
  }
  if (masses.links.empty()) throw root.error("links", "must name at least one link");
  const double sum = masses.total_kg();
  if (std::abs(sum - masses.declared_total_kg) > 1e-3) {
    throw root.error("total_mass_kg", "is " + std::to_string(masses.declared_total_kg) +
                                          " kg but the links sum to " + std::to_string(sum) + " kg");
  }
  return masses;
}

}  // namespace naoloop::physics
