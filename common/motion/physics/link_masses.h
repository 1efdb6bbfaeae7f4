// Mass properties of the robot's links, from config/robots/nao_masses.yaml.
//
// File layout (every field required, unknown keys rejected):
//   total_mass_kg: 5.305354          # must equal the sum of the links' masses within 1 g
//   links:
//     <link>:                        # a link of the URDF that moves as one body
//       mass_kg: 1.04956             # > 0
//       com_m: [x, y, z]             # centre of mass in the link's frame, metres
//       inertia_kg_m2: {xx, yy, zz, xy, xz, yz}   # about the centre of mass, link frame axes;
//                                    # positive definite (principal moments > 0, triangle inequality)
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

namespace naoloop::physics {

struct LinkInertial {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();          // in the link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  // about the CoM, link frame axes
};

struct LinkMasses {
  std::string source;  // the file it was read from
  double declared_total_kg = 0.0;
  std::map<std::string, LinkInertial> links;

  double total_kg() const;  // the sum of the links
};

// Throws util::InputError naming the file and the field for any problem.
LinkMasses load_link_masses(const std::string& path);

}  // namespace naoloop::physics
