// Who may do what on the team's topics, written once: the governance document (how each topic is
// protected) and the permissions document of each role (which topics it may publish and read).
//
// Roles: a robot publishes what it measures and decides (its state, images, detections, samples,
// calibration status, team messages) and reads commands and offsets; a station (the team's laptop:
// solver, front end, tools) publishes and reads every topic. Only a station publishes calibration
// commands, offsets and results, walk requests, pushes and the simulated perception; only a
// station reads calibration samples and results.
//
// Protection (governance): every participant authenticated (no unauthenticated participant
// joins), discovery and liveliness signed, every payload at least signed (origin and integrity);
// offsets, calibration commands, samples, walk requests and pushes encrypted as well, with signed
// submessages (a forged heartbeat or gap cannot make a reader skip a command).
//
// A topic these tables do not name (one a later change adds) falls under the catch-all rule `*`:
// access-controlled and signed, allowed to stations (their grant allows `*`) and DENIED to robots
// (their grant lists topics; Fast DDS denies what no rule names). Name a new topic here to give
// robots access to it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "platform/security/certificates.h"

namespace naoloop::security {

enum class Role { kRobot, kStation };
std::string_view role_name(Role role);  // "robot", "station"

// How a topic's traffic is protected (DDS Security ProtectionKind).
enum class Protection { kNone, kSign, kEncrypt };

struct TopicProtection {
  std::string_view topic;  // a topic name or a pattern (fnmatch, as Fast DDS matches it)
  Protection metadata;     // submessages (data, heartbeats, gaps, acknacks)
  Protection data;         // the serialized payload
  std::string_view reason;
};

struct RobotAccess {
  std::string_view topic;
  bool publish;
  bool subscribe;
  std::string_view reason;
};

// The governance's topic rules, first match wins (the catch-all `*` last).
const std::vector<TopicProtection>& topic_protections();
// The robot role's access per topic; a station may do everything.
const std::vector<RobotAccess>& robot_access();

// The protection and robot access that apply to `topic` (a topic name), by the same first-match rule
// Fast DDS uses; `robot_access_for` returns nullptr where robots have no rule (denied).
const TopicProtection& protection_for(std::string_view topic);
const RobotAccess* robot_access_for(std::string_view topic);

// The governance document (domains 0-232), with the reasons as XML comments.
std::string governance_xml();

// The permissions document granting `subject_rfc2253` (the certificate's subject) the rights of
// `role` on every domain during `validity`.
std::string permissions_xml(const std::string& grant_name, const std::string& subject_rfc2253, Role role,
                            const Validity& validity);

}  // namespace naoloop::security
