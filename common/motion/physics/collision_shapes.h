// The collision geometry of each link, in the link's frame (MJCF <geom> elements).
//
// Required: the foot boxes (foot_geometry.h), the only shapes meant to touch the floor in normal
// use. The rest are coarse capsules, boxes and a sphere sized from the NAO's outline, so a fallen
// robot rests on its torso, head, arms and legs instead of sinking through the floor. They carry no
// mass (the masses file does) and collide with the floor only, never with each other.
#pragma once

#include <string>

namespace naoloop::physics {

inline constexpr const char* kLeftFootGeom = "l_foot";
inline constexpr const char* kRightFootGeom = "r_foot";
inline constexpr const char* kFloorGeom = "floor";

// The <geom .../> lines for `link` ("" when it has none), each line indented by `indent`, of the default
// class `geom_class`; named geoms (the feet) carry `name_prefix` (one robot's in a model of several).
std::string collision_geoms(const std::string& link, const std::string& indent,
                            const std::string& geom_class = "robot", const std::string& name_prefix = "");

}  // namespace naoloop::physics
