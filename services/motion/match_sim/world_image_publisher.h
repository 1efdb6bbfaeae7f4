// The match world's cameras on DDS: after a world cycle that falls due (every 1 / image_rate_hz of
// simulated time), renders each robot's two cameras (match_world/world_cameras.h: its true head
// pose through its hidden camera offsets) and publishes them, as the physics backend does for one
// robot (services/robot/sensing/sim_camera_stream.h).
//
// WRITES  naoloop/camera_image  (image QoS; key robot_ids[k] for the world's robot k; top then
//                               bottom, yuv422, sequence number = the image instant's count); an
//                               image that cannot be rendered (a fallen robot's camera on the
//                               floor) is skipped and counted
// Stamps: every robot's software stamps its samples with the wall clock (CLOCK_REALTIME,
// robot/sensing/wall_clock.h), so the images carry the wall-clock time of the world cycle they show:
// the joint states of that cycle are stamped within the same cycle. Each instant's stamp and its
// simulated time are kept (instants()) for a judge pairing the estimates stamped with an image's
// exposure (naoloop/robot_pose) with the world's truth of the same simulated time.
// PARAMETERS
//   image_rate_hz (> 0, simulated), width_px x height_px, seed (the render noise)
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "motion/match_world/match_world.h"
#include "motion/match_world/world_cameras.h"
#include "platform/dds/messages.h"

namespace naoloop::match_sim {

// The robot id of the world's robot k (1..N) on DDS: "nao-<k>".
std::string robot_id(int robot);

struct WorldImageConfig {
  double image_rate_hz = 5.0;
  int width_px = 320;
  int height_px = 240;
  std::uint64_t seed = 1;
};

struct ImageInstant {
  std::uint64_t cycle = 0;
  double time_s = 0.0;            // simulated
  match_world::WorldTruth truth;  // THE JUDGE'S ONLY
};

class WorldImagePublisher {
 public:
  // robot_ids: one per robot of `world`. Throws util::InputError for a bad rate or size.
  WorldImagePublisher(dds::Participant& participant, const match_world::MatchWorld& world,
                      std::vector<std::string> robot_ids, const WorldImageConfig& config);

  // After each world cycle: renders and publishes when an image instant falls due.
  void on_cycle(const match_world::MatchWorld& world);

  std::uint64_t images_published() const { return published_; }
  // Images that could not be rendered (a fallen robot's camera on the floor): skipped, not sent.
  std::uint64_t images_skipped() const { return skipped_; }
  int matched_readers() const { return writer_.matched_readers(); }
  // Every instant rendered, by its stamp (ns, the images' stamp_ns).
  const std::map<std::uint64_t, ImageInstant>& instants() const { return instants_; }

 private:
  void publish(const match_world::WorldTruth& truth, std::uint64_t stamp_ns);

  WorldImageConfig config_;
  std::vector<std::string> robot_ids_;
  match_world::WorldCameras cameras_;
  dds::CameraImageWriter writer_;
  double next_image_s_ = 0.0;
  std::uint64_t frame_ = 0;
  std::uint64_t published_ = 0;
  std::uint64_t skipped_ = 0;
  std::map<std::uint64_t, ImageInstant> instants_;
};

}  // namespace naoloop::match_sim
