// naoloop bench-dds: the project's DDS path (participant from the XML profiles, typed writer and
// reader, a callback as the services register) against raw Fast DDS with the same QoS and transport,
// for the project's real messages, over shared memory and over UDP on 127.0.0.1, in one run.
// Prints a table (one-way latency p50/p99/max in microseconds, ratios project/raw, burst throughput);
// --json writes the rows. See dds_bench.h for what each path is. A process loads one transport
// profile, so each transport's rows run in a child (`naoloop bench-dds-rows`, internal).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "platform/dds/dds_bench.h"
#include "platform/dds/dds_bench_secure.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/run_report.h"
#include "platform/security/team_pki.h"
#include "platform/util/child_process.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

namespace fs = std::filesystem;

struct BenchDdsOptions {
  std::optional<int> domain;
  bool quick = false;
  std::string json_out;
  bool secure = false;  // also every row with DDS Security on (dds_bench_secure.h)
};

struct BenchRowsOptions {
  std::optional<int> domain;
  bool quick = false;
  std::string transport = "shm";
  std::string out;
  std::string security_dir;  // the project path with DDS Security (its only identity)
};

double ratio(double project, double raw) { return raw > 0.0 ? project / raw : 0.0; }

nlohmann::ordered_json percentiles_json(const util::Percentiles& p) {
  return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}};
}

nlohmann::ordered_json row_json(const dds::BenchRow& row) {
  return {{"type", row.type},
          {"transport", dds::transport_name(row.transport)},
          {"bytes", row.bytes},
          {"rate_hz", row.rate_hz},
          {"project_us", percentiles_json(row.project.latency_us)},
          {"raw_us", percentiles_json(row.raw.latency_us)},
          {"ratio_p50", ratio(row.project.latency_us.p50, row.raw.latency_us.p50)},
          {"ratio_p99", ratio(row.project.latency_us.p99, row.raw.latency_us.p99)},
          {"sent", row.project.sent},
          {"project_received", row.project.received},
          {"raw_received", row.raw.received},
          {"throughput",
           {{"project_msgs_s", row.project.throughput_msgs_s},
            {"raw_msgs_s", row.raw.throughput_msgs_s},
            {"project_mb_s", row.project.throughput_mb_s},
            {"raw_mb_s", row.raw.throughput_mb_s}}}};
}

dds::BenchSettings settings_for(bool quick) {
  dds::BenchSettings settings;
  if (quick) {
    settings.samples = 40;
    settings.image_samples = 15;
    settings.rate_hz = 250.0;
    settings.image_rate_hz = 60.0;
    settings.burst_samples = 100;
    settings.image_burst_samples = 10;
  }
  return settings;
}

void print_table(const nlohmann::ordered_json& rows) {
  std::cout << std::left << std::setw(22) << "type" << std::setw(4) << "tr" << std::right << std::setw(9)
            << "bytes"
            << "  project us:  p50     p99     max   raw us:  p50     p99     max   ratio p50   p99"
            << "   MB/s project     raw\n";
  std::cout << std::fixed;
  for (const auto& r : rows) {
    const auto& p = r.at("project_us");
    const auto& w = r.at("raw_us");
    const auto& t = r.at("throughput");
    std::cout << std::left << std::setw(22) << r.at("type").get<std::string>() << std::setw(4)
              << r.at("transport").get<std::string>() << std::right << std::setw(9)
              << r.at("bytes").get<std::uint64_t>() << std::setprecision(0) << std::setw(17)
              << p.at("p50").get<double>() << std::setw(8) << p.at("p99").get<double>() << std::setw(8)
              << p.at("max").get<double>() << std::setw(14) << w.at("p50").get<double>() << std::setw(8)
              << w.at("p99").get<double>() << std::setw(8) << w.at("max").get<double>()
              << std::setprecision(2) << std::setw(12) << r.at("ratio_p50").get<double>() << std::setw(6)
              << r.at("ratio_p99").get<double>() << std::setprecision(1) << std::setw(15)
              << t.at("project_mb_s").get<double>() << std::setw(8) << t.at("raw_mb_s").get<double>();
    const auto sent = r.at("sent").get<std::uint64_t>();
    const auto project_in = r.at("project_received").get<std::uint64_t>();
    const auto raw_in = r.at("raw_received").get<std::uint64_t>();
    if (project_in < sent || raw_in < sent) {
      std::cout << "  (received " << project_in << " / " << raw_in << " of " << sent << ")";
    }
    std::cout << "\n";
  }
}

// One transport's rows, in this process (the child).
int run_bench_rows(const BenchRowsOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  if (o.transport != "shm" && o.transport != "udp") {
    throw util::InputError("--transport", "", "'" + o.transport + "' is neither shm nor udp");
  }
  const dds::BenchTransport transport =
      o.transport == "shm" ? dds::BenchTransport::kShm : dds::BenchTransport::kUdp;
  dds::DdsOptions base = dds::resolve_dds_options(o.domain, std::string("loopback"));
  base.security_dir = o.security_dir;
  dds::BenchRunner runner(base, transport, stop);
  const std::vector<dds::BenchRow> rows = runner.run_all(settings_for(o.quick));
  if (stop.requested()) return kInterrupted;
  nlohmann::ordered_json doc = nlohmann::ordered_json::array();
  for (const dds::BenchRow& row : rows) doc.push_back(row_json(row));
  std::ofstream out(o.out);
  if (!out) throw std::runtime_error("cannot write " + o.out);
  out << doc.dump(2) << "\n";
  return kOk;
}

int run_bench_dds(const BenchDdsOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  const dds::DdsOptions base = dds::resolve_dds_options(o.domain, std::string("loopback"));
  const auto load_before = launch::machine_load();
  std::cout << "naoloop bench-dds: " << (o.quick ? "quick, " : "") << "DDS domain " << base.domain_id
            << "; one-way latency of the project's path and of raw Fast DDS, interleaved sample by sample\n"
            << std::flush;
  const fs::path work = fs::temp_directory_path() / ("naoloop-bench-dds-" + std::to_string(::getpid()));
  fs::create_directories(work);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  nlohmann::ordered_json secure_rows = nlohmann::ordered_json::array();
  if (o.secure) security::make_run_team((work / "security").string(), {}, "bench-station");
  for (const bool secure : {false, true}) {
    if (secure && !o.secure) break;
    for (const char* transport : {"shm", "udp"}) {
      const std::string out =
          (work / (std::string(transport) + (secure ? "-secure" : "") + ".json")).string();
      std::vector<std::string> argv = {launch::executable_dir() + "/naoloop",
                                       "bench-dds-rows",
                                       "--transport",
                                       transport,
                                       "--domain",
                                       std::to_string(base.domain_id),
                                       "--out",
                                       out};
      if (o.quick) argv.push_back("--quick");
      if (secure) argv.insert(argv.end(), {"--security", (work / "security").string()});
      util::ChildProcess child(argv, false);
      std::optional<int> status;
      while (!(status = child.wait(std::chrono::milliseconds(200)))) {
        if (stop.requested()) {
          child.stop();
          fs::remove_all(work);
          return kInterrupted;
        }
      }
      if (*status != 0) {
        fs::remove_all(work);
        throw std::runtime_error(std::string("the ") + transport + " rows (naoloop bench-dds-rows) " +
                                 child.how_it_ended());
      }
      std::ifstream in(out);
      if (!in) throw std::runtime_error("the " + std::string(transport) + " rows wrote no " + out);
      for (const auto& row : nlohmann::ordered_json::parse(in)) (secure ? secure_rows : rows).push_back(row);
    }
  }
  fs::remove_all(work);
  dds::merge_secure_rows(rows, secure_rows);
  const auto load_after = launch::machine_load();
  print_table(rows);
  if (o.secure) dds::print_secure_table(rows);
  std::cout << std::setprecision(2) << "machine load " << load_before["load_1min"].get<double>()
            << " before, " << load_after["load_1min"].get<double>() << " after (1 min average, "
            << load_after["cores"].get<unsigned>() << " cores)\n";
  if (!o.json_out.empty()) {
    nlohmann::ordered_json doc = {{"quick", o.quick}, {"domain", base.domain_id}, {"secure", o.secure}};
    doc["rows"] = rows;
    doc["load_before"] = load_before;
    doc["load_after"] = load_after;
    std::ofstream out(o.json_out);
    if (!out) throw std::runtime_error("cannot write " + o.json_out);
    out << doc.dump(2) << "\n";
  }
  return kOk;
}

}  // namespace

void add_bench_dds_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchDdsOptions>();
  auto* cmd = app.add_subcommand("bench-dds",
                                 "latency and throughput of the project's DDS path against raw Fast DDS, per "
                                 "message type, over shared memory and UDP loopback");
  cmd->add_flag("--quick", o->quick, "a few samples per row, seconds in all (CI)");
  cmd->add_option("--json", o->json_out, "write the rows as JSON to this file");
  cmd->add_option("--domain", o->domain, "DDS domain id (default: $NAOLOOP_DOMAIN or 0)");
  cmd->add_flag("--secure", o->secure,
                "also every row with DDS Security on (a run PKI): secure_us, secure_ratio_p50 per row");
  cmd->callback([o, &exit_code] { exit_code = run_bench_dds(*o); });
}

void add_bench_dds_rows_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchRowsOptions>();
  auto* cmd = app.add_subcommand("bench-dds-rows", "bench-dds's rows of one transport");
  cmd->group("");  // internal: started by bench-dds
  cmd->add_option("--transport", o->transport, "shm or udp")->required();
  cmd->add_option("--out", o->out, "where to write the rows (JSON)")->required();
  cmd->add_option("--domain", o->domain, "DDS domain id");
  cmd->add_flag("--quick", o->quick, "a few samples per row");
  cmd->add_option("--security", o->security_dir, "the project path with DDS Security from this directory");
  cmd->callback([o, &exit_code] { exit_code = run_bench_rows(*o); });
}

}  // namespace naoloop::cli
