#include "calibration/station/calibration_session.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "calibration/offsets/offsets_archive.h"
#include "calibration/station/session_store.h"
#include "calibration/station/station_conversions.h"
#include "calibration/wire/calibration_codec.h"
#include "calibration/wire/camera_codec.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/child_watch.h"
#include "platform/util/clock.h"

namespace naoloop::station {
namespace {

using Clock = std::chrono::steady_clock;

using util::now_ns;

std::string new_session_id() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%S", std::gmtime(&t));
  return text;
}

// What the station hears from the robot and the solver, kept for the session's waits.
class Listener {
 public:
  Listener(const std::string& robot, std::function<void()> check, const util::StopSignal& stop)
      : robot_(robot), check_(std::move(check)), stop_(stop) {}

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
  // SessionInterrupted once the front end's stop signal is set (Ctrl-C).
  template <typename Predicate>
  bool wait(double timeout_s, Predicate predicate) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    std::unique_lock<std::mutex> lock(mutex_);
    while (!predicate(*this)) {
      if (stop_.requested()) throw SessionInterrupted("interrupted");
      if (check_) {
        lock.unlock();  // the hook may take its time; the callbacks keep filling the queues
        check_();
        lock.lock();
        if (predicate(*this)) break;
      }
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
  std::function<void()> check_;
  const util::StopSignal& stop_;
  std::mutex mutex_;
  std::condition_variable changed_;
};

template <typename T>
const T* nearest(const std::deque<T>& queue, std::uint64_t stamp_ns) {
  const T* best = nullptr;
  for (const auto& m : queue) {
    const auto d = m.stamp_ns() > stamp_ns ? m.stamp_ns() - stamp_ns : stamp_ns - m.stamp_ns();
    if (best == nullptr ||
        d < (best->stamp_ns() > stamp_ns ? best->stamp_ns() - stamp_ns : stamp_ns - best->stamp_ns())) {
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

msg::CameraId camera_of(const pose_planning::PlannedPose& pose) {
  return pose.pose.camera == "top" ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM;
}

msg::CalibrationPose pose_message(const pose_planning::PlannedPose& pose) {
  msg::CalibrationPose p;
  p.torso_roll_rad(pose.pose.stance.torso_roll_rad);
  p.torso_pitch_rad(pose.pose.stance.torso_pitch_rad);
  p.torso_yaw_rad(pose.pose.stance.torso_yaw_rad);
  p.head_yaw_rad(pose.pose.stance.head_yaw_rad);
  p.head_pitch_rad(pose.pose.stance.head_pitch_rad);
  p.camera(camera_of(pose));
  return p;
}

// Each head and leg joint's approach for the robot (CalibrationCommand::joint_approach_rad): it goes
// first to its target minus this, `approach_rad` below its target for approach_sign +1, above for -1.
std::array<double, robot::kNumJoints> approach_of(const pose_planning::PlannedPose& pose,
                                                  double approach_rad) {
  std::array<double, robot::kNumJoints> out{};
  const double step = pose.approach_sign < 0 ? -approach_rad : approach_rad;
  for (std::size_t j = 0; j <= robot::index(robot::Joint::kRAnkleRoll); ++j) {
    const bool head = j <= robot::index(robot::Joint::kHeadPitch);
    const bool leg = j >= robot::index(robot::Joint::kLHipYawPitch);
    if (head || leg) out[j] = step;
  }
  return out;
}

// One session, phase by phase (the order of calibration_session.h): the readers and writers live
// as long as the session; each phase is one method.
class Session {
 public:
  Session(dds::Participant& participant, const SessionOptions& o, const util::StopSignal& stop)
      : o_(o),
        station_dir_(o.station_dir.empty() ? offsets::default_station_dir() : o.station_dir),
        outcome_(start_outcome()),
        store_(station_dir_, o.robot_id, outcome_.session_id),
        heard_(o.robot_id, o.check, stop),
        joints_(participant, dds::topics::kJointState,
                [this](const msg::JointState& m, const auto&) { heard_.joint(m); }),
        inertials_(participant, dds::topics::kInertialState,
                   [this](const msg::InertialState& m, const auto&) { heard_.inertial(m); }),
        detections_(participant, dds::topics::kMarkerDetection,
                    [this](const msg::MarkerDetection& m, const auto&) { heard_.detection(m); }),
        statuses_(participant, dds::topics::kCalibrationStatus,
                  [this](const msg::CalibrationStatus& m, const auto&) { heard_.status(m); }),
        results_(participant, dds::topics::kCalibrationResult,
                 [this](const msg::CalibrationOffsets& m, const auto&) { heard_.result(m); }),
        applied_offsets_(participant, dds::topics::kCalibrationOffsets,
                         [this](const msg::CalibrationOffsets& m, const auto&) { heard_.offsets(m); }),
        commands_(participant, dds::topics::kCalibrationCommand),
        samples_(participant, dds::topics::kCalibrationSample),
        command_id_(static_cast<std::uint32_t>(now_ns() / 1000000 % 1000000000)) {
    outcome_.station_dir = station_dir_;
    outcome_.session_dir = store_.dir();
    if (o.keep_images) {
      images_ = std::make_unique<dds::CameraImageReader>(
          participant, dds::topics::kCameraImage,
          [this](const msg::CameraImage& m, const auto&) { heard_.image(m); });
    }
  }

  SessionOutcome run() {
    const auto started = Clock::now();
    try {
      find_robot();
      check_marker_visible();
      record_before();
      republish_stored_samples();
      for (std::size_t i = 0; i < o_.poses.size(); ++i) {
        if (store_.samples().count(static_cast<std::uint32_t>(i)) == 0) capture_pose(i);
      }
      count_samples();
      solve();
      if (o_.apply && outcome_.result.accepted()) confirm_applied();
    } catch (const SessionInterrupted&) {
      abort(2.0);
      throw;
    } catch (const util::ChildEnded&) {
      abort(0.3);  // the robot returns to standing if its service still runs; the front end is in a hurry
      throw;
    }
    outcome_.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    return outcome_;
  }

 private:
  void say(const std::string& line) const {
    if (o_.progress) o_.progress(line);
  }

  // The session id: given, the latest one to resume, or a new one.
  SessionOutcome start_outcome() const {
    SessionOutcome outcome;
    outcome.session_id = o_.session_id;
    if (outcome.session_id.empty() && o_.resume)
      outcome.session_id = latest_session(station_dir_, o_.robot_id);
    if (outcome.session_id.empty()) {
      if (o_.resume) say("no session of " + o_.robot_id + " to resume; starting a new one");
      outcome.session_id = new_session_id();
    }
    return outcome;
  }

  // Sends a new command (the next id), or again the command `again_id` names (the same id).
  void send(msg::CalibrationAction action, const pose_planning::PlannedPose* pose,
            std::uint32_t again_id = 0) {
    msg::CalibrationCommand c;
    c.robot_id(o_.robot_id);
    c.session_id(outcome_.session_id);
    c.station_id(o_.station_id);
    c.command_id(again_id != 0 ? again_id : ++command_id_);
    c.action(action);
    c.apply_offsets(o_.apply);
    c.stamp_ns(now_ns());
    if (pose != nullptr) {
      c.joint_target_rad(pose->targets_rad);
      if (action == msg::ACTION_MOVE_TO_POSE && o_.approach_rad > 0.0)
        c.joint_approach_rad(approach_of(*pose, o_.approach_rad));
      c.pose(pose_message(*pose));
    }
    if (!commands_.write(c)) throw std::runtime_error("DDS refused the calibration command");
  }

  void abort(double ack_timeout_s) {
    send(msg::ACTION_ABORT, nullptr);
    commands_.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(ack_timeout_s));
  }

  // Phase: find the robot (joint and inertial state), and let its command reader match ours.
  void find_robot() {
    say("looking for robot " + o_.robot_id + " ...");
    if (!heard_.wait(o_.robot_timeout_s,
                     [](Listener& l) { return !l.joints_.empty() && !l.inertials_.empty(); })) {
      throw std::runtime_error("robot " + o_.robot_id +
                               " does not publish joint and inertial state (waited " +
                               std::to_string(static_cast<int>(o_.robot_timeout_s)) + " s)");
    }
    // The robot listens for commands once its reader has matched our writer.
    heard_.wait(5.0, [&](Listener&) { return commands_.matched_readers() > 0; });
  }

  // Phase: check that the marker is visible. A resumed session's robot stands in whatever pose the
  // interrupted session left it, where the board may be out of view; its stored samples already
  // show the template, and every pose still to visit waits for its own detection.
  void check_marker_visible() {
    say("robot found; checking that the marker is visible ...");
    const bool resumed_with_samples = !store_.samples().empty();
    if (!heard_.wait(o_.detection_timeout_s, [](Listener& l) {
          for (const auto& d : l.detections_) {
            if (d.found()) return true;
          }
          return false;
        })) {
      if (resumed_with_samples) {
        say("the marker is not visible in the robot's current pose; the session's stored samples were "
            "taken in the template, so the remaining poses are visited");
        return;
      }
      throw std::runtime_error("the marker is not visible to robot " + o_.robot_id +
                               " (no detection found it); is the robot standing in the template?");
    }
  }

  // Phase: the offsets the robot runs with before the session (for the report).
  void record_before() {
    if (const auto stored = store_.before()) {  // a resumed session keeps what it started from
      outcome_.before_rad = stored->params_rad;
      outcome_.before_label = stored->label;
      return;
    }
    const BeforeOffsets before = current_offsets(heard_);
    store_.set_before(before);
    outcome_.before_rad = before.params_rad;
    outcome_.before_label = before.label;
  }

  // Phase (resume): a resumed session hands its stored samples to the solver again.
  void republish_stored_samples() {
    for (const auto& [index, stored] : store_.samples()) {
      msg::CalibrationSample sample = stored;
      sample.station_id(o_.station_id);
      samples_.write(sample);
    }
    if (!store_.samples().empty()) {
      say("resuming session " + outcome_.session_id + " with " + std::to_string(store_.samples().size()) +
          " stored samples");
    }
  }

  bool restarted_since(int restarts_seen) {
    bool again = false;
    heard_.wait(0.0, [&](Listener& l) {
      again = l.restarts_ != restarts_seen;
      return true;
    });
    return again;
  }

  // Commands `target` and waits until the robot reports it settled (or restarted on the way).
  // The robot answers a command at once; one it has not answered within kUnansweredResendS is
  // sent again under the same id: its command reader may have matched our writer only after the
  // write (a volatile reader never receives what was written before it matched; the solver's
  // reader can match first), or its answer was lost with the same race. Moving to the same pose
  // twice is harmless.
  void move_and_settle(const pose_planning::PlannedPose& target, std::size_t i, int restarts_seen) {
    constexpr double kUnansweredResendS = 2.0;
    send(msg::ACTION_MOVE_TO_POSE, &target);
    const std::uint32_t moved = command_id_;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(o_.settle_timeout_s));
    bool answered = false;
    for (;;) {
      const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left_s <= 0.0) {
        throw std::runtime_error("robot did not settle in pose " + std::to_string(i + 1) + " within " +
                                 std::to_string(static_cast<int>(o_.settle_timeout_s)) + " s" +
                                 (answered ? "" : " (it never answered the command)"));
      }
      bool done = false;  // settled, or restarted (the command was lost with the old service)
      heard_.wait(answered ? left_s : std::min(left_s, kUnansweredResendS), [&](Listener& l) {
        if (l.restarts_ != restarts_seen) return done = true;
        for (const auto& s : l.statuses_) {
          if (s.source() != "robot" || s.command_id() != moved) continue;
          answered = true;
          if (s.state() == msg::STATE_IDLE) return done = true;
        }
        return false;
      });
      if (done) return;
      if (!answered && Clock::now() < deadline) {
        say("    robot " + o_.robot_id + " has not answered command " + std::to_string(moved) +
            "; sending it again");
        send(msg::ACTION_MOVE_TO_POSE, &target, moved);
      }
    }
  }

  // The pose (the robot moves through its approach point); a robot whose service restarted on the
  // way is sent it again.
  // Sets `restarts_seen` to the restarts counted when the pose was reached.
  void reach_pose(std::size_t i, int& restarts_seen) {
    const pose_planning::PlannedPose& pose = o_.poses[i];
    for (int tries = 0;; ++tries) {
      heard_.wait(0.0, [&](Listener& l) {
        restarts_seen = l.restarts_;
        return true;
      });
      move_and_settle(pose, i, restarts_seen);  // through the approach point (send())
      if (!restarted_since(restarts_seen)) return;
      if (tries >= 2) {
        throw std::runtime_error("robot " + o_.robot_id + " restarted " + std::to_string(tries + 1) +
                                 " times in pose " + std::to_string(i + 1) +
                                 "; the samples so far are stored: continue with --resume");
      }
      say("    robot " + o_.robot_id +
          " restarted (its readings began again from cycle 0); commanding pose " + std::to_string(i + 1) +
          " again");
    }
  }

  // The first detection of `camera` from an image after `after_ns`; throws if none comes.
  msg::MarkerDetection next_detection(std::size_t i, msg::CameraId camera, std::uint64_t after_ns) {
    std::optional<msg::MarkerDetection> detection;
    if (!heard_.wait(o_.detection_timeout_s, [&](Listener& l) {
          for (const auto& d : l.detections_) {
            if (d.camera() == camera && d.image_stamp_ns() > after_ns) {
              detection = d;
              return true;
            }
          }
          return false;
        })) {
      throw std::runtime_error("no image of the " + o_.poses[i].pose.camera +
                               " camera was processed in pose " + std::to_string(i + 1) + " (" +
                               heard_from_the_robot(camera, after_ns) + ")");
    }
    return *detection;
  }

  // What the station heard of the robot's camera since `after_ns`, for the error that none of it
  // made a detection: which link (images, detections, clocks) failed.
  std::string heard_from_the_robot(msg::CameraId camera, std::uint64_t after_ns) {
    std::size_t detections_of_camera = 0, detections_after = 0, images_after = 0;
    std::uint64_t newest_detection_ns = 0, newest_joint_ns = 0;
    heard_.wait(0.0, [&](Listener& l) {
      for (const auto& d : l.detections_) {
        if (d.camera() != camera) continue;
        ++detections_of_camera;
        detections_after += d.image_stamp_ns() > after_ns ? 1 : 0;
        newest_detection_ns = std::max<std::uint64_t>(newest_detection_ns, d.image_stamp_ns());
      }
      for (const auto& m : l.images_[static_cast<int>(camera)])
        images_after += m.stamp_ns() > after_ns ? 1 : 0;
      if (!l.joints_.empty()) newest_joint_ns = l.joints_.back().stamp_ns();
      return true;
    });
    const auto since_s = [after_ns](std::uint64_t stamp_ns) {
      char text[32];
      std::snprintf(text, sizeof(text), "%+.1f s",
                    (static_cast<double>(stamp_ns) - static_cast<double>(after_ns)) * 1e-9);
      return std::string(stamp_ns == 0 ? "none" : text);
    };
    return std::to_string(detections_of_camera) + " detections of this camera kept, " +
           std::to_string(detections_after) + " of a later image, the newest image detected at " +
           since_s(newest_detection_ns) +
           (images_ ? ", " + std::to_string(images_after) + " later images received" : "") +
           "; the robot's newest joint reading at " + since_s(newest_joint_ns);
  }

  // A synchronised sample from `detection` and the readings of its instant, or why there is none.
  std::optional<msg::CalibrationSample> synchronised_sample(std::size_t i,
                                                            const msg::MarkerDetection& detection,
                                                            int restarts_seen, std::string& why) {
    const std::uint64_t image_ns = detection.image_stamp_ns();
    heard_.wait(0.5, [&](Listener& l) {  // readings up to a little after the image
      return !l.joints_.empty() && l.joints_.back().stamp_ns() > image_ns + 20000000ULL;
    });
    std::optional<msg::CalibrationSample> sample;
    heard_.wait(0.0, [&](Listener& l) {
      const auto* joint = nearest(l.joints_, image_ns);
      const auto* imu = nearest(l.inertials_, image_ns);
      if (!detection.found())
        why = "board not found";
      else if (detection.quality() < o_.min_quality)
        why = "poor detection (quality " + std::to_string(detection.quality()) + ")";
      else if (joint == nullptr || imu == nullptr)
        why = "no readings";
      else if (gap_s(joint->stamp_ns(), image_ns) > o_.max_sync_s ||
               gap_s(imu->stamp_ns(), image_ns) > o_.max_sync_s)
        why = "readings not from the image's instant";
      else if (joint->moving())
        why = "robot moving";
      else if (l.restarts_ != restarts_seen)
        why = "the robot restarted";
      if (why.empty()) {
        sample.emplace();
        sample->robot_id(o_.robot_id);
        sample->session_id(outcome_.session_id);
        sample->station_id(o_.station_id);
        sample->sample_index(static_cast<std::uint32_t>(i));
        sample->stamp_ns(image_ns);
        sample->joint_position_rad(joint->raw_position_rad());
        sample->torso_roll_rad(imu->raw_torso_roll_rad());
        sample->torso_pitch_rad(imu->raw_torso_pitch_rad());
        sample->detection(detection);
        sample->pose(pose_message(o_.poses[i]));
        sample->approach_sign(
            static_cast<std::int16_t>(o_.approach_rad > 0.0 ? (o_.poses[i].approach_sign < 0 ? -1 : 1) : 0));
      }
      return true;
    });
    return sample;
  }

  // Detections tried until one makes a usable sample (a restarted robot is sent to the pose again).
  msg::CalibrationSample capture_sample(std::size_t i, int& restarts_seen) {
    const msg::CameraId camera = camera_of(o_.poses[i]);
    std::uint64_t after_ns = now_ns();
    for (int attempt = 0; attempt < o_.max_attempts; ++attempt) {
      if (restarted_since(restarts_seen)) {  // after the robot settled: it stands again
        say("    robot " + o_.robot_id + " restarted; commanding pose " + std::to_string(i + 1) + " again");
        reach_pose(i, restarts_seen);
        after_ns = now_ns();
      }
      const msg::MarkerDetection detection = next_detection(i, camera, after_ns);
      after_ns = detection.image_stamp_ns();
      std::string why;
      if (auto sample = synchronised_sample(i, detection, restarts_seen, why)) return *sample;
      ++outcome_.retaken;
      say("    sample rejected (" + why + "), retaking");
    }
    throw std::runtime_error("no usable sample in pose " + std::to_string(i + 1) + " after " +
                             std::to_string(o_.max_attempts) + " detections");
  }

  // The image the accepted detection was made from (published before the detection), beside it.
  void store_image(std::size_t i, const msg::CalibrationSample& captured) {
    std::optional<msg::CameraImage> image;
    const std::uint64_t stamp = captured.detection().image_stamp_ns();
    const int camera = static_cast<int>(camera_of(o_.poses[i]));
    heard_.wait(1.0, [&](Listener& l) {
      for (const auto& m : l.images_[camera]) {
        if (m.stamp_ns() == stamp) image = m;
      }
      return image.has_value();
    });
    try {
      if (!image) throw std::runtime_error("no image with the detection's stamp was received");
      store_.add_image(static_cast<std::uint32_t>(i), wire::decode_image(*image));
    } catch (const std::exception& e) {
      say(std::string("    image not stored (") + e.what() +
          "); the report draws this sample on a grey canvas");
    }
  }

  // Phase, per pose: command it, wait until settled, capture, store on disk, publish.
  void capture_pose(std::size_t i) {
    const pose_planning::PlannedPose& pose = o_.poses[i];
    char line[192];
    std::snprintf(line, sizeof(line),
                  "[%zu/%zu] pose roll %.1f pitch %.1f deg, head yaw %.1f pitch %.1f deg, %s camera%s", i + 1,
                  o_.poses.size(), pose.pose.stance.torso_roll_rad * 180 / M_PI,
                  pose.pose.stance.torso_pitch_rad * 180 / M_PI, pose.pose.stance.head_yaw_rad * 180 / M_PI,
                  pose.pose.stance.head_pitch_rad * 180 / M_PI, pose.pose.camera.c_str(),
                  pose.approach_sign < 0 ? ", joints from above" : "");
    say(line);
    int restarts_seen = 0;
    reach_pose(i, restarts_seen);
    const msg::CalibrationSample captured = capture_sample(i, restarts_seen);
    store_.add(captured);  // on disk before anything else happens
    if (images_) store_image(i, captured);
    samples_.write(captured);
    say("    captured " + std::to_string(captured.detection().corners().size()) + " corners");
  }

  void count_samples() {
    outcome_.samples = static_cast<int>(store_.samples().size());
    for (const auto& [index, sample] : store_.samples()) {
      if (store_.has_image(index)) ++outcome_.images;
    }
  }

  // Phase: FINISH, then wait for this station's solver's result of this session.
  void solve() {
    samples_.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
    say("all " + std::to_string(outcome_.samples) + " samples captured; solving ...");
    const std::uint64_t finish_ns = now_ns();
    send(msg::ACTION_FINISH, nullptr);
    if (!heard_.wait(o_.result_timeout_s, [&](Listener& l) {
          for (const auto& r : l.results_) {
            if (r.session_id() == outcome_.session_id && r.station_id() == o_.station_id &&
                r.stamp_ns() >= finish_ns) {
              outcome_.result = r;
              return true;
            }
          }
          for (const auto& s : l.statuses_) {
            if (s.source() == "solver" && s.session_id() == outcome_.session_id &&
                s.state() == msg::STATE_FAILED && s.stamp_ns() >= finish_ns) {
              throw std::runtime_error("the solver failed: " + s.message());
            }
          }
          return false;
        })) {
      throw std::runtime_error("no result from a calibration solver within " +
                               std::to_string(static_cast<int>(o_.result_timeout_s)) +
                               " s (is naoloop-calibration-solver running?)");
    }
  }

  // Phase (apply): wait until the robot runs on the new offsets.
  void confirm_applied() {
    const std::uint32_t version = outcome_.result.version();
    outcome_.applied = heard_.wait(15.0, [&](Listener& l) {
      if (l.joints_.empty()) return false;
      const auto& j = l.joints_.back();  // these offsets, not another station's of the same number
      return j.offsets_version() == version && j.offsets_station_id() == outcome_.result.station_id() &&
             j.offsets_stamp_ns() == outcome_.result.stamp_ns();
    });
    say(outcome_.applied ? "the robot runs on offsets version " + std::to_string(version)
                         : "the robot has not confirmed offsets version " + std::to_string(version));
  }

  const SessionOptions& o_;
  const std::string station_dir_;
  SessionOutcome outcome_;
  SessionStore store_;
  Listener heard_;
  dds::JointStateReader joints_;
  dds::InertialStateReader inertials_;
  dds::MarkerDetectionReader detections_;
  dds::CalibrationStatusReader statuses_;
  dds::CalibrationOffsetsReader results_;
  dds::CalibrationOffsetsReader applied_offsets_;
  std::unique_ptr<dds::CameraImageReader> images_;
  dds::CalibrationCommandWriter commands_;
  dds::CalibrationSampleWriter samples_;
  std::uint32_t command_id_;
};

}  // namespace

SessionOutcome run_calibration_session(dds::Participant& participant, const SessionOptions& options,
                                       const util::StopSignal& stop) {
  Session session(participant, options, stop);
  return session.run();
}

}  // namespace naoloop::station
