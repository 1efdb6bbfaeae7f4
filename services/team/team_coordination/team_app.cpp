#include "team/team_coordination/team_app.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/clock.h"
#include "platform/util/input_error.h"
#include "team/core/formation.h"
#include "team/team_coordination/game_controller_link.h"
#include "team/team_coordination/team_bridge.h"
#include "team/team_coordination/team_wire.h"
#include "team/team_robot/team_robot.h"

namespace naoloop::team_coordination {
namespace {

using util::now_ns;

constexpr double kReturnInterval_s = 1.0;
constexpr double kFreshTeammate_s = 10.0;

TeamBridgeConfig bridge_config(const TeamConfig& c) {
  TeamBridgeConfig b;
  const int port = c.team_port >= 0 ? c.team_port : spl::team_port(c.team);
  b.bind = spl::Endpoint{c.bind_address, static_cast<std::uint16_t>(port)};
  if (c.team_dest.empty()) {
    b.destination = spl::Endpoint{"255.255.255.255", static_cast<std::uint16_t>(spl::team_port(c.team))};
    b.broadcast = true;
  } else {
    b.destination = spl::parse_endpoint(c.team_dest, "--team-dest");
    b.broadcast = b.destination.address.size() >= 4 &&
                  b.destination.address.compare(b.destination.address.size() - 4, 4, ".255") == 0;
  }
  return b;
}

team_robot::TeamRobotConfig robot_config(const TeamConfig& c) {
  team_robot::TeamRobotConfig r;
  r.method = c.method;
  r.formation = team::load_formation(c.formation_file);
  r.player = c.player;
  r.team = c.team;
  r.team_size = c.team_size;
  r.budget_reserve = c.budget_reserve;
  r.send = c.send;
  return r;
}

void validate(const TeamConfig& c) {
  if (c.player < 1 || c.player > c.team_size)
    throw util::InputError("--player", "", "must be 1.." + std::to_string(c.team_size));
  if (c.team < 1 || c.team > 254) throw util::InputError("--team", "", "must be 1..254");
  if (c.team_size < 1 || c.team_size > team::kMaxPlayers)
    throw util::InputError("--team-size", "", "must be 1.." + std::to_string(team::kMaxPlayers));
}

// The eventfd that wakes the loop when a perception arrives; declared before the reader so it
// outlives the reader's callbacks.
struct WakeFd {
  int fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  ~WakeFd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

struct TeamApp::Impl {
  TeamConfig config;
  dds::Participant participant;
  dds::TeamStateWriter state_writer;
  dds::TeamDecisionWriter decision_writer;
  dds::GameControlWriter gc_writer;
  std::mutex mutex;
  std::deque<msg::TeamPerception> perceptions;
  WakeFd wake;
  dds::TeamPerceptionReader perception_reader;
  // The latest valid estimate of this robot's localization, and the team cycles done when it arrived.
  std::optional<LocalizedPose> localized;
  std::uint64_t localized_at_cycle = 0;
  std::optional<msg::BallEstimate> ball;  // the localization's latest, under `mutex`
  std::uint64_t ball_at_cycle = 0;
  std::uint64_t balls_refused = 0;
  std::uint64_t poses_refused = 0;
  std::uint64_t cycles_done = 0;  // counted under `mutex` (the pose listener reads it)
  dds::RobotPoseReader pose_reader;
  dds::BallEstimateReader ball_reader;
  dds::BallEstimateWriter team_ball_writer;
  GameControllerLink gc;
  TeamBridge bridge;
  std::unique_ptr<team_robot::TeamRobot> robot;
  team::Assignment last_decision;
  bool gc_news = false;  // a GameController packet the robot's code has not taken yet
  std::uint32_t last_cycle = 0;
  double last_return_s = -1e9;
  TeamRunSummary summary;

  Impl(const dds::DdsOptions& options, const TeamConfig& c)
      : config(c),
        participant(options, "team/" + c.robot_id),
        state_writer(participant, dds::topics::kTeamState),
        decision_writer(participant, dds::topics::kTeamDecision),
        gc_writer(participant, dds::topics::kGameControl),
        perception_reader(participant, dds::topics::kTeamPerception,
                          [this](const msg::TeamPerception& p, const eprosima::fastdds::dds::SampleInfo&) {
                            if (p.robot_id() != config.robot_id) return;
                            {
                              std::lock_guard<std::mutex> lock(mutex);
                              perceptions.push_back(p);
                            }
                            const std::uint64_t one = 1;
                            if (::write(wake.fd, &one, sizeof(one)) < 0) {
                              // The counter saturating only means the loop is already awake.
                            }
                          }),
        pose_reader(participant, dds::topics::kRobotPose,
                    [this](const msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
                      if (p.robot_id() != config.robot_id) return;
                      const auto pose = localized_pose_from_wire(p);
                      std::lock_guard<std::mutex> lock(mutex);
                      if (!pose) {
                        ++poses_refused;
                        return;
                      }
                      localized = pose;
                      localized_at_cycle = cycles_done;
                    }),
        ball_reader(participant, dds::topics::kBallEstimate,
                    [this](const msg::BallEstimate& b, const eprosima::fastdds::dds::SampleInfo&) {
                      if (b.robot_id() != config.robot_id) return;
                      std::lock_guard<std::mutex> lock(mutex);
                      if (!ball_estimate_usable(b)) {
                        ++balls_refused;
                        return;
                      }
                      ball = b;
                      ball_at_cycle = cycles_done;
                    }),
        team_ball_writer(participant, dds::topics::kTeamBall),
        gc(spl::Endpoint{c.bind_address, static_cast<std::uint16_t>(c.gc_port)}, c.team,
           static_cast<std::uint16_t>(c.return_port)),
        bridge(bridge_config(c)),
        robot(team_robot::make_team_robot(robot_config(c))) {}

  bool penalised_by_game_controller() const {
    if (!gc.latest()) return false;
    return gc.latest()->team(config.team)->players[config.player - 1].penalty != spl::kPenaltyNone;
  }

  // A GameController packet accepted: on DDS at once; the robot's code takes it at its next cycle.
  void on_game_controller() {
    const auto& d = *gc.latest();
    const spl::TeamInfo* ours = d.team(config.team);
    gc_news = true;

    msg::GameControl m;
    m.robot_id(config.robot_id);
    m.stamp_ns(now_ns());
    m.packet_number(d.packet_number);
    m.state(game_state_to_wire(d.state));
    m.set_play(static_cast<std::uint8_t>(d.set_play));
    m.first_half(d.first_half);
    m.kicking_team(d.kicking_team);
    m.our_kickoff(d.kicking_team == config.team);
    m.secs_remaining(d.secs_remaining);
    m.secondary_time(d.secondary_time);
    m.team_number(ours->team_number);
    m.opponent_team_number(d.teams[0].team_number == config.team ? d.teams[1].team_number
                                                                 : d.teams[0].team_number);
    m.message_budget(ours->message_budget);
    for (int p = 1; p <= spl::kMaxNumPlayers; ++p) m.penalty_of_player()[p] = ours->players[p - 1].penalty;
    m.packets_received(static_cast<std::uint32_t>(gc.accepted()));
    m.packets_dropped(static_cast<std::uint32_t>(gc.drops().total()));
    gc_writer.write(m);
  }

  void drain_game_controller() {
    if (gc.drain(std::chrono::milliseconds(0))) on_game_controller();
  }

  // What arrived since the last cycle, handed to the robot's code at this cycle's time: the latest
  // GameController packet, then the team messages in their order of arrival (they wait in the team
  // socket between cycles, as the in-process team holds them until its cycle).
  void take_packets(double now_s) {
    drain_game_controller();
    if (gc_news) robot->on_game_controller(*gc.latest(), now_s);
    gc_news = false;
    bridge.drain(*robot, now_s, std::chrono::milliseconds(0));
  }

  // One perception of this robot, phase by phase: the team's decision, its team message (if the
  // rules and its share of the budget allow), the state and decision on DDS, the GameController's
  // return data.
  void cycle(const msg::TeamPerception& p) {
    const double now = p.time_s();
    last_cycle = p.cycle();
    take_packets(now);
    team::TeammateState own = perception_from_wire(p, config.player);
    const bool from_localization = use_localized_pose(own);
    use_localized_ball(own);
    own.penalised = penalised_by_game_controller();
    own.intention = last_decision.role_of_player[config.player];

    last_decision = robot->decide(own, now);
    if (auto bytes = robot->poll_send(now)) bridge.send(*bytes);
    ++summary.cycles;

    publish_state_and_decision(own, p, now, from_localization);
    team_ball_writer.write(team_ball_to_wire(robot->teammates_ball(now), config.robot_id, now_ns()));
    send_return_data(own, now);
  }

  // The localization's pose replaces the perception's when one arrived within the last
  // pose_timeout_cycles cycles.
  bool use_localized_pose(team::TeammateState& own) {
    std::lock_guard<std::mutex> lock(mutex);
    ++cycles_done;
    if (!localized ||
        cycles_done - localized_at_cycle > static_cast<std::uint64_t>(config.pose_timeout_cycles))
      return false;
    own.pose = localized->pose;
    own.pose_std_m = localized->pose_std_m;
    return true;
  }

  // The localization's ball replaces the perception's under the same rule as the pose; its age is
  // the filter's at the frame plus the time since the frame.
  void use_localized_ball(team::TeammateState& own) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!ball || cycles_done - ball_at_cycle > static_cast<std::uint64_t>(config.pose_timeout_cycles)) return;
    own.ball_seen = ball->known();
    own.ball_x_m = ball->x_m();
    own.ball_y_m = ball->y_m();
    const double since_frame_s =
        std::max(0.0, static_cast<double>(now_ns()) - static_cast<double>(ball->stamp_ns())) * 1e-9;
    own.ball_age_s = ball->known() ? ball->age_s() + since_frame_s : 1e9;
  }

  void publish_state_and_decision(const team::TeammateState& own, const msg::TeamPerception& p, double now,
                                  bool from_localization) {
    msg::TeamState s;
    s.robot_id(config.robot_id);
    s.stamp_ns(now_ns());
    s.cycle(p.cycle());
    s.team_number(static_cast<std::uint8_t>(config.team));
    s.player(static_cast<std::uint8_t>(config.player));
    s.pose().x_m(own.pose.x_m);
    s.pose().y_m(own.pose.y_m);
    s.pose().theta_rad(own.pose.theta_rad);
    s.pose_std_m(own.pose_std_m);
    s.pose_from_localization(from_localization);
    s.ball_seen(own.ball_seen);
    s.ball_x_m(own.ball_x_m);
    s.ball_y_m(own.ball_y_m);
    s.ball_age_s(own.ball_age_s);
    s.fallen(own.fallen);
    s.penalised(own.penalised);
    s.intention(role_to_wire(last_decision.role_of_player[config.player]));
    s.assignment_hash(last_decision.hash());
    s.messages_sent(static_cast<std::uint32_t>(bridge.sent()));
    s.messages_received(static_cast<std::uint32_t>(bridge.received()));
    s.messages_dropped(static_cast<std::uint32_t>(bridge.drops().total()));
    s.gc_packets_received(static_cast<std::uint32_t>(gc.accepted()));
    s.gc_packets_dropped(static_cast<std::uint32_t>(gc.drops().total()));
    s.sends_held_by_budget(static_cast<std::uint32_t>(robot->sends_held_by_budget()));
    state_writer.write(s);
    msg::TeamDecision decision = decision_to_wire(last_decision, config.robot_id, p.cycle(), config.player,
                                                  config.method, robot->heard_within(now, kFreshTeammate_s));
    decision.stamp_ns(now_ns());
    decision_writer.write(decision);
  }

  void send_return_data(const team::TeammateState& own, double now) {
    if (now - last_return_s < kReturnInterval_s) return;
    spl::ReturnData r;
    r.player = static_cast<std::uint8_t>(config.player);
    r.team = static_cast<std::uint8_t>(config.team);
    r.fallen = own.fallen;
    r.pose_x_mm = static_cast<float>(own.pose.x_m * 1000.0);
    r.pose_y_mm = static_cast<float>(own.pose.y_m * 1000.0);
    r.pose_theta_rad = static_cast<float>(own.pose.theta_rad);
    r.ball_age_s = own.ball_seen ? static_cast<float>(own.ball_age_s) : -1.0f;
    if (own.ball_seen) {
      // Robot frame: the ball relative to the robot's pose.
      const double dx = own.ball_x_m - own.pose.x_m, dy = own.ball_y_m - own.pose.y_m;
      const double c = std::cos(own.pose.theta_rad), sn = std::sin(own.pose.theta_rad);
      r.ball_x_mm = static_cast<float>((c * dx + sn * dy) * 1000.0);
      r.ball_y_mm = static_cast<float>((-sn * dx + c * dy) * 1000.0);
    }
    if (gc.send_return(r)) last_return_s = now;
  }

  // Handles what is waiting; waits up to timeout_ms when nothing is.
  void step(int timeout_ms) {
    // The team socket is read at each cycle (take_packets), so it is not waited on here.
    pollfd fds[2] = {{gc.fd(), POLLIN, 0}, {wake.fd, POLLIN, 0}};
    ::poll(fds, 2, timeout_ms);
    std::uint64_t counter = 0;
    if (::read(wake.fd, &counter, sizeof(counter)) < 0) counter = 0;
    // Packets first: whatever was sent before a perception was published belongs before its cycle.
    drain_game_controller();
    std::deque<msg::TeamPerception> todo;
    {
      std::lock_guard<std::mutex> lock(mutex);
      todo.swap(perceptions);
    }
    for (const auto& p : todo) cycle(p);
  }
};

TeamApp::TeamApp(const dds::DdsOptions& dds_options, const TeamConfig& config) {
  validate(config);
  impl_ = std::make_unique<Impl>(dds_options, config);
}

TeamApp::~TeamApp() = default;

spl::Endpoint TeamApp::gc_endpoint() const { return impl_->gc.local(); }
spl::Endpoint TeamApp::team_endpoint() const { return impl_->bridge.local(); }

void TeamApp::run() {
  const TeamConfig& config = impl_->config;
  std::cout << nlohmann::json{{"event", "ready"},
                              {"robot", config.robot_id},
                              {"player", config.player},
                              {"gc_port", gc_endpoint().port},
                              {"team_port", team_endpoint().port}}
                   .dump()
            << std::endl;
  const auto s = run_until_stopped();
  std::cout << nlohmann::json{{"event", "stopped"},
                              {"cycles", s.cycles},
                              {"messages_sent", s.messages_sent},
                              {"messages_received", s.messages_received},
                              {"messages_dropped", s.messages_dropped},
                              {"team_drops", s.team_drops},
                              {"gc_accepted", s.gc_accepted},
                              {"gc_dropped", s.gc_dropped},
                              {"gc_drops", s.gc_drops},
                              {"returns_sent", s.returns_sent},
                              {"held_by_budget", s.held_by_budget},
                              {"robot_poses_refused", s.robot_poses_refused}}
                   .dump()
            << std::endl;
}

TeamRunSummary TeamApp::run_until_stopped() {
  const auto start = std::chrono::steady_clock::now();
  while (!stop_.requested()) {
    if (impl_->config.duration_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            impl_->config.duration_s)
      break;
    impl_->step(50);
  }
  auto& s = impl_->summary;
  s.messages_sent = impl_->bridge.sent();
  s.messages_received = impl_->bridge.received();
  s.messages_dropped = impl_->bridge.drops().total();
  s.gc_accepted = impl_->gc.accepted();
  s.gc_dropped = impl_->gc.drops().total();
  s.returns_sent = impl_->gc.returns_sent();
  s.held_by_budget = impl_->robot->sends_held_by_budget();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    s.robot_poses_refused = impl_->poses_refused;
  }
  s.team_drops = impl_->bridge.drops().summary();
  s.gc_drops = impl_->gc.drops().summary();
  return s;
}

}  // namespace naoloop::team_coordination
