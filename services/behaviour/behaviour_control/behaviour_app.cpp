#include "behaviour_control/behaviour_app.h"

#include <chrono>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "behaviour/core/behaviour.h"
#include "behaviour_control/behaviour_wire.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/clock.h"
#include "platform/util/input_error.h"
#include "team/core/formation.h"

namespace naoloop::behaviour_control {
namespace {

using Clock = std::chrono::steady_clock;

void validate(const BehaviourConfig& c) {
  if (c.robot_id.empty()) throw util::InputError("--robot", "", "must not be empty");
  if (!(c.rate_hz >= 1.0 && c.rate_hz <= 100.0))
    throw util::InputError("--rate-hz", "", "must be in [1, 100]");
  if (!(c.pose_timeout_s > 0.0)) throw util::InputError("--pose-timeout-s", "", "must be positive");
  if (!(c.decision_timeout_s > 0.0)) throw util::InputError("--decision-timeout-s", "", "must be positive");
  if (!(c.game_timeout_s > 0.0)) throw util::InputError("--game-timeout-s", "", "must be positive");
  if (!(c.duration_s >= 0.0)) throw util::InputError("--duration-s", "", "must be >= 0");
}

behaviour::BehaviourParameters parameters_for(const BehaviourConfig& c, const team::Formation& formation) {
  behaviour::BehaviourParameters p;
  p.ball.kick = c.kick;
  p.field = formation.field;
  p.kickoff.palang_window_s = formation.palang_duration_s;
  return p;
}

template <typename Message>
struct Held {
  std::optional<Message> sample;
  Clock::time_point arrived;
  bool fresh(Clock::time_point now, double timeout_s) const {
    return sample && now - arrived <= std::chrono::duration<double>(timeout_s);
  }
};

}  // namespace

struct BehaviourApp::Impl {
  BehaviourConfig config;
  team::Formation formation;
  behaviour::Behaviour behaviour;
  dds::Participant participant;
  dds::WalkRequestWriter request_writer;
  std::mutex mutex;
  Held<behaviour::PoseEstimate> pose;
  Held<msg::TeamDecision> decision;
  Held<msg::GameControl> game;
  std::optional<Clock::time_point> playing_since;
  BehaviourSummary summary;
  std::uint32_t request_id = 0;
  dds::RobotPoseReader pose_reader;
  dds::TeamDecisionReader decision_reader;
  dds::GameControlReader game_reader;

  Impl(const dds::DdsOptions& options, const BehaviourConfig& c)
      : config(c),
        formation(team::load_formation(c.formation_file)),
        behaviour(parameters_for(c, formation)),
        participant(options, "behaviour/" + c.robot_id),
        request_writer(participant, dds::topics::kWalkRequest),
        pose_reader(
            participant, dds::topics::kRobotPose,
            [this](const msg::RobotPose& m, const eprosima::fastdds::dds::SampleInfo&) { on_pose(m); }),
        decision_reader(participant, dds::topics::kTeamDecision,
                        [this](const msg::TeamDecision& m, const eprosima::fastdds::dds::SampleInfo&) {
                          on_decision(m);
                        }),
        game_reader(
            participant, dds::topics::kGameControl,
            [this](const msg::GameControl& m, const eprosima::fastdds::dds::SampleInfo&) { on_game(m); }) {}

  void on_pose(const msg::RobotPose& m) {
    if (m.robot_id() != config.robot_id) return;
    std::string why;
    const auto estimate = pose_from_wire(m, &why);
    std::lock_guard<std::mutex> lock(mutex);
    if (!estimate) {
      ++summary.poses_refused;
      std::cerr << "naoloop-behaviour: pose refused: " << why << std::endl;
      return;
    }
    ++summary.poses;
    pose = {*estimate, Clock::now()};
  }

  void on_decision(const msg::TeamDecision& m) {
    if (m.robot_id() != config.robot_id) return;
    std::string why;
    const bool valid = decision_from_wire(m, false, 0.0, &why).has_value();
    std::lock_guard<std::mutex> lock(mutex);
    if (!valid) {
      ++summary.decisions_refused;
      std::cerr << "naoloop-behaviour: team decision refused: " << why << std::endl;
      return;
    }
    ++summary.decisions;
    decision = {m, Clock::now()};
  }

  void on_game(const msg::GameControl& m) {
    if (m.robot_id() != config.robot_id) return;
    std::lock_guard<std::mutex> lock(mutex);
    ++summary.game_packets;
    const auto now = Clock::now();
    const bool was_playing = game.sample && game.sample->state() == msg::TEAM_GAME_PLAYING;
    if (m.state() != msg::TEAM_GAME_PLAYING) {
      playing_since.reset();
    } else if (!was_playing || !playing_since) {
      playing_since = now;
    }
    game = {m, now};
  }

  // One cycle under `mutex`: the command from the held samples, or a stand if one is stale.
  behaviour::WalkCommand decide(Clock::time_point now, double now_s) {
    if (!pose.fresh(now, config.pose_timeout_s) || !decision.fresh(now, config.decision_timeout_s) ||
        !game.fresh(now, config.game_timeout_s)) {
      ++summary.stale_cycles;
      return behaviour::WalkCommand{};
    }
    std::string why;
    const bool playing = game.sample->state() == msg::TEAM_GAME_PLAYING;
    const auto view = decision_from_wire(*decision.sample, playing, formation.leader.behind_ball_m, &why);
    if (!view) return behaviour::WalkCommand{};  // checked on arrival; never here
    behaviour::BehaviourInput in;
    in.own = *pose.sample;
    in.order = view->order;
    in.ball = view->ball;
    in.ball.age_s = std::chrono::duration<double>(now - decision.arrived).count();
    in.game = game_from_wire(*game.sample, view->player);
    if (playing && playing_since)
      in.game.secs_since_playing = std::chrono::duration<double>(now - *playing_since).count();
    return behaviour.step(in, now_s).command;
  }

  void cycle(Clock::time_point now, double now_s) {
    msg::WalkRequest request;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const behaviour::WalkCommand command = decide(now, now_s);
      if (command.motion == behaviour::Motion::kWalk) ++summary.walk_cycles;
      if (command.motion == behaviour::Motion::kKick) ++summary.kicks;
      request = walk_request_to_wire(command, config.robot_id, ++request_id, util::now_ns());
      ++summary.requests;
    }
    request_writer.write(request);
  }
};

BehaviourApp::BehaviourApp(const dds::DdsOptions& dds_options, const BehaviourConfig& config) {
  validate(config);
  impl_ = std::make_unique<Impl>(dds_options, config);
}

BehaviourApp::~BehaviourApp() = default;

void BehaviourApp::run() {
  const BehaviourConfig& c = impl_->config;
  std::cout << nlohmann::json{{"event", "ready"}, {"robot", c.robot_id}, {"rate_hz", c.rate_hz}}.dump()
            << std::endl;
  const auto start = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / c.rate_hz));
  auto next = start;
  while (!stop_.requested()) {
    const auto now = Clock::now();
    if (c.duration_s > 0 && now - start >= std::chrono::duration<double>(c.duration_s)) break;
    impl_->cycle(now, std::chrono::duration<double>(now - start).count());
    next += period;
    if (next < now) next = now + period;  // fell behind: no burst to catch up
    stop_.wait_for(next - Clock::now());
  }
  BehaviourSummary s;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    s = impl_->summary;
  }
  std::cout << nlohmann::json{{"event", "stopped"},
                              {"poses", s.poses},
                              {"poses_refused", s.poses_refused},
                              {"decisions", s.decisions},
                              {"decisions_refused", s.decisions_refused},
                              {"game_packets", s.game_packets},
                              {"requests", s.requests},
                              {"stale_cycles", s.stale_cycles},
                              {"walk_cycles", s.walk_cycles},
                              {"kicks", s.kicks}}
                   .dump()
            << std::endl;
}

}  // namespace naoloop::behaviour_control
