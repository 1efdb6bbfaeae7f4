// naoloop record -o FILE.mcap: records the project's topics into MCAP (see dds/raw_recorder.h); with
// --foxglove also their Foxglove-native channels (common/platform/foxglove/native_recording.h).
//
// Prints one line on stdout when its readers exist ("recording N topics to FILE"), and a summary
// per topic on stderr at the end. Stops on Ctrl-C / SIGTERM, after --duration, or when the file
// reaches --max-size. The file appears under its name when recording ends; until then it is
// FILE.part, which `naoloop bag recover` repairs if the recorder was killed.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/raw_recorder.h"
#include "platform/util/sample_memory.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct RecordOptions {
  dds::DdsFlags dds;
  std::string output;
  std::vector<std::string> topics;
  std::vector<std::string> exclude;
  double max_size_mb = 0;
  double duration_s = 0;
  double chunk_size_kb = 4096;
  double chunk_span_s = 1.0;
  int zstd_level = 1;  // the fastest: a 2-core robot or laptop keeps up with the cameras
  bool foxglove = false;
};

std::string mb(std::uint64_t bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e6 << " MB";
  return out.str();
}

int run_record(const RecordOptions& options) {
  // Before the recorder's threads start: freed samples stay in the heap for the next ones.
  if (const std::string refused = util::keep_freed_sample_memory(); !refused.empty()) {
    std::cerr << "naoloop record: " << refused << "\n";
  }
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the recording is closed, readable
  dds::RecorderOptions recorder_options;
  recorder_options.output = options.output;
  recorder_options.topics = options.topics;
  recorder_options.exclude = options.exclude;
  recorder_options.max_size_bytes = static_cast<std::uint64_t>(options.max_size_mb * 1e6);
  recorder_options.mcap.chunk_size_bytes = static_cast<std::size_t>(options.chunk_size_kb * 1024);
  recorder_options.mcap.chunk_span_ns = static_cast<std::uint64_t>(options.chunk_span_s * 1e9);
  recorder_options.mcap.zstd_level = options.zstd_level;
  recorder_options.foxglove_native = options.foxglove;
  const dds::DdsOptions dds_options = options.dds.resolve();

  dds::Recorder recorder(dds_options, recorder_options);
  for (const auto& s : recorder.skipped()) std::cerr << "naoloop record: skipping " << s << "\n";
  const auto topics = recorder.topics();
  std::cout << "recording " << topics.size() << " topics to " << options.output << "\n" << std::flush;

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto deadline = options.duration_s > 0
                            ? start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(options.duration_s))
                            : Clock::time_point::max();
  std::string why = "interrupted";
  while (true) {
    if (stop.wait_for(std::chrono::milliseconds(50))) break;
    if (Clock::now() >= deadline) {
      why = "duration reached";
      break;
    }
    if (recorder.limit_reached()) {
      why = "size limit reached";
      break;
    }
    if (!recorder.error().empty()) {
      why = "failed";
      break;
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  recorder.close();  // throws if the writer failed
  std::cerr << "naoloop record: " << why << "; " << recorder.messages_written() << " messages, "
            << mb(recorder.file_bytes()) << " in " << std::fixed << std::setprecision(1) << seconds
            << " s to " << options.output << "\n";
  if (options.foxglove) {
    std::cerr << "  and " << recorder.native_messages_written() << " Foxglove-native messages\n";
  }
  for (const auto& t : recorder.topics()) {
    if (t.received == 0) continue;
    std::cerr << "  " << std::left << std::setw(30) << t.topic << std::right << std::setw(8) << t.written
              << " written" << (t.reliable ? "  reliable" : "  best effort");
    if (t.dropped > 0) std::cerr << "  " << t.dropped << " dropped";
    std::cerr << "\n";
  }
  return kOk;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RecordOptions>();
  auto* cmd = app.add_subcommand("record", "record the project's topics into an MCAP file");
  cmd->add_option("-o,--output", options->output, "the MCAP file to write")->required();
  cmd->add_option("--topics", options->topics, "only these topics (full or short names, comma separated)")
      ->delimiter(',');
  cmd->add_option("--exclude", options->exclude, "leave these topics out")->delimiter(',');
  cmd->add_option("--max-size", options->max_size_mb, "stop when the file reaches this many MB (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", options->duration_s, "stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--chunk-size-kb", options->chunk_size_kb, "close a chunk at this many KiB of messages")
      ->check(CLI::Range(1.0, 1048576.0));
  cmd->add_option("--chunk-span-s", options->chunk_span_s,
                  "close a chunk after this many seconds (what a crash can lose at most)")
      ->check(CLI::Range(0.01, 3600.0));
  cmd->add_option("--zstd-level", options->zstd_level,
                  "chunk compression: zstd level 1..19, or -1..-50 for zstd's fast levels (faster, files a "
                  "little larger), 0 for none")
      ->check(CLI::Range(recording::kMinZstdLevel, recording::kMaxZstdLevel));
  cmd->add_flag(
      "--foxglove", options->foxglove,
      "also write Foxglove-native channels (images, marker corners, the field, calibration progress) "
      "so the file opens in Foxglove without set-up");
  options->dds.add_to(*cmd);
  cmd->callback([options, &exit_code] { exit_code = run_record(*options); });
}

}  // namespace naoloop::cli
