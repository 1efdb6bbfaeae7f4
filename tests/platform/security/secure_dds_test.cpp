// DDS Security with real processes: a secured robot (naoloop-sensing) is heard only by its team;
// a participant without credentials, another team's valid identity and a robot identity with
// forged permissions discover none of its endpoints and receive none of its samples; only a station
// changes its offsets; an expired certificate is refused by the check and by Fast DDS itself.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <thread>

#include "calibration/wire/calibration_codec.h"
#include "platform/dds/dds_security.h"
#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/security/pem_files.h"
#include "platform/security/smime.h"
#include "platform/security/team_pki.h"
#include "platform/util/child_process.h"
#include "security_test_dir.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using security::TeamPaths;

const std::string kBin = NAOLOOP_BIN_DIR;

dds::DdsOptions secure_options(int domain, const std::string& dir, const std::string& identity) {
  dds::DdsOptions options(domain, "loopback");
  options.security_dir = dir;
  options.security_identity = identity;
  return options;
}

// Counts the samples a participant receives of the robot's joint state and camera images, and the
// offsets version the robot reports applying.
struct Eavesdropper {
  Eavesdropper(const dds::DdsOptions& options, const std::string& name)
      : name(name),
        participant(options, name, &monitor),
        joints(participant, dds::topics::kJointState,
               [this](const msg::JointState& m, const fdds::SampleInfo&) {
                 ++joint_samples;
                 offsets_version = m.offsets_version();
               }),
        images(participant, dds::topics::kCameraImage,
               [this](const msg::CameraImage&, const fdds::SampleInfo&) { ++image_samples; }) {}
  // Participants other than this one that write a team topic.
  std::size_t discovered_naoloop_writers() const {
    std::size_t writers = 0;
    for (const auto& topic : monitor.topics()) {  // another participant's writers (not this one's own)
      if (topic.name.rfind("naoloop/", 0) != 0) continue;
      for (const auto& writer : topic.writer_participants) writers += writer != name ? 1 : 0;
    }
    return writers;
  }
  // Waits until the robot reports `version` (true) or `wait` passed (false).
  bool reports_offsets_version(std::uint32_t version, std::chrono::milliseconds wait) const {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < deadline) {
      if (offsets_version.load() == version && joint_samples.load() > 0) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }
  std::string name;
  dds::DiscoveryMonitor monitor;
  dds::Participant participant;
  std::atomic<int> joint_samples{0};
  std::atomic<int> image_samples{0};
  std::atomic<std::uint32_t> offsets_version{0};
  dds::JointStateReader joints;
  dds::CameraImageReader images;
};

offsets::RobotOffsets offsets_of(const std::string& robot, std::uint32_t version,
                                 const std::string& station) {
  offsets::RobotOffsets o;
  o.robot_id = robot;
  o.version = version;
  o.station_id = station;
  o.joint_offset_rad[8] = 0.02;
  o.accepted = true;
  o.verdict = "accepted";
  return o;
}

// A security directory for `identity` of `team` whose permissions (station rights) and governance
// are signed by `other`'s permissions CA: what a robot's stolen key with forged permissions gives.
std::string forged_team(const TeamPaths& team, const TeamPaths& other, const std::string& identity,
                        const std::string& dir) {
  const TeamPaths forged(dir);
  fs::create_directories(forged.identity_dir(identity));
  fs::copy_file(team.identity_ca(), forged.identity_ca());
  fs::copy_file(team.certificate(identity), forged.certificate(identity));
  fs::copy_file(team.private_key(identity), forged.private_key(identity));
  fs::copy_file(other.permissions_ca(), forged.permissions_ca());
  fs::copy_file(other.governance(), forged.governance());
  const auto other_ca = security::read_certificate(other.permissions_ca());
  const auto other_key = security::read_private_key(other.permissions_ca_key());
  const auto certificate = security::read_certificate(team.certificate(identity));
  const std::string permissions =
      security::permissions_xml(identity, security::subject_rfc2253(certificate.get()),
                                security::Role::kStation, security::validity_for_days(1));
  security::write_text_file(forged.permissions(identity),
                            security::sign_smime(permissions, other_ca.get(), other_key.get()), 0644);
  return dir;
}

TEST(SecureDds, OnlyTheTeamHearsTheRobotAndOnlyAStationChangesItsOffsets) {
  security::TestDir dir("team");
  const TeamPaths team(dir.str("team"));
  const TeamPaths other(dir.str("other"));
  security::make_run_team(team.dir, {"nao-s", "nao-t"}, "station-1");
  security::make_run_team(other.dir, {"nao-s"}, "station-1");  // another team, the same names
  const int domain = 192;
  util::ChildProcess robot({kBin + "/naoloop-sensing", "--robot", "nao-s", "--domain", std::to_string(domain),
                            "--config-dir", dir.str("robot"), "--image-rate-hz", "2", "--image-width", "320",
                            "--image-height", "240", "--security", team.dir, "--security-identity", "nao-s"},
                           false, true);
  Eavesdropper station(secure_options(domain, team.dir, "station-1"), "station");
  Eavesdropper unauthenticated(dds::DdsOptions(domain, "loopback"), "no-credentials");
  Eavesdropper foreign(secure_options(domain, other.dir, "station-1"), "foreign-station");
  const std::string forged_dir = forged_team(team, other, "nao-t", dir.str("forged"));
  Eavesdropper forged(secure_options(domain, forged_dir, "nao-t"), "forged-permissions");

  // The team's station hears the robot: its joint state, its images, and that it applies version 0.
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while ((station.joint_samples == 0 || station.image_samples == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GT(station.joint_samples.load(), 0) << "the team's station heard nothing of its robot";
  ASSERT_GT(station.image_samples.load(), 0);
  EXPECT_GT(station.discovered_naoloop_writers(), 0u);
  EXPECT_EQ(station.offsets_version.load(), 0u);

  // A robot identity of the team cannot even create an offsets writer (its own permissions deny it).
  dds::Participant robot_identity(secure_options(domain, team.dir, "nao-t"), "robot-identity");
  EXPECT_THROW(dds::CalibrationOffsetsWriter(robot_identity, dds::topics::kCalibrationOffsets),
               std::runtime_error);
  // With forged station permissions it can, locally; the robot refuses to match it.
  dds::CalibrationOffsetsWriter forged_writer(forged.participant, dds::topics::kCalibrationOffsets);
  ASSERT_TRUE(forged_writer.write(wire::to_message(offsets_of("nao-s", 7, "forged"))));
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(forged_writer.matched_readers(), 0);
  EXPECT_FALSE(station.reports_offsets_version(7, 1s)) << "the robot applied forged offsets";

  // Nobody outside the team discovered a writer of the robot or received a sample, in the same time.
  for (const Eavesdropper* outsider : {&unauthenticated, &foreign, &forged}) {
    EXPECT_EQ(outsider->joint_samples.load(), 0) << outsider->name;
    EXPECT_EQ(outsider->image_samples.load(), 0) << outsider->name;
    EXPECT_EQ(outsider->discovered_naoloop_writers(), 0u) << outsider->name;
  }

  // The team's station sets the offsets: the robot applies them (the refusals above are not a
  // path that never works).
  dds::Participant station_writer(secure_options(domain, team.dir, "station-1"), "station-offsets");
  dds::CalibrationOffsetsWriter writer(station_writer, dds::topics::kCalibrationOffsets);
  ASSERT_TRUE(writer.write(wire::to_message(offsets_of("nao-s", 1, "station-1"))));
  EXPECT_TRUE(station.reports_offsets_version(1, 15s)) << "the robot did not apply the station's offsets";
  EXPECT_EQ(forged.joint_samples.load(), 0);
}

TEST(SecureDds, AnExpiredCertificateIsRefusedByTheCheckAndByFastDds) {
  security::TestDir dir("expired");
  const TeamPaths team(dir.str("team"));
  security::make_run_team(team.dir, {}, "station-1");
  const std::time_t now = std::time(nullptr);
  security::add_identity(team.dir, "nao-old", security::Role::kRobot, {now - 10 * 86400, now - 86400});

  // The process refuses to start, naming the file and the reason (exit 2).
  util::ChildProcess sensing(
      {"/bin/sh", "-c",
       kBin + "/naoloop-sensing --robot nao-old --domain 193 --image-rate-hz 0 --config-dir '" +
           dir.str("robot") + "' --security '" + team.dir + "' --security-identity nao-old 2>&1"});
  std::string log;
  while (auto line = sensing.read_line(10000ms)) log += *line + "\n";
  const auto status = sensing.wait(10000ms);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2) << log;
  EXPECT_NE(log.find(team.certificate("nao-old") + ": certificate has expired"), std::string::npos) << log;

  // Without the check, Fast DDS's PKI-DH plugin refuses the identity too: no participant.
  fdds::DomainParticipantQos qos;
  dds::load_dds_profiles(dds::DdsOptions(193, "loopback"));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->get_participant_qos_from_profile(dds::kParticipantProfile, qos),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  dds::apply_security(qos, security::team_security_files(team.dir, "nao-old"));
  fdds::DomainParticipant* participant = factory->create_participant(193, qos);
  EXPECT_EQ(participant, nullptr);
  if (participant != nullptr) factory->delete_participant(participant);
  // The same path with a valid identity creates one (the refusal is the expiry's).
  fdds::DomainParticipantQos valid_qos;
  factory->get_participant_qos_from_profile(dds::kParticipantProfile, valid_qos);
  dds::apply_security(valid_qos, security::team_security_files(team.dir, "station-1"));
  participant = factory->create_participant(193, valid_qos);
  EXPECT_NE(participant, nullptr);
  if (participant != nullptr) factory->delete_participant(participant);
}

}  // namespace
}  // namespace naoloop

namespace naoloop {
namespace {

// Fast DDS 2.9 never matches a secured Discovery Server client: refused at start, saying so.
TEST(SecureDds, ASecuredDiscoveryServerClientIsRefusedAtStart) {
  security::TestDir dir("discovery-server");
  security::make_run_team(dir.str("team"), {}, "station-1");
  util::ChildProcess echo({"/bin/sh", "-c",
                           kBin +
                               "/naoloop echo joint_state --count 1 --timeout-s 2 --domain 198 --dds-profile "
                               "discovery-client --security '" +
                               dir.str("team") + "' 2>&1"});
  std::string log;
  while (auto line = echo.read_line(10000ms)) log += *line + "\n";
  const auto status = echo.wait(10000ms);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2) << log;
  EXPECT_NE(log.find("--security: DDS Security needs simple discovery"), std::string::npos) << log;
}

}  // namespace
}  // namespace naoloop
