// naoloop security: the team's DDS Security PKI (common/platform/security/team_pki.h).
//   init DIR            identity CA, permissions CA and the signed governance
//   add-robot ID        a robot's certificate, private key (0600) and signed permissions
//   add-station ID      the same for a station (the solver, the front end, the tools)
//   governance          writes governance.xml again and signs it
//   check               the pre-flight check a secured participant runs (exit 2 naming the fault)
// DIR for all but init: --dir, else $NAOLOOP_SECURITY_DIR.
#include <cstdlib>
#include <iostream>
#include <memory>

#include "command.h"
#include "platform/security/security_files.h"
#include "platform/security/team_pki.h"
#include "platform/util/input_error.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct SecurityOptions {
  std::string dir;
  std::string team = "naoloop";
  std::string id;
  double days = 0.0;  // 0: the default of the command
  std::string not_before;
  std::string not_after;
};

std::string team_dir(const SecurityOptions& o) {
  if (!o.dir.empty()) return o.dir;
  const char* env = std::getenv("NAOLOOP_SECURITY_DIR");
  if (env != nullptr && *env != '\0') return env;
  throw util::InputError("--dir", "", "no security directory: give --dir DIR or set NAOLOOP_SECURITY_DIR");
}

security::Validity validity(const SecurityOptions& o, double default_days) {
  if (o.not_before.empty() != o.not_after.empty()) {
    throw util::InputError(o.not_before.empty() ? "--not-before" : "--not-after", "",
                           "give both --not-before and --not-after, or neither");
  }
  if (!o.not_before.empty()) {
    if (o.days > 0) throw util::InputError("--days", "", "give --days or --not-before/--not-after, not both");
    const security::Validity v{security::parse_utc_time(o.not_before, "--not-before"),
                               security::parse_utc_time(o.not_after, "--not-after")};
    if (v.not_after_s <= v.not_before_s) {
      throw util::InputError("--not-after", "", "must be later than --not-before");
    }
    return v;
  }
  return security::validity_for_days(o.days > 0 ? o.days : default_days);
}

void add_validity_options(CLI::App* sub, SecurityOptions& o, const std::string& default_days) {
  sub->add_option("--days", o.days, "valid from now for this many days (default " + default_days + ")")
      ->check(CLI::PositiveNumber);
  sub->add_option("--not-before", o.not_before, "valid from this UTC time (2026-12-15T10:00:00Z)");
  sub->add_option("--not-after", o.not_after, "valid until this UTC time (may lie in the past: for tests)");
}

int run_add(const SecurityOptions& o, security::Role role) {
  const std::string dir = team_dir(o);
  security::add_identity(dir, o.id, role, validity(o, 365));
  const security::TeamPaths paths(dir);
  std::cout << security::role_name(role) << " " << o.id << ": " << paths.certificate(o.id) << ", "
            << paths.private_key(o.id) << " (0600), " << paths.permissions(o.id) << "\n";
  return kOk;
}

}  // namespace

void add_security_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SecurityOptions>();
  auto* cmd = app.add_subcommand("security", "the team's DDS Security PKI: CAs, identities, governance");
  cmd->require_subcommand(1);

  auto* init = cmd->add_subcommand("init", "create the team's identity CA, permissions CA and governance");
  init->add_option("dir", o->dir, "the team security directory to create")->required();
  init->add_option("--team", o->team, "the team's name (the O of every subject)");
  add_validity_options(init, *o, "3650");
  init->callback([o, &exit_code] {
    security::init_team(o->dir, o->team, validity(*o, 3650));
    const security::TeamPaths paths(o->dir);
    std::cout << "team '" << o->team << "': " << paths.identity_ca() << ", " << paths.permissions_ca() << ", "
              << paths.governance() << " (CA keys in " << o->dir << "/private, 0600)\n";
    exit_code = kOk;
  });

  for (const auto role : {security::Role::kRobot, security::Role::kStation}) {
    const std::string name = "add-" + std::string(security::role_name(role));
    auto* add = cmd->add_subcommand(name, "issue a " + std::string(security::role_name(role)) +
                                              " identity: certificate, key, permissions");
    add->add_option("id", o->id, "the identity's id (the robot id, or the station's name)")->required();
    add->add_option("--dir", o->dir, "team security directory (default: $NAOLOOP_SECURITY_DIR)");
    add_validity_options(add, *o, "365");
    add->callback([o, role, &exit_code] { exit_code = run_add(*o, role); });
  }

  auto* governance = cmd->add_subcommand("governance", "write and sign the governance document");
  governance->add_option("--dir", o->dir, "team security directory (default: $NAOLOOP_SECURITY_DIR)");
  governance->callback([o, &exit_code] {
    const std::string dir = team_dir(*o);
    security::write_governance(dir);
    std::cout << security::TeamPaths(dir).governance() << "\n";
    exit_code = kOk;
  });

  auto* check = cmd->add_subcommand("check", "check an identity's files as a secured participant does");
  check->add_option("--dir", o->dir, "team security directory (default: $NAOLOOP_SECURITY_DIR)");
  check->add_option("--identity", o->id, "the identity (default: the directory's only one)");
  check->callback([o, &exit_code] {
    const auto files = security::team_security_files(team_dir(*o), o->id, "--identity");
    security::check_security_files(files);
    std::cout << "ok: " << files.certificate << "\n";
    exit_code = kOk;
  });
}

}  // namespace naoloop::cli
