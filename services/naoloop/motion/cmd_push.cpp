// naoloop push: an external push on a simulated robot (naoloop/push_command, push_sender.h).
//
//   naoloop push --robot ID --impulse-ns X --direction front|back|left|right [--duration-s 0.1]
//                [--start-cycle N] [--body torso] [--push-id 1] [--wait-s 10] [--json]
//
// Waits for the robot's sensing service to have its push reader, sends the push (reliable) and
// waits for the acknowledgment. The physics backend applies it before the step from frame N (a
// lockstep robot only at exactly that cycle: name one ahead of the run; 0 = at once); any other
// backend refuses it and says so on its stderr. Exit 0 delivered, 1 no such robot (or no
// acknowledgment) in time, 2 bad input.
#include <iostream>
#include <sstream>

#include "command.h"
#include "motion/stability_control/push_sender.h"
#include "motion_commands.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/json_codec.h"
#include "platform/util/cli_validators.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

struct PushOptions {
  dds::DdsFlags dds;
  std::string robot;
  double impulse_ns = 0.0;
  std::string direction;
  double duration_s = 0.1;
  std::uint64_t start_cycle = 0;
  std::string body = "torso";
  std::uint32_t push_id = 1;
  double wait_s = 10.0;
  bool json = false;
};

int run_push(const PushOptions& o) {
  stability_control::PushSpec spec;
  spec.robot = o.robot;
  spec.push_id = o.push_id;
  spec.impulse_ns = o.impulse_ns;
  spec.direction = stability_control::parse_push_direction(o.direction, "--direction");
  spec.duration_s = o.duration_s;
  spec.start_cycle = o.start_cycle;
  spec.body = o.body;
  msg::PushCommand push = stability_control::make_push_command(spec);
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  const dds::DdsOptions dds_options = o.dds.resolve();
  dds::DiscoveryMonitor discovery;
  dds::Participant participant(dds_options, "naoloop-push", &discovery);
  stability_control::PushSender sender(participant, discovery, o.robot);

  std::string failure;
  if (!sender.wait_for_robot(o.wait_s, stop)) {
    if (stop.requested()) return kInterrupted;
    std::ostringstream why;
    why << "no sensing service of robot '" << o.robot << "' with a push reader on domain "
        << dds_options.domain_id << " within " << o.wait_s << " s";
    failure = why.str();
  } else {
    if (!sender.send(push, 5.0)) failure = "the push was not acknowledged within 5 s";
  }
  const std::string when =
      push.start_cycle() == 0 ? std::string("at once") : "at cycle " + std::to_string(push.start_cycle());
  if (o.json) {
    nlohmann::ordered_json doc = dds::to_json(push);
    doc["direction"] = stability_control::push_direction_name(spec.direction);
    doc["impulse_ns"] = spec.impulse_ns;
    doc["domain"] = dds_options.domain_id;
    doc["delivered"] = failure.empty();
    if (!failure.empty()) doc["error"] = failure;
    std::cout << doc.dump(2) << "\n";
  } else if (failure.empty()) {
    std::cout << "push " << push.push_id() << " to " << o.robot << ": " << spec.impulse_ns << " N s from the "
              << stability_control::push_direction_name(spec.direction) << " ("
              << spec.impulse_ns / spec.duration_s << " N for " << spec.duration_s << " s on " << spec.body
              << "), " << when << ": delivered\n";
  }
  if (!failure.empty()) {
    std::cerr << "naoloop push: " << failure << "\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace

void add_push_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PushOptions>();
  auto* cmd = app.add_subcommand(
      "push",
      "push a simulated robot (physics backend): an impulse from the front, back, left or right at a cycle");
  cmd->add_option("--robot", o->robot, "robot id")->required()->check(util::safe_name_validator());
  cmd->add_option("--impulse-ns", o->impulse_ns, "impulse in N s (force = impulse / duration), (0, 200]")
      ->required();
  cmd->add_option("--direction", o->direction,
                  "where the push comes from: front (force towards -x), back (+x), left (-y), right (+y)")
      ->required();
  cmd->add_option("--duration-s", o->duration_s, "how long the force lasts, simulated seconds (default 0.1)");
  cmd->add_option("--start-cycle", o->start_cycle,
                  "the robot's sensor cycle it starts at (0: at once; lockstep robots apply it only at "
                  "exactly this cycle)");
  cmd->add_option("--body", o->body, "the body pushed: torso or a link name (default torso)")
      ->check(util::safe_name_validator());
  cmd->add_option("--push-id", o->push_id, "the push's id (increment it per push of one sender; default 1)");
  cmd->add_option("--wait-s", o->wait_s, "how long to wait for the robot (default 10)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_flag("--json", o->json, "print the push and its delivery as JSON");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_push(*o); });
}

}  // namespace naoloop::cli
