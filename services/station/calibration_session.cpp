#include "calibration_session.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "wire/calibration_codec.h"
#include "wire/camera_codec.h"
#include "offsets/offsets_archive.h"
#include "robot/nao_joints.h"
#include "session_store.h"
#include "station_conversions.h"
#include "util/shutdown_signal.h"

namespace naoloop::station {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

std::string new_session_id() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%S", std::gmtime(&t));
  return text;
}

// What the station hears from the robot and the solver, kept for the session's waits.
class Listener {
 public:
  explicit Listener(const std::string& robot) : robot_(robot) {}

  void joint(const msg::JointState& m) {
    if (m.robot_id() == robot_) {
      // A sensing service numbers its cycles from 0: a lower number than the last one means it
      // restarted, and its robot stands again whatever pose it was commanded to.
      std::lock_guard<std::mutex> lock(mutex_);
      if (!joints_.empty() && m.sequence_number() < joints_.back().sequence_number()) ++restarts_;
    }
    push(joints_, m);
  }
  void inertial(const msg::InertialState& m) { push(inertials_, m); }
  void detection(const msg::MarkerDetection& m) { push(detections_, m); }
  void status(const msg::CalibrationStatus& m) { push(statuses_, m); }
  void result(const msg::CalibrationOffsets& m) { push(results_, m); }
  void offsets(const msg::CalibrationOffsets& m) { push(offsets_, m); }
  // The latest few images of each camera: a detection names the image it was made from by stamp.
  void image(const msg::CameraImage& m) {
    if (m.robot_id() != robot_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    auto& queue = images_[static_cast<int>(m.camera())];
    queue.push_back(m);
    while (queue.size() > kImagesKept) queue.pop_front();
    changed_.notify_all();
  }

  // Waits until `predicate(*this)` (called under the lock) is true; false on timeout. Throws
  // SessionInterrupted on Ctrl-C.
  template <typename Predicate>
  bool wait(double timeout_s, Predicate predicate) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    std::unique_lock<std::mutex> lock(mutex_);
    while (!predicate(*this)) {
      if (util::shutdown_requested()) throw SessionInterrupted("interrupted");
      if (Clock::now() >= deadline) return false;
      changed_.wait_for(lock, std::chrono::milliseconds(20));
    }
    return true;
  }

  std::deque<msg::JointState> joints_;
  int restarts_ = 0;  // restarts of the robot's sensing service seen
  std::deque<msg::InertialState> inertials_;
  std::deque<msg::MarkerDetection> detections_;
  std::deque<msg::CalibrationStatus> statuses_;
  std::deque<msg::CalibrationOffsets> results_;
  std::deque<msg::CalibrationOffsets> offsets_;
  static constexpr std::size_t kImagesKept = 8;  // per camera (1.6 s at the robot's 5 Hz)
  std::map<int, std::deque<msg::CameraImage>> images_;

 private:
  template <typename T>
  void push(std::deque<T>& queue, const T& m) {
    if (m.robot_id() != robot_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    queue.push_back(m);
    if (queue.size() > 400) queue.pop_front();
    changed_.notify_all();
  }

  std::string robot_;
  std::mutex mutex_;
  std::condition_variable changed_;
};

template <typename T>
const T* nearest(const std::deque<T>& queue, std::uint64_t stamp_ns) {
  const T* best = nullptr;
  for (const auto& m : queue) {
    const auto d = m.stamp_ns() > stamp_ns ? m.stamp_ns() - stamp_ns : stamp_ns - m.stamp_ns();
    if (best == nullptr || d < (best->stamp_ns() > stamp_ns ? best->stamp_ns() - stamp_ns : stamp_ns - best->stamp_ns())) {
      best = &m;
    }
  }
  return best;
}

double gap_s(std::uint64_t a, std::uint64_t b) { return (a > b ? a - b : b - a) * 1e-9; }

// What the robot runs with now: the offsets version its joint state names, from the durable
// offsets topic; without that message, the joint and inertial offsets it applies (calibrated -
// raw readings) and no camera corrections.
BeforeOffsets current_offsets(Listener& heard) {
  BeforeOffsets before;
  std::uint32_t version = 0;
  heard.wait(0.0, [&](Listener& l) {
    version = l.joints_.empty() ? 0 : l.joints_.back().offsets_version();
    return true;
  });
  if (version == 0) {
    before.label = "the robot ran without offsets (all zero)";
    return before;
  }
  std::optional<msg::CalibrationOffsets> message;
  heard.wait(3.0, [&](Listener& l) {
    for (const auto& m : l.offsets_) {
      if (m.version() == version) message = m;
    }
    return message.has_value();
  });
  if (message) {
    try {
      const offsets::RobotOffsets stored = wire::from_message(*message);
      before.params_rad = to_param_vector(stored);
      before.label = "offsets version " + std::to_string(version) + " (session " + stored.session_id +
                     " of station " + stored.station_id + ")";
      return before;
    } catch (const std::exception&) {
      // fall through to what the readings show
    }
  }
  offsets::RobotOffsets applied;
  heard.wait(0.0, [&](Listener& l) {
    const auto& j = l.joints_.back();
    for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
      applied.joint_offset_rad[i] = j.position_rad()[i] - j.raw_position_rad()[i];
    }
    if (!l.inertials_.empty()) {
      const auto& m = l.inertials_.back();
      applied.inertial_offset_rad = {m.torso_roll_rad() - m.raw_torso_roll_rad(),
                                     m.torso_pitch_rad() - m.raw_torso_pitch_rad()};
    }
    return true;
  });
  before.params_rad = to_param_vector(applied);
  before.label = "offsets version " + std::to_string(version) +
                 " as applied to the readings (calibrated - raw); its camera corrections were not received"
                 " (zero)";
  return before;
}

}  // namespace

SessionOutcome run_calibration_session(dds::Participant& participant, const SessionOptions& o) {
  const auto started = Clock::now();
  auto say = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  const std::string station_dir = o.station_dir.empty() ? offsets::default_station_dir() : o.station_dir;
  SessionOutcome outcome;
  outcome.session_id = o.session_id;
  if (outcome.session_id.empty() && o.resume) outcome.session_id = latest_session(station_dir, o.robot_id);
  if (outcome.session_id.empty()) {
    if (o.resume) say("no session of " + o.robot_id + " to resume; starting a new one");
    outcome.session_id = new_session_id();
  }
  SessionStore store(station_dir, o.robot_id, outcome.session_id);
  outcome.station_dir = station_dir;
  outcome.session_dir = store.dir();

  Listener heard(o.robot_id);
  dds::JointStateReader joints(participant, dds::topics::kJointState,
                               [&](const msg::JointState& m, const auto&) { heard.joint(m); });
  dds::InertialStateReader inertials(participant, dds::topics::kInertialState,
                                     [&](const msg::InertialState& m, const auto&) { heard.inertial(m); });
  dds::MarkerDetectionReader detections(participant, dds::topics::kMarkerDetection,
                                        [&](const msg::MarkerDetection& m, const auto&) { heard.detection(m); });
  dds::CalibrationStatusReader statuses(participant, dds::topics::kCalibrationStatus,
                                        [&](const msg::CalibrationStatus& m, const auto&) { heard.status(m); });
  dds::CalibrationOffsetsReader results(participant, dds::topics::kCalibrationResult,
                                        [&](const msg::CalibrationOffsets& m, const auto&) { heard.result(m); });
  dds::CalibrationOffsetsReader applied_offsets(
      participant, dds::topics::kCalibrationOffsets,
      [&](const msg::CalibrationOffsets& m, const auto&) { heard.offsets(m); });
  std::unique_ptr<dds::CameraImageReader> images;
  if (o.keep_images) {
    images = std::make_unique<dds::CameraImageReader>(
        participant, dds::topics::kCameraImage, [&](const msg::CameraImage& m, const auto&) { heard.image(m); });
  }
  dds::CalibrationCommandWriter commands(participant, dds::topics::kCalibrationCommand);
  dds::CalibrationSampleWriter samples(participant, dds::topics::kCalibrationSample);

  std::uint32_t command_id = static_cast<std::uint32_t>(now_ns() / 1000000 % 1000000000);
  auto send = [&](msg::CalibrationAction action, const planning::PlannedPose* pose) {
    msg::CalibrationCommand c;
    c.robot_id(o.robot_id);
    c.session_id(outcome.session_id);
    c.command_id(++command_id);
    c.action(action);
    c.apply_offsets(o.apply);
    c.stamp_ns(now_ns());
    if (pose != nullptr) {
      c.joint_target_rad(pose->targets_rad);
      msg::CalibrationPose p;
      p.torso_roll_rad(pose->pose.stance.torso_roll_rad);
      p.torso_pitch_rad(pose->pose.stance.torso_pitch_rad);
      p.torso_yaw_rad(pose->pose.stance.torso_yaw_rad);
      p.head_yaw_rad(pose->pose.stance.head_yaw_rad);
      p.head_pitch_rad(pose->pose.stance.head_pitch_rad);
      p.camera(pose->pose.camera == "top" ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
      c.pose(p);
    }
    if (!commands.write(c)) throw std::runtime_error("DDS refused the calibration command");
  };

  try {
    say("looking for robot " + o.robot_id + " ...");
    if (!heard.wait(o.robot_timeout_s, [](Listener& l) { return !l.joints_.empty() && !l.inertials_.empty(); })) {
      throw std::runtime_error("robot " + o.robot_id + " does not publish joint and inertial state (waited " +
                               std::to_string(static_cast<int>(o.robot_timeout_s)) + " s)");
    }
    // The robot listens for commands once its reader has matched our writer.
    heard.wait(5.0, [&](Listener&) { return commands.matched_readers() > 0; });
    say("robot found; checking that the marker is visible ...");
    if (!heard.wait(o.detection_timeout_s, [](Listener& l) {
          for (const auto& d : l.detections_) if (d.found()) return true;
          return false;
        })) {
      throw std::runtime_error("the marker is not visible to robot " + o.robot_id +
                               " (no detection found it); is the robot standing in the template?");
    }
    if (const auto stored = store.before()) {  // a resumed session keeps what it started from
      outcome.before_rad = stored->params_rad;
      outcome.before_label = stored->label;
    } else {
      const BeforeOffsets before = current_offsets(heard);
      store.set_before(before);
      outcome.before_rad = before.params_rad;
      outcome.before_label = before.label;
    }
    for (const auto& [index, sample] : store.samples()) {
      samples.write(sample);  // a resumed session hands its stored samples to the solver again
    }
    if (!store.samples().empty()) say("resuming session " + outcome.session_id + " with " + std::to_string(store.samples().size()) + " stored samples");

    const std::size_t total = o.poses.size();
    for (std::size_t i = 0; i < total; ++i) {
      if (store.samples().count(static_cast<std::uint32_t>(i)) != 0) continue;
      const planning::PlannedPose& pose = o.poses[i];
      const msg::CameraId camera = pose.pose.camera == "top" ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM;
      char line[160];
      std::snprintf(line, sizeof(line), "[%zu/%zu] pose roll %.1f pitch %.1f deg, head yaw %.1f pitch %.1f deg, %s camera",
                    i + 1, total, pose.pose.stance.torso_roll_rad * 180 / M_PI, pose.pose.stance.torso_pitch_rad * 180 / M_PI,
                    pose.pose.stance.head_yaw_rad * 180 / M_PI, pose.pose.stance.head_pitch_rad * 180 / M_PI,
                    pose.pose.camera.c_str());
      say(line);
      int restarts_seen = 0;
      auto restarted = [&] {
        bool again = false;
        heard.wait(0.0, [&](Listener& l) { again = l.restarts_ != restarts_seen; return true; });
        return again;
      };
      auto move_and_settle = [&](const planning::PlannedPose& target) {
        send(msg::ACTION_MOVE_TO_POSE, &target);
        const std::uint32_t moved = command_id;
        if (!heard.wait(o.settle_timeout_s, [&](Listener& l) {
              if (l.restarts_ != restarts_seen) return true;  // the command was lost with the old service
              for (const auto& s : l.statuses_) {
                if (s.source() == "robot" && s.command_id() == moved && s.state() == msg::STATE_IDLE) return true;
              }
              return false;
            })) {
          throw std::runtime_error("robot did not settle in pose " + std::to_string(i + 1) + " within " +
                                   std::to_string(static_cast<int>(o.settle_timeout_s)) + " s");
        }
      };
      // The approach, then the pose; a robot whose service restarted on the way is sent both again.
      auto reach_pose = [&] {
        for (int tries = 0;; ++tries) {
          heard.wait(0.0, [&](Listener& l) { restarts_seen = l.restarts_; return true; });
          if (o.approach_rad > 0.0) {
            planning::PlannedPose below = pose;
            for (std::size_t j = 0; j <= robot::index(robot::Joint::kRAnkleRoll); ++j) {
              const bool head = j <= robot::index(robot::Joint::kHeadPitch);
              const bool leg = j >= robot::index(robot::Joint::kLHipYawPitch);
              if (head || leg) below.targets_rad[j] -= o.approach_rad;
            }
            move_and_settle(below);
          }
          if (!restarted()) move_and_settle(pose);
          if (!restarted()) return;
          if (tries >= 2) {
            throw std::runtime_error("robot " + o.robot_id + " restarted " + std::to_string(tries + 1) +
                                     " times in pose " + std::to_string(i + 1) +
                                     "; the samples so far are stored: continue with --resume");
          }
          say("    robot " + o.robot_id + " restarted (its readings began again from cycle 0); commanding pose " +
              std::to_string(i + 1) + " again");
        }
      };
      reach_pose();
      std::optional<msg::CalibrationSample> captured;
      std::uint64_t after_ns = now_ns();
      for (int attempt = 0; attempt < o.max_attempts && !captured; ++attempt) {
        if (restarted()) {  // after the robot settled: it stands again
          say("    robot " + o.robot_id + " restarted; commanding pose " + std::to_string(i + 1) + " again");
          reach_pose();
          after_ns = now_ns();
        }
        std::optional<msg::MarkerDetection> detection;
        if (!heard.wait(o.detection_timeout_s, [&](Listener& l) {
              for (const auto& d : l.detections_) {
                if (d.camera() == camera && d.image_stamp_ns() > after_ns) {
                  detection = d;
                  return true;
                }
              }
              return false;
            })) {
          throw std::runtime_error("no image of the " + pose.pose.camera + " camera was processed in pose " +
                                   std::to_string(i + 1));
        }
        after_ns = detection->image_stamp_ns();
        std::string why;
        heard.wait(0.5, [&](Listener& l) {  // readings up to a little after the image
          return !l.joints_.empty() && l.joints_.back().stamp_ns() > after_ns + 20000000ULL;
        });
        msg::CalibrationSample sample;
        heard.wait(0.0, [&](Listener& l) {
          const auto* joint = nearest(l.joints_, after_ns);
          const auto* imu = nearest(l.inertials_, after_ns);
          if (!detection->found()) why = "board not found";
          else if (detection->quality() < o.min_quality) why = "poor detection (quality " + std::to_string(detection->quality()) + ")";
          else if (joint == nullptr || imu == nullptr) why = "no readings";
          else if (gap_s(joint->stamp_ns(), after_ns) > o.max_sync_s || gap_s(imu->stamp_ns(), after_ns) > o.max_sync_s) why = "readings not from the image's instant";
          else if (joint->moving()) why = "robot moving";
          else if (l.restarts_ != restarts_seen) why = "the robot restarted";
          if (why.empty()) {
            sample.robot_id(o.robot_id);
            sample.session_id(outcome.session_id);
            sample.sample_index(static_cast<std::uint32_t>(i));
            sample.stamp_ns(after_ns);
            sample.joint_position_rad(joint->raw_position_rad());
            sample.torso_roll_rad(imu->raw_torso_roll_rad());
            sample.torso_pitch_rad(imu->raw_torso_pitch_rad());
            sample.detection(*detection);
          }
          return true;
        });
        if (!why.empty()) {
          ++outcome.retaken;
          say("    sample rejected (" + why + "), retaking");
          continue;
        }
        msg::CalibrationPose p;
        p.torso_roll_rad(pose.pose.stance.torso_roll_rad);
        p.torso_pitch_rad(pose.pose.stance.torso_pitch_rad);
        p.torso_yaw_rad(pose.pose.stance.torso_yaw_rad);
        p.head_yaw_rad(pose.pose.stance.head_yaw_rad);
        p.head_pitch_rad(pose.pose.stance.head_pitch_rad);
        p.camera(camera);
        sample.pose(p);
        captured = sample;
      }
      if (!captured) {
        throw std::runtime_error("no usable sample in pose " + std::to_string(i + 1) + " after " +
                                 std::to_string(o.max_attempts) + " detections");
      }
      store.add(*captured);  // on disk before anything else happens
      if (images) {
        // The image the accepted detection was made from; it was published before the detection.
        std::optional<msg::CameraImage> image;
        const std::uint64_t stamp = captured->detection().image_stamp_ns();
        heard.wait(1.0, [&](Listener& l) {
          for (const auto& m : l.images_[static_cast<int>(camera)]) {
            if (m.stamp_ns() == stamp) image = m;
          }
          return image.has_value();
        });
        try {
          if (!image) throw std::runtime_error("no image with the detection's stamp was received");
          store.add_image(static_cast<std::uint32_t>(i), wire::decode_image(*image));
        } catch (const std::exception& e) {
          say(std::string("    image not stored (") + e.what() +
              "); the report draws this sample on a grey canvas");
        }
      }
      samples.write(*captured);
      say("    captured " + std::to_string(captured->detection().corners().size()) + " corners");
    }
    outcome.samples = static_cast<int>(store.samples().size());
    for (const auto& [index, sample] : store.samples()) {
      if (store.has_image(index)) ++outcome.images;
    }
    samples.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
    say("all " + std::to_string(outcome.samples) + " samples captured; solving ...");
    const std::uint64_t finish_ns = now_ns();
    send(msg::ACTION_FINISH, nullptr);
    if (!heard.wait(o.result_timeout_s, [&](Listener& l) {
          for (const auto& r : l.results_) {
            if (r.session_id() == outcome.session_id && r.stamp_ns() >= finish_ns) {
              outcome.result = r;
              return true;
            }
          }
          for (const auto& s : l.statuses_) {
            if (s.source() == "solver" && s.session_id() == outcome.session_id && s.state() == msg::STATE_FAILED &&
                s.stamp_ns() >= finish_ns) {
              throw std::runtime_error("the solver failed: " + s.message());
            }
          }
          return false;
        })) {
      throw std::runtime_error("no result from a calibration solver within " +
                               std::to_string(static_cast<int>(o.result_timeout_s)) + " s (is naoloop-calibration-solver running?)");
    }
    if (o.apply && outcome.result.accepted()) {
      const std::uint32_t version = outcome.result.version();
      outcome.applied = heard.wait(15.0, [&](Listener& l) {
        return !l.joints_.empty() && l.joints_.back().offsets_version() == version;
      });
      say(outcome.applied ? "the robot runs on offsets version " + std::to_string(version)
                          : "the robot has not confirmed offsets version " + std::to_string(version));
    }
  } catch (const SessionInterrupted&) {
    send(msg::ACTION_ABORT, nullptr);
    commands.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2.0));
    throw;
  }
  outcome.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  return outcome;
}

}  // namespace naoloop::station
