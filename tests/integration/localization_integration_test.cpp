// naoloop-localization as a process on DDS: the GameController's INITIAL places the robot on its
// touchline, the odometry and each frame's field features move and weigh it, and the pose it
// publishes follows a simulated walk onto the field (the truth is this test's, never the process's);
// a frame that is not one is refused and counted; the end of a penalty resets to the re-entry poses.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "localization/feature_detection/features_message.h"
#include "localization/field/field_model.h"
#include "localization/percept_sim/camera_sim.h"
#include "localization/percepts/covariance_model.h"
#include "localization/self_locator/game_resets.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr int kDomain = 217;
constexpr int kPlayer = 2;
const char* const kRobot = "nao-2";

msg::FieldFeatures features_of(const percept_sim::CameraView& view,
                               const percepts::GroundCovarianceModel& model, std::uint64_t stamp_ns,
                               std::uint64_t sequence) {
  msg::FieldFeatures m;
  m.robot_id(kRobot);
  m.camera(view.id == kinematics::CameraId::kTop ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
  m.stamp_ns(stamp_ns);
  m.image_sequence_number(sequence);
  const percepts::SharedAngles persistent = model.persistent_variance_rad2();
  const percepts::SharedAngles white = model.shared_variance_rad2() - persistent;
  for (int k = 0; k < percepts::kSharedAngles; ++k) {
    m.persistent_variance_rad2()[static_cast<std::size_t>(k)] = persistent[k];
    m.white_variance_rad2()[static_cast<std::size_t>(k)] = white[k];
  }
  for (const auto& f : view.features) {
    const auto p = percepts::percept_from_pixel(f, view.believed, view.id, model, 0.1);
    if (!p) continue;
    msg::FieldFeature w;
    w.type(feature_detection::wire_type(p->type));
    w.x_m(p->position_m.x());
    w.y_m(p->position_m.y());
    w.covariance_m2(
        {p->covariance_m2(0, 0), p->covariance_m2(0, 1), p->covariance_m2(1, 0), p->covariance_m2(1, 1)});
    const Eigen::Matrix2d& own = p->independent_covariance_m2;
    w.own_covariance_m2({own(0, 0), own(0, 1), own(1, 0), own(1, 1)});
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < percepts::kSharedAngles; ++c)
        w.shared_jacobian()[static_cast<std::size_t>(r * percepts::kSharedAngles + c)] =
            p->shared_jacobian(r, c);
    }
    w.orientation_rad(p->orientation_rad);
    w.orientation_stddev_rad(p->orientation_stddev_rad);
    w.u_px(static_cast<float>(f.uv_px.x()));
    w.v_px(static_cast<float>(f.uv_px.y()));
    m.features().push_back(w);
  }
  return m;
}

msg::GameControl game(msg::TeamGameState state, bool penalised) {
  msg::GameControl m;
  m.robot_id(kRobot);
  m.state(state);
  m.team_number(19);
  m.penalty_of_player()[kPlayer] = penalised ? 5 : 0;
  return m;
}

msg::Odometry odometry(std::uint64_t cycle, std::uint64_t stamp_ns, const field::FieldPose& p) {
  msg::Odometry m;
  m.robot_id(kRobot);
  m.cycle(cycle);
  m.stamp_ns(stamp_ns);
  m.engine("preview");
  m.x_m(p.x_m);
  m.y_m(p.y_m);
  m.theta_rad(p.theta_rad);
  return m;
}

struct Peer {
  dds::Participant participant{dds::DdsOptions(kDomain, "loopback"), "localization-test"};
  dds::FieldFeaturesWriter features{participant, dds::topics::kFieldFeatures};
  dds::OdometryWriter odometry{participant, dds::topics::kOdometry};
  dds::GameControlWriter game{participant, dds::topics::kGameControl};
  dds::RobotPoseReader poses{participant, dds::topics::kRobotPose};

  bool matched(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (features.matched_readers() >= 1 && odometry.matched_readers() >= 1 && game.matched_readers() >= 1 &&
          poses.matched_writers() >= 1)
        return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  // The pose of the frame stamped `stamp_ns`, waiting at most `timeout` (best effort: may be lost).
  std::optional<msg::RobotPose> pose_of(std::uint64_t stamp_ns, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      for (const auto& p : poses.take()) {
        if (p.stamp_ns() == stamp_ns) return p;
      }
      poses.wait_for_data(0.02);
    }
    return std::nullopt;
  }
};

TEST(LocalizationProcess, FollowsAWalkFromTheTouchlineAndRefusesWhatIsNoFrame) {
  ChildProcess process({kBin + "/naoloop-localization", "--robot", kRobot, "--player",
                        std::to_string(kPlayer), "--seed", "3", "--domain", std::to_string(kDomain)});
  ASSERT_TRUE(process.read_line(20000ms).has_value()) << process.how_it_ended();
  Peer peer;
  ASSERT_TRUE(peer.matched(20000ms));
  peer.game.write(game(msg::TEAM_GAME_INITIAL, false));
  std::this_thread::sleep_for(200ms);  // the reset before the first frame

  const field::FieldModel field{field::FieldDimensions{}};
  const auto cameras = camera::load_default_cameras();
  const kinematics::NaoModel nao = kinematics::NaoModel::load_default();  // the simulator keeps a reference
  percept_sim::CameraSimulator sim(field, nao, cameras, {}, {}, 7);
  const percepts::CalibrationAwareModel model(
      {}, {{0.001, 0.0015, 0.001}, {0.001, 0.0015, 0.001}, {0.001, 0.001}});
  // From the left touchline start (the robot does not know which of the two), 0.2 m/s into the field.
  field::FieldPose truth = self_locator::initial_touchline_poses(field.dimensions(), kPlayer)[0];
  const field::FieldPose step{0.2 / 30, 0.0, 0.0};
  field::FieldPose since_start{0.0, 0.0, 0.0};
  int frames_answered = 0;
  std::optional<msg::RobotPose> last;
  for (int k = 1; k <= 120; ++k) {
    truth = truth.moved_by(step);
    since_start = since_start.moved_by(step);
    const std::uint64_t stamp_ns = 1'000'000'000ull + static_cast<std::uint64_t>(k) * 33'333'333ull;
    peer.odometry.write(odometry(static_cast<std::uint64_t>(k), stamp_ns, since_start));
    for (const auto& view : sim.views(truth, k / 30.0)) {
      if (view.id != kinematics::CameraId::kTop) continue;
      auto m = features_of(view, model, stamp_ns, static_cast<std::uint64_t>(k));
      peer.features.write(m);
    }
    if (auto p = peer.pose_of(stamp_ns, 1000ms)) {
      ++frames_answered;
      last = p;
    }
  }
  EXPECT_GE(frames_answered, 100);
  ASSERT_TRUE(last.has_value());
  const double error_m = std::hypot(last->pose().x_m() - truth.x_m, last->pose().y_m() - truth.y_m);
  EXPECT_LT(error_m, 0.15) << "estimate " << last->pose().x_m() << ", " << last->pose().y_m() << " truth "
                           << truth.x_m << ", " << truth.y_m;
  EXPECT_GT(last->particle_count(), 0u);
  EXPECT_GT(last->covariance()[0], 0.0);
  EXPECT_GT(last->quality(), 0.0);

  // Not a frame: a NaN covariance. Refused whole, nothing published for it.
  msg::FieldFeatures bad;
  bad.robot_id(kRobot);
  bad.stamp_ns(9'000'000'000ull);
  msg::FieldFeature f;
  f.type(msg::FEATURE_LINE);
  f.x_m(1.0);
  f.covariance_m2({std::nan(""), 0.0, 0.0, 0.01});
  bad.features().push_back(f);
  for (int k = 0; k < 3; ++k) peer.features.write(bad);  // best effort: one of three arrives
  // A penalty and its end: the re-entry poses.
  peer.game.write(game(msg::TEAM_GAME_PLAYING, true));
  std::this_thread::sleep_for(300ms);
  peer.game.write(game(msg::TEAM_GAME_PLAYING, false));
  std::this_thread::sleep_for(300ms);

  EXPECT_EQ(process.stop(SIGTERM, 5000ms), 0);
  std::optional<nlohmann::json> stopped;
  while (auto line = process.read_line(1000ms)) stopped = nlohmann::json::parse(*line);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_GE((*stopped)["frames_refused"].get<int>(), 1);
  EXPECT_LE((*stopped)["frames_refused"].get<int>(), 3);
  EXPECT_EQ((*stopped)["initial_resets"], 1);
  EXPECT_EQ((*stopped)["reentry_resets"], 1);
  EXPECT_GE((*stopped)["frames"].get<int>(), 100);
}

}  // namespace
}  // namespace naoloop
