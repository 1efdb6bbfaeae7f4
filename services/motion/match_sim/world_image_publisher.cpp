#include "motion/match_sim/world_image_publisher.h"

#include <cmath>
#include <exception>

#include "platform/util/clock.h"
#include "platform/util/input_error.h"

namespace naoloop::match_sim {
namespace {

const WorldImageConfig& checked(const WorldImageConfig& c) {
  if (!(c.image_rate_hz > 0.0 && c.image_rate_hz <= 60.0))
    throw util::InputError("--image-rate-hz", "", "must be in (0, 60]");
  if (c.width_px < 32 || c.width_px > 1280 || c.height_px < 24 || c.height_px > 960)
    throw util::InputError("--image-size", "", "width 32..1280, height 24..960 pixels");
  return c;
}

}  // namespace

std::string robot_id(int robot) { return "nao-" + std::to_string(robot); }

WorldImagePublisher::WorldImagePublisher(dds::Participant& participant, const match_world::MatchWorld& world,
                                         std::vector<std::string> robot_ids, const WorldImageConfig& config)
    : config_(checked(config)),
      robot_ids_(std::move(robot_ids)),
      cameras_(world, config_.width_px, config_.height_px),
      writer_(participant, dds::topics::kCameraImage) {
  if (static_cast<int>(robot_ids_.size()) != world.robot_count())
    throw util::InputError("robot ids", "", "one per robot of the world");
}

void WorldImagePublisher::on_cycle(const match_world::MatchWorld& world) {
  if (world.time_s() + 1e-9 < next_image_s_) return;
  next_image_s_ += 1.0 / config_.image_rate_hz;
  const std::uint64_t stamp_ns = util::now_ns();
  ImageInstant instant;
  instant.cycle = world.cycle();
  instant.time_s = world.time_s();
  instant.truth = world.truth();
  publish(instant.truth, stamp_ns);
  instants_[stamp_ns] = std::move(instant);
  ++frame_;
}

void WorldImagePublisher::publish(const match_world::WorldTruth& truth, std::uint64_t stamp_ns) {
  for (std::size_t k = 0; k < robot_ids_.size(); ++k) {
    for (const kinematics::CameraId camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
      const bool top = camera == kinematics::CameraId::kTop;
      const std::uint64_t seed = (config_.seed + k) * 1000003ULL + frame_ * 2 + (top ? 0 : 1);
      cv::Mat yuyv;
      try {
        yuyv = cameras_.render(truth, static_cast<int>(k), camera, seed).yuyv();
      } catch (const std::exception&) {  // a fallen robot's camera on or below the floor
        ++skipped_;
        continue;
      }
      msg::CameraImage m;
      m.robot_id(robot_ids_[k]);
      m.camera(top ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
      m.stamp_ns(stamp_ns);
      m.sequence_number(frame_);
      m.width_px(static_cast<std::uint32_t>(yuyv.cols));
      m.height_px(static_cast<std::uint32_t>(yuyv.rows));
      m.format(msg::PIXEL_YUV422);
      m.data(std::vector<std::uint8_t>(yuyv.data, yuyv.data + yuyv.total() * yuyv.elemSize()));
      writer_.write(m);
      ++published_;
    }
  }
}

}  // namespace naoloop::match_sim
