#include "platform/security/access_rules.h"

#include <fnmatch.h>

#include <sstream>

namespace naoloop::security {
namespace {

constexpr const char* kMaxDomain = "232";

const char* kind_text(Protection p) {
  switch (p) {
    case Protection::kNone:
      return "NONE";
    case Protection::kSign:
      return "SIGN";
    case Protection::kEncrypt:
      return "ENCRYPT";
  }
  return "NONE";
}

bool matches(std::string_view pattern, std::string_view topic) {
  return ::fnmatch(std::string(pattern).c_str(), std::string(topic).c_str(), FNM_NOESCAPE) == 0;
}

std::string escape_comment(std::string_view text) {
  std::string out(text);
  for (std::size_t at = out.find("--"); at != std::string::npos; at = out.find("--", at))
    out.replace(at, 2, "- ");
  return out;
}

}  // namespace

std::string_view role_name(Role role) { return role == Role::kRobot ? "robot" : "station"; }

const std::vector<TopicProtection>& topic_protections() {
  using P = Protection;
  static const std::vector<TopicProtection> kRules = {
      {"naoloop/calibration_offsets", P::kSign, P::kEncrypt,
       "what a robot applies to every joint reading: encrypted (another team learns nothing of the "
       "robot's wear) and signed submessages (no forged heartbeat or gap)"},
      {"naoloop/calibration_result", P::kSign, P::kEncrypt,
       "every solve's offsets, applied or not: as the offsets"},
      {"naoloop/calibration_command", P::kSign, P::kEncrypt,
       "moves the robot's joints: encrypted, and signed submessages so none is skipped or replayed"},
      {"naoloop/calibration_sample", P::kSign, P::kEncrypt,
       "the robot's measured poses and detections, the solver's input: encrypted"},
      {"naoloop/walk_request", P::kSign, P::kEncrypt, "a command to the robot: as the calibration commands"},
      {"naoloop/push_command", P::kSign, P::kEncrypt,
       "a command to the (simulated) robot: as the calibration commands"},
      {"naoloop/joint_command", P::kNone, P::kSign,
       "100 Hz between the robot's own processes, best effort: signed (no foreign writer moves a joint), "
       "not encrypted (joint targets are no secret)"},
      {"naoloop/camera_image", P::kNone, P::kSign,
       "the largest samples (up to 2.4 MB): signed, not encrypted (the field is visible to everyone)"},
      {"naoloop/*", P::kNone, P::kSign,
       "state, detections, status and team messages: signed (origin and integrity), not encrypted (what "
       "they carry is public at a match)"},
      {"*", P::kNone, P::kSign,
       "any other topic: authenticated participants only, access-controlled and signed; stations may use "
       "it, robots may not (their permissions name their topics)"},
  };
  return kRules;
}

const std::vector<RobotAccess>& robot_access() {
  static const std::vector<RobotAccess> kAccess = {
      // Denied first (explicit, though the default denies too).
      {"naoloop/calibration_offsets", false, true,
       "only a station publishes offsets; the robot applies its own"},
      {"naoloop/calibration_result", false, false, "the solver's output, the station's alone"},
      {"naoloop/calibration_command", false, true, "only a station commands calibration poses"},
      {"naoloop/calibration_sample", true, false, "robots may publish samples; only the station reads them"},
      {"naoloop/walk_request", false, true, "walk requests come from the station"},
      {"naoloop/push_command", false, true, "pushes on the simulated robot come from the station"},
      {"naoloop/team_perception", false, true, "the simulator (a station) writes every robot's perception"},
      // The robot's own data.
      {"naoloop/joint_state", true, true,
       "the robot's joints; read back to refuse a second robot with its id"},
      {"naoloop/inertial_state", true, true, "the robot's IMU; read by its stability service"},
      {"naoloop/foot_pressure", true, true, "the robot's FSRs; read by its stability service"},
      {"naoloop/camera_image", true, true, "the robot's images; read by its marker detection"},
      {"naoloop/marker_detection", true, true, "the robot's detections"},
      {"naoloop/calibration_status", true, false, "the robot reports its calibration state"},
      {"naoloop/joint_command", true, true, "the robot's stability service drives its sensing backend"},
      {"naoloop/stability_state", true, true, "the robot's balance state"},
      {"naoloop/team_state", true, true, "team messages: each robot writes its own and reads its mates'"},
      {"naoloop/team_decision", true, true, "team messages: roles"},
      {"naoloop/game_control", true, true, "the GameController state a robot relays"},
      {"naoloop/field_features", true, true,
       "the robot's feature detection writes what its cameras show; its localization reads it"},
      {"naoloop/odometry", true, true,
       "the robot's walking engine writes its odometry; its localization reads it"},
      {"naoloop/robot_pose", true, true,
       "the robot's localization writes its pose; its team service reads it (teammates' come by team "
       "message)"},
      {"naoloop/ball_estimate", true, true,
       "the robot's localization writes the ball it sees; its team service reads it into its team messages"},
      {"naoloop/team_ball", true, true,
       "the robot's team service writes the ball its teammates told; its localization reads it"},
  };
  return kAccess;
}

const TopicProtection& protection_for(std::string_view topic) {
  for (const auto& rule : topic_protections()) {
    if (matches(rule.topic, topic)) return rule;
  }
  return topic_protections().back();
}

const RobotAccess* robot_access_for(std::string_view topic) {
  for (const auto& access : robot_access()) {
    if (matches(access.topic, topic)) return &access;
  }
  return nullptr;
}

std::string governance_xml() {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<!-- naoloop team governance (DDS Security 1.1, Fast DDS builtin Access-Permissions).\n"
         "     Written by `naoloop security governance`; signed by the team's permissions CA. -->\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
         "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      <domains><id_range><min>0</min><max>"
      << kMaxDomain
      << "</max></id_range></domains>\n"
         "      <!-- Another team's participants, and anything without a certificate of this team's\n"
         "           identity CA, are not matched at all. -->\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <!-- A participant joins only with permissions signed by the team's permissions CA. -->\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <!-- Discovery and liveliness signed: no forged endpoint or liveliness assertion; not\n"
         "           encrypted, the topic names are no secret. -->\n"
         "      <discovery_protection_kind>SIGN</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>SIGN</liveliness_protection_kind>\n"
         "      <!-- No whole-message protection: the topic rules protect payloads and submessages, and\n"
         "           a second layer would only add cost on the image path. -->\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n";
  for (const auto& rule : topic_protections()) {
    xml << "        <!-- " << escape_comment(rule.reason) << " -->\n"
        << "        <topic_rule>\n"
        << "          <topic_expression>" << rule.topic << "</topic_expression>\n"
        << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
        << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
        << "          <enable_read_access_control>true</enable_read_access_control>\n"
        << "          <enable_write_access_control>true</enable_write_access_control>\n"
        << "          <metadata_protection_kind>" << kind_text(rule.metadata)
        << "</metadata_protection_kind>\n"
        << "          <data_protection_kind>" << kind_text(rule.data) << "</data_protection_kind>\n"
        << "        </topic_rule>\n";
  }
  xml << "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
  return xml.str();
}

std::string permissions_xml(const std::string& grant_name, const std::string& subject_rfc2253, Role role,
                            const Validity& validity) {
  std::ostringstream xml;
  const std::string domains =
      std::string("<domains><id_range><min>0</min><max>") + kMaxDomain + "</max></id_range></domains>";
  xml << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<!-- naoloop permissions of one "
      << role_name(role) << " (written by `naoloop security add-" << role_name(role)
      << "`; signed by the team's permissions CA). -->\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
         "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\""
      << grant_name << "\">\n"
      << "      <subject_name>" << subject_rfc2253 << "</subject_name>\n"
      << "      <validity><not_before>" << utc_time_text(validity.not_before_s) << "</not_before><not_after>"
      << utc_time_text(validity.not_after_s) << "</not_after></validity>\n";
  if (role == Role::kStation) {
    xml << "      <!-- A station runs the solver, the front end and the tools (record, replay, echo): every\n"
           "           topic, those not named in the governance included. -->\n"
           "      <allow_rule>\n"
           "        "
        << domains
        << "\n"
           "        <publish><topics><topic>*</topic></topics></publish>\n"
           "        <subscribe><topics><topic>*</topic></topics></subscribe>\n"
           "      </allow_rule>\n";
  } else {
    auto list = [&](bool allowed, bool publish) {
      std::string topics;
      for (const auto& a : robot_access()) {
        if ((publish ? a.publish : a.subscribe) == allowed) {
          topics += "          <!-- " + escape_comment(a.reason) + " -->\n          <topic>" +
                    std::string(a.topic) + "</topic>\n";
        }
      }
      return topics;
    };
    xml << "      <!-- What a robot must never do, denied by name. -->\n"
           "      <deny_rule>\n"
           "        "
        << domains << "\n        <publish><topics>\n"
        << list(false, true) << "        </topics></publish>\n        <subscribe><topics>\n"
        << list(false, false)
        << "        </topics></subscribe>\n"
           "      </deny_rule>\n"
           "      <!-- What a robot does. -->\n"
           "      <allow_rule>\n"
           "        "
        << domains << "\n        <publish><topics>\n"
        << list(true, true) << "        </topics></publish>\n        <subscribe><topics>\n"
        << list(true, false)
        << "        </topics></subscribe>\n"
           "      </allow_rule>\n";
  }
  xml << "      <!-- Any topic no rule names: denied. -->\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
  return xml.str();
}

}  // namespace naoloop::security
