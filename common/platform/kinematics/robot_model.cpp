#include "platform/kinematics/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "platform/config/xml_text.h"
#include "platform/util/bounded_file.h"
#include "platform/util/input_error.h"

namespace naoloop::kinematics {
namespace {

Transformd to_transform(const urdf::Pose& pose) {
  Transformd t;
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  t.rotation = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

// Text before an XML declaration that is not at the start (a licence comment, as in some
// published NAO URDFs) makes the XML ill-formed; the declaration is dropped in that case.
std::string without_late_xml_declaration(std::string xml) {
  const auto decl = xml.find("<?xml");
  if (decl != std::string::npos && decl > 0) {
    const auto end = xml.find("?>", decl);
    if (end != std::string::npos) xml.erase(decl, end + 2 - decl);
  }
  return xml;
}

}  // namespace

std::vector<int> KinematicChain::slots_in(const std::vector<std::string>& names) const {
  std::vector<int> slots;
  for (const std::string& v : variables_) {
    const auto it = std::find(names.begin(), names.end(), v);
    if (it == names.end()) {
      throw std::invalid_argument("chain " + from_ + " -> " + to_ + " moves joint '" + v +
                                  "', which is not among the given joints");
    }
    slots.push_back(static_cast<int>(it - names.begin()));
  }
  return slots;
}

namespace {

// urdfdom says why a file does not parse through console_bridge (on stderr, with its own source
// lines). While parsing, its messages are collected instead, for the error that names the file.
class CollectedUrdfMessages final : public console_bridge::OutputHandler {
 public:
  CollectedUrdfMessages() { console_bridge::useOutputHandler(this); }
  ~CollectedUrdfMessages() override { console_bridge::restorePreviousOutputHandler(); }
  CollectedUrdfMessages(const CollectedUrdfMessages&) = delete;
  CollectedUrdfMessages& operator=(const CollectedUrdfMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

// The joints must form a tree: no joint whose parent is its child, no link with two parent joints,
// no loop. urdfdom links children to parents with shared pointers before it looks for the root, so
// a loop is both refused and leaked there; it is refused here first, naming the joint. The XML is
// read with urdfdom's own parser (TinyXML), so this sees exactly the joints urdfdom would; XML that
// does not parse is left to urdfdom, which says why.
void check_joint_tree(const std::string& xml, const std::string& source_name) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
  struct Parent {
    std::string link, joint;
  };
  std::map<std::string, Parent> parent_of;  // child link -> its parent link and joint
  for (const auto* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    const auto* parent = joint->FirstChildElement("parent");
    const auto* child = joint->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!name || !parent_link || !child_link) continue;  // urdfdom names what is missing
    const std::string field = std::string("joint '") + name + "'";
    if (std::string(parent_link) == child_link) {
      throw util::InputError(source_name, field,
                             std::string("link '") + child_link + "' is both its parent and its child");
    }
    const auto [it, inserted] = parent_of.emplace(child_link, Parent{parent_link, name});
    if (!inserted) {
      throw util::InputError(
          source_name, field,
          std::string("link '") + child_link + "' already has the parent joint '" + it->second.joint + "'");
    }
  }
  // Walk up from every link; a link already known to reach a root ends the walk (linear time).
  std::set<std::string> reaches_root;
  for (const auto& [start, unused] : parent_of) {
    std::set<std::string> path;
    std::string link = start;
    while (parent_of.count(link) && !reaches_root.count(link)) {
      if (!path.insert(link).second) {
        throw util::InputError(source_name, "joint '" + parent_of.at(link).joint + "'",
                               "the joints form a loop through link '" + link + "'");
      }
      link = parent_of.at(link).link;
    }
    reaches_root.insert(path.begin(), path.end());
  }
}

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, const std::string& source_name) {
  config::check_xml_text(xml, source_name);  // before TinyXML sees it: see xml_text.h
  check_joint_tree(xml, source_name);
  static std::mutex mutex;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(mutex);
  const CollectedUrdfMessages messages;
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) {
    throw util::InputError(
        source_name, "",
        "not a valid URDF" +
            (messages.first_error().empty() ? std::string() : ": " + messages.first_error()));
  }
  return urdf;
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path) {
  return from_urdf_string(util::read_bounded_file(path, config::kMaxXmlTextBytes, "URDF", "kMaxXmlTextBytes"),
                          path);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr urdf = parse_urdf(without_late_xml_declaration(xml), source_name);
  RobotModel model;
  model.name_ = urdf->getName();
  model.source_ = source_name;
  model.xml_ = xml;
  if (!urdf->getRoot()) throw std::invalid_argument("URDF '" + source_name + "' has no root link");
  model.root_ = urdf->getRoot()->name;
  for (const auto& [link_name, link] : urdf->links_) model.parent_joint_of_link_[link_name] = "";
  for (const auto& [joint_name, j] : urdf->joints_) {
    JointInfo info;
    info.name = joint_name;
    switch (j->type) {
      case urdf::Joint::REVOLUTE:
        info.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        info.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        info.type = JointType::kPrismatic;
        break;
      case urdf::Joint::FIXED:
        info.type = JointType::kFixed;
        break;
      default:
        throw std::invalid_argument("URDF '" + source_name + "': joint '" + joint_name +
                                    "' has a type this model does not support (floating/planar)");
    }
    info.parent_link = j->parent_link_name;
    info.child_link = j->child_link_name;
    info.origin = to_transform(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (info.movable()) {
      if (axis.norm() < 1e-9) {
        throw std::invalid_argument("URDF '" + source_name + "': joint '" + joint_name + "' has a zero axis");
      }
      info.axis = axis.normalized();
    }
    if (j->limits && info.type != JointType::kContinuous) {
      info.has_limits = true;
      info.lower = j->limits->lower;
      info.upper = j->limits->upper;
    }
    if (j->mimic) info.mimic = JointMimic{j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset};
    if (j->calibration && j->calibration->rising) info.calibration_rising_rad = *j->calibration->rising;
    model.parent_joint_of_link_[info.child_link] = joint_name;
    model.joints_.emplace(joint_name, std::move(info));
  }
  for (const auto& [name, info] : model.joints_) {
    if (info.mimic && !model.has_joint(info.mimic->master)) {
      throw std::invalid_argument("URDF '" + source_name + "': joint '" + name + "' mimics unknown joint '" +
                                  info.mimic->master + "'");
    }
  }
  return model;
}

bool RobotModel::has_link(const std::string& link) const { return parent_joint_of_link_.count(link) > 0; }

const JointInfo& RobotModel::joint(const std::string& name) const {
  const auto it = joints_.find(name);
  if (it == joints_.end())
    throw std::invalid_argument("robot model '" + name_ + "' has no joint '" + name + "'");
  return it->second;
}

const JointInfo* RobotModel::parent_joint(const std::string& link) const {
  const auto it = parent_joint_of_link_.find(link);
  if (it == parent_joint_of_link_.end()) {
    throw std::invalid_argument("robot model '" + name_ + "' has no link '" + link + "'");
  }
  return it->second.empty() ? nullptr : &joints_.at(it->second);
}

std::vector<std::string> RobotModel::movable_joints() const {
  std::vector<std::string> out;
  for (const auto& [name, info] : joints_) {
    if (info.movable()) out.push_back(name);
  }
  return out;
}

KinematicChain RobotModel::chain(const std::string& from, const std::string& to) const {
  // Joints from each link up to the root.
  auto path_to_root = [this](const std::string& link) {
    std::vector<const JointInfo*> path;
    for (const JointInfo* j = parent_joint(link); j != nullptr; j = parent_joint(j->parent_link)) {
      path.push_back(j);
      if (path.size() > joints_.size()) throw std::invalid_argument("URDF '" + source_ + "' has a loop");
    }
    return path;
  };
  std::vector<const JointInfo*> up = path_to_root(from);              // from -> root
  std::vector<const JointInfo*> down = path_to_root(to);              // to -> root
  while (!up.empty() && !down.empty() && up.back() == down.back()) {  // drop the common part
    up.pop_back();
    down.pop_back();
  }
  std::reverse(down.begin(), down.end());  // common ancestor -> to

  auto set_axis = [](KinematicChain::Step& step, const Eigen::Vector3d& axis) {
    step.axis = axis;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(std::abs(axis(i)) - 1.0) < 1e-15) {
        step.axis_index = i;
        step.axis_sign = axis(i) > 0 ? 1.0 : -1.0;
      }
    }
  };
  KinematicChain chain;
  chain.from_ = from;
  chain.to_ = to;
  Transformd pending;  // fixed transform not yet attached to a step
  auto add_variable = [&chain](const std::string& name) {
    const auto it = std::find(chain.variables_.begin(), chain.variables_.end(), name);
    if (it != chain.variables_.end()) return static_cast<int>(it - chain.variables_.begin());
    chain.variables_.push_back(name);
    return static_cast<int>(chain.variables_.size()) - 1;
  };
  // Walking up, child -> parent: T_child_parent = (T_origin * M(q))^-1 = M(-q) * T_origin^-1.
  for (const JointInfo* j : up) {
    if (j->movable()) {
      KinematicChain::Step step;
      step.fixed_before = pending;
      step.type = j->type;
      set_axis(step, j->axis);
      step.variable = add_variable(j->name);
      step.reverse = true;
      chain.steps_.push_back(step);
      pending = j->origin.inverse();
    } else {
      pending = pending * j->origin.inverse();
    }
  }
  // Walking down, parent -> child: T_origin * M(q).
  for (const JointInfo* j : down) {
    pending = pending * j->origin;
    if (j->movable()) {
      KinematicChain::Step step;
      step.fixed_before = pending;
      step.type = j->type;
      set_axis(step, j->axis);
      step.variable = add_variable(j->name);
      chain.steps_.push_back(step);
      pending = Transformd::Identity();
    }
  }
  chain.fixed_after_ = pending;
  return chain;
}

Transformd RobotModel::transform(const std::string& from, const std::string& to,
                                 const std::map<std::string, double>& joint_values,
                                 bool apply_calibration) const {
  for (const auto& [name, value] : joint_values) {
    const JointInfo& j = joint(name);  // throws for an unknown joint
    if (!j.movable()) throw std::invalid_argument("joint '" + name + "' is fixed and takes no value");
    if (j.mimic) {
      throw std::invalid_argument("joint '" + name + "' mimics '" + j.mimic->master + "'; give '" +
                                  j.mimic->master + "' instead");
    }
    (void)value;
  }
  const KinematicChain c = chain(from, to);
  std::vector<double> values;
  for (const std::string& v : c.variables()) {
    const JointInfo& j = joint(v);
    auto given = [&](const std::string& name) {
      const auto it = joint_values.find(name);
      return it == joint_values.end() ? 0.0 : it->second;
    };
    // A mimic joint copies its master's (measured) value; each joint then adds its own calibration.
    double q = j.mimic ? j.mimic->multiplier * given(j.mimic->master) + j.mimic->offset : given(j.name);
    if (apply_calibration && j.calibration_rising_rad) q += *j.calibration_rising_rad;
    values.push_back(q);
  }
  return c.transform(values.data());
}

}  // namespace naoloop::kinematics
