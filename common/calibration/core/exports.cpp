#include "calibration/core/exports.h"

#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "platform/util/angles.h"

namespace naoloop::calibration {
namespace {

std::string number(double value, int precision = 9) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

std::string degrees(double rad) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << util::rad_to_deg(rad) << "deg";
  return out.str();
}

// The joint offsets each URDF joint gets.
std::map<std::string, double> joint_offsets(const CalibrationResult& r) {
  const ParamVector& p = r.estimate_rad;
  std::map<std::string, double> out;
  out["LHipYawPitch"] = p[kHipYawPitch];
  out["RHipYawPitch"] = p[kHipYawPitch] + p[kRHipYawPitchDelta];
  for (int i = 1; i < 6; ++i) {
    out[kinematics::kLeftLegJointNames[i]] = p[kLHipRoll + i - 1];
    out[kinematics::kRightLegJointNames[i]] = p[kRHipRoll + i - 1];
  }
  out["HeadYaw"] = p[kHeadYaw];
  out["HeadPitch"] = p[kHeadPitch];
  return out;
}

std::string verdict_text(const CalibrationResult& r) {
  if (r.verdict.accepted) return "accepted";
  std::string s = "rejected:";
  for (const std::string& reason : r.verdict.reasons) s += " " + reason + ";";
  return s;
}

}  // namespace

std::string calibrated_urdf(const kinematics::NaoModel& model, const CalibrationResult& result) {
  std::string xml = model.robot().urdf_xml();
  const auto decl = xml.find("<?xml");
  if (decl != std::string::npos && decl > 0) {  // a declaration after a comment is not well-formed XML
    const auto end = xml.find("?>", decl);
    if (end != std::string::npos) xml.erase(decl, end + 2 - decl);
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("cannot parse the URDF '" + model.robot().source() + "' for export");
  }
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error("URDF '" + model.robot().source() + "' has no <robot> element");

  const std::map<std::string, double> offsets = joint_offsets(result);
  std::map<std::string, const double*> camera_child;  // camera body link -> its x, y, z correction
  camera_child[model.camera_frame(kinematics::CameraId::kTop)] = &result.estimate_rad[kTopCameraX];
  camera_child[model.camera_frame(kinematics::CameraId::kBottom)] = &result.estimate_rad[kBottomCameraX];
  int cameras_done = 0;
  for (tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    if (!name) continue;
    const auto offset = offsets.find(name);
    if (offset != offsets.end()) {
      while (tinyxml2::XMLElement* old = joint->FirstChildElement("calibration")) joint->DeleteChild(old);
      tinyxml2::XMLElement* calibration = doc.NewElement("calibration");
      calibration->SetAttribute("rising", number(offset->second, 12).c_str());
      joint->InsertEndChild(calibration);
    }
    const tinyxml2::XMLElement* child = joint->FirstChildElement("child");
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (child_link && camera_child.count(child_link)) {
      const std::string type = joint->Attribute("type") ? joint->Attribute("type") : "";
      if (type != "fixed") throw std::runtime_error(std::string("camera joint '") + name + "' is not fixed");
      const kinematics::JointInfo& info = model.robot().joint(name);
      const double* c = camera_child[child_link];
      const Eigen::Matrix3d corrected = info.origin.rotation * kinematics::rotation_z(c[2]) *
                                        kinematics::rotation_y(c[1]) * kinematics::rotation_x(c[0]);
      const Eigen::Vector3d rpy = kinematics::rpy_from_rotation(corrected);
      tinyxml2::XMLElement* origin = joint->FirstChildElement("origin");
      if (!origin) {
        origin = doc.NewElement("origin");
        joint->InsertFirstChild(origin);
        origin->SetAttribute("xyz", "0 0 0");
      }
      origin->SetAttribute(
          "rpy", (number(rpy.x(), 15) + " " + number(rpy.y(), 15) + " " + number(rpy.z(), 15)).c_str());
      ++cameras_done;
    }
  }
  if (cameras_done != 2) throw std::runtime_error("URDF export: did not find both camera joints");
  std::ostringstream comment;
  comment
      << " Calibrated by naoloop for robot '" << result.robot_id << "' (" << verdict_text(result)
      << "). Joint offsets as <calibration rising> (true = measured + rising); camera corrections folded into"
      << " the camera joints. HipYawPitch: " << result.hip_yaw_pitch_model
      << ". Inertial offsets (reading - true): roll " << degrees(result.estimate_rad[kImuRoll]) << ", pitch "
      << degrees(result.estimate_rad[kImuPitch]) << ". ";
  robot->InsertFirstChild(doc.NewComment(comment.str().c_str()));
  // One declaration, first: the source's own is dropped (two would not be well-formed XML).
  for (tinyxml2::XMLNode* node = doc.FirstChild(); node;) {
    tinyxml2::XMLNode* next = node->NextSibling();
    if (node->ToDeclaration()) doc.DeleteNode(node);
    node = next;
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string("<?xml version=\"1.0\"?>\n") + printer.CStr();
}

std::string bhuman_joint_calibration(const CalibrationResult& result) {
  const std::map<std::string, double> offsets = joint_offsets(result);
  // B-Human's joint order and names.
  static const std::pair<const char*, const char*> kJoints[] = {
      {"headYaw", "HeadYaw"},         {"headPitch", "HeadPitch"},   {"lShoulderPitch", nullptr},
      {"lShoulderRoll", nullptr},     {"lElbowYaw", nullptr},       {"lElbowRoll", nullptr},
      {"lWristYaw", nullptr},         {"lHand", nullptr},           {"rShoulderPitch", nullptr},
      {"rShoulderRoll", nullptr},     {"rElbowYaw", nullptr},       {"rElbowRoll", nullptr},
      {"rWristYaw", nullptr},         {"rHand", nullptr},           {"lHipYawPitch", "LHipYawPitch"},
      {"lHipRoll", "LHipRoll"},       {"lHipPitch", "LHipPitch"},   {"lKneePitch", "LKneePitch"},
      {"lAnklePitch", "LAnklePitch"}, {"lAnkleRoll", "LAnkleRoll"}, {"rHipYawPitch", "RHipYawPitch"},
      {"rHipRoll", "RHipRoll"},       {"rHipPitch", "RHipPitch"},   {"rKneePitch", "RKneePitch"},
      {"rAnklePitch", "RAnklePitch"}, {"rAnkleRoll", "RAnkleRoll"},
  };
  std::ostringstream out;
  out << "// Joint offsets for robot '" << result.robot_id << "', written by naoloop ("
      << verdict_text(result)
      << ").\n// B-Human convention: angle = sensor - offset, so offset = -(naoloop dq, true = measured + "
         "dq).\n"
      << "// HipYawPitch: " << result.hip_yaw_pitch_model << ".\n// Arms are not calibrated (0).\n"
      << "offsets = {\n";
  for (const auto& [bhuman, ours] : kJoints) {
    const double dq = ours ? offsets.at(ours) : 0.0;
    out << "  " << bhuman << " = " << degrees(dq == 0.0 ? 0.0 : -dq) << ";\n";
  }
  out << "};\n";
  return out.str();
}

std::string bhuman_camera_calibration(const CalibrationResult& result) {
  const ParamVector& p = result.estimate_rad;
  auto xyz = [&](int first) {
    return "{x = " + degrees(p[first]) + "; y = " + degrees(p[first + 1]) + "; z = " + degrees(p[first + 2]) +
           ";}";
  };
  auto neg = [](double v) { return v == 0.0 ? 0.0 : -v; };
  std::ostringstream out;
  out << "// Camera and body rotation corrections for robot '" << result.robot_id << "', written by naoloop ("
      << verdict_text(result) << ").\n"
      << "// Camera corrections rotate about the camera frame (x forward along the optical axis, y left, z "
         "up),\n"
      << "// R = Rz(z) * Ry(y) * Rx(x), applied after the nominal head -> camera rotation.\n"
      << "// bodyRotationCorrection = -(inertial offset): the correction added to the inertial unit's torso "
         "angles.\n"
      << "cameraRotationCorrections = {\n"
      << "  upper = " << xyz(kTopCameraX) << "\n"
      << "  lower = " << xyz(kBottomCameraX) << "\n"
      << "};\n"
      << "bodyRotationCorrection = {x = " << degrees(neg(p[kImuRoll]))
      << "; y = " << degrees(neg(p[kImuPitch])) << ";};\n";
  return out.str();
}

std::string calibration_yaml(const CalibrationResult& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "robot_id" << YAML::Value << r.robot_id;
  out << YAML::Key << "accepted" << YAML::Value << r.verdict.accepted;
  out << YAML::Key << "reasons" << YAML::Value << YAML::BeginSeq;
  for (const std::string& reason : r.verdict.reasons) out << reason;
  out << YAML::EndSeq;
  out << YAML::Key << "hip_yaw_pitch_model" << YAML::Value << r.hip_yaw_pitch_model;
  out << YAML::Key << "convention" << YAML::Value
      << "joints: true = measured + offset; cameras: R = Rz(z) Ry(y) Rx(x) in the camera frame; imu: reading "
         "- true";
  out << YAML::Key << "parameters_deg" << YAML::Value << YAML::BeginMap;
  for (int i = 0; i < kNumParams; ++i) {
    out << YAML::Key << kParamNames[i] << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "estimate" << YAML::Value << util::rad_to_deg(r.estimate_rad[i]);
    out << YAML::Key << "std" << YAML::Value;
    if (std::isfinite(r.std_rad[i])) {
      out << util::rad_to_deg(r.std_rad[i]);
    } else {
      out << YAML::Null;
    }
    out << YAML::Key << "estimated" << YAML::Value << r.enabled[i];
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "statistics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "converged" << YAML::Value << r.converged;
  out << YAML::Key << "starts_tried" << YAML::Value << r.starts_tried;
  out << YAML::Key << "rms_px" << YAML::Value << r.rms_px;
  out << YAML::Key << "max_px" << YAML::Value << r.max_px;
  out << YAML::Key << "max_loop_position_mm" << YAML::Value << r.max_loop_position_m * 1e3;
  out << YAML::Key << "condition_number" << YAML::Value << r.condition_number;
  out << YAML::Key << "reduced_chi2" << YAML::Value << r.reduced_chi2;
  out << YAML::Key << "joint_sigma_deg" << YAML::Value << util::rad_to_deg(r.joint_sigma_rad);
  if (r.task_std.available) {
    out << YAML::Key << "ground_std_1m_mm" << YAML::Value << r.task_std.ground_1m_m * 1e3;
    out << YAML::Key << "ground_std_3m_mm" << YAML::Value << r.task_std.ground_3m_m * 1e3;
    out << YAML::Key << "torso_roll_std_deg" << YAML::Value << util::rad_to_deg(r.task_std.torso_roll_rad);
    out << YAML::Key << "torso_pitch_std_deg" << YAML::Value << util::rad_to_deg(r.task_std.torso_pitch_rad);
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string("# naoloop calibration result\n") + out.c_str() + "\n";
}

namespace {

using nlohmann::json;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json parameters_json(const CalibrationResult& r) {
  json out = json::array();
  for (int i = 0; i < kNumParams; ++i) {
    json p = {{"name", kParamNames[i]},
              {"estimated", static_cast<bool>(r.enabled[i])},
              {"estimate_deg", util::rad_to_deg(r.estimate_rad[i])},
              {"std_deg", finite_or_null(util::rad_to_deg(r.std_rad[i]))},
              {"description", param_description(i)}};
    if (r.truth_rad) p["truth_deg"] = util::rad_to_deg((*r.truth_rad)[i]);
    out.push_back(p);
  }
  return out;
}

json covariance_json(const CalibrationResult& r) {
  json cov = json::array();
  for (Eigen::Index row = 0; row < r.covariance_rad2.rows(); ++row) {
    json line = json::array();
    for (Eigen::Index col = 0; col < r.covariance_rad2.cols(); ++col)
      line.push_back(r.covariance_rad2(row, col));
    cov.push_back(line);
  }
  json cov_names = json::array();
  for (int p : r.covariance_params) cov_names.push_back(kParamNames[p]);
  return {{"parameters", cov_names}, {"matrix", cov}, {"std_scale", r.std_scale}};
}

json stages_json(const CalibrationResult& r) {
  json out = json::array();
  for (const StageReport& s : r.stages) {
    out.push_back({{"name", s.name},
                   {"start", s.start},
                   {"termination", s.termination},
                   {"iterations", s.iterations},
                   {"initial_cost", s.initial_cost},
                   {"final_cost", s.final_cost},
                   {"time_s", s.time_s}});
  }
  return out;
}

json samples_json(const CalibrationResult& r) {
  json out = json::array();
  for (const SampleStats& s : r.samples) {
    out.push_back({{"id", s.id},
                   {"camera", s.camera},
                   {"corners", s.corners},
                   {"rms_px", s.rms_px},
                   {"max_px", s.max_px},
                   {"ground_rms_mm", finite_or_null(s.ground_rms_m * 1e3)},
                   {"loop_position_mm", s.loop_position_m * 1e3},
                   {"loop_rotation_deg", util::rad_to_deg(s.loop_rotation_rad)},
                   {"inertial_roll_deg", util::rad_to_deg(s.inertial_roll_rad)},
                   {"inertial_pitch_deg", util::rad_to_deg(s.inertial_pitch_rad)}});
  }
  return out;
}

json corners_json(const CalibrationResult& r) {
  json out = json::array();
  for (const CornerStats& c : r.corners) {
    out.push_back({{"sample", c.sample},
                   {"id", c.corner_id},
                   {"du_px", finite_or_null(c.reprojection_px.x())},
                   {"dv_px", finite_or_null(c.reprojection_px.y())},
                   {"ground_dx_mm", finite_or_null(c.ground_m.x() * 1e3)},
                   {"ground_dy_mm", finite_or_null(c.ground_m.y() * 1e3)}});
  }
  return out;
}

}  // namespace

std::string result_json(const CalibrationResult& r) {
  json j;
  j["format"] = "naoloop-calibration-result";
  j["version"] = 1;
  j["robot_id"] = r.robot_id;
  j["verdict"] = {{"accepted", r.verdict.accepted}, {"reasons", r.verdict.reasons}};
  j["notes"] = r.notes;
  j["hip_yaw_pitch_model"] = r.hip_yaw_pitch_model;
  j["diff"] = name_of(r.diff);
  j["corner_residual"] = name_of(r.corner_residual);
  j["parameters"] = parameters_json(r);
  j["covariance_rad2"] = covariance_json(r);
  j["convergence"] = {{"converged", r.converged},
                      {"termination", r.termination},
                      {"starts_tried", r.starts_tried},
                      {"chosen_start", r.chosen_start},
                      {"final_cost", r.final_cost},
                      {"reduced_chi2", finite_or_null(r.reduced_chi2)},
                      {"condition_number", finite_or_null(r.condition_number)},
                      {"residuals", r.residuals},
                      {"free_parameters", r.free_parameters},
                      {"solve_time_s", r.solve_time_s}};
  j["stages"] = stages_json(r);
  j["statistics"] = {{"rms_px", r.rms_px},
                     {"max_px", r.max_px},
                     {"ground_rms_mm", finite_or_null(r.ground_rms_m * 1e3)},
                     {"max_loop_position_mm", r.max_loop_position_m * 1e3},
                     {"max_loop_rotation_deg", util::rad_to_deg(r.max_loop_rotation_rad)},
                     {"joint_sigma_deg", util::rad_to_deg(r.joint_sigma_rad)}};
  if (r.task_std.available) {
    j["task_std"] = {
        {"ground_mm", {{"1m", r.task_std.ground_1m_m * 1e3}, {"3m", r.task_std.ground_3m_m * 1e3}}},
        {"torso_roll_deg", util::rad_to_deg(r.task_std.torso_roll_rad)},
        {"torso_pitch_deg", util::rad_to_deg(r.task_std.torso_pitch_rad)}};
  }
  j["samples"] = samples_json(r);
  j["corners"] = corners_json(r);
  return j.dump(2);
}

ExportPaths write_exports(const std::string& directory, const kinematics::NaoModel& model,
                          const CalibrationResult& result) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw std::runtime_error("cannot create export directory '" + directory + "': " + error.message());
  const std::filesystem::path dir(directory);
  ExportPaths paths{(dir / "nao_calibrated.urdf").string(), (dir / "jointCalibration.cfg").string(),
                    (dir / "cameraCalibration.cfg").string(), (dir / "calibration.yaml").string()};
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    out << text;
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
  };
  write(paths.urdf, calibrated_urdf(model, result));
  write(paths.joint_cfg, bhuman_joint_calibration(result));
  write(paths.camera_cfg, bhuman_camera_calibration(result));
  write(paths.yaml, calibration_yaml(result));
  return paths;
}

}  // namespace naoloop::calibration
