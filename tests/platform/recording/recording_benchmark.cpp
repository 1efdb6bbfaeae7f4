// Recording throughput, with a baseline in the same process.
//
//   recording_benchmark [--quick] [--duration-s 10] [--domain 160] [--zstd-level 1] [--fast-level -50]
//                       [--dir /tmp]
//
// Live: one participant publishes camera images (640x480 YUV422, 30 Hz), joint and inertial
// states (100 Hz, best effort by design), marker detections (30 Hz) and calibration status
// (10 Hz), both reliable; a Recorder (the same class as `naoloop record`) in a second participant
// records everything over the loopback profile. Reported: samples published, recorded and lost
// per topic (no reliable sample may be lost), recorded MB/s and the process's CPU share.
// Offline: the recorded messages are written again as fast as possible, as MCAP (chunks with zstd
// at --zstd-level, at the fast --fast-level, and uncompressed; indexes, CRCs) and as their bare
// payload bytes to a plain file, each with a final fsync, interleaved; the ratios are the cost of
// the MCAP writer against the bare disk write, and each line gives its file's compression.
// Exit code 1 if a reliable sample was lost.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/dds/raw_recorder.h"
#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "platform/recording/zstd_chunk_compressor.h"

namespace naoloop {
namespace {

using Clock = std::chrono::steady_clock;

double cpu_seconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::uint64_t realtime_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

// A few distinct camera frames: a smooth scene with sensor noise, as a real YUV422 image.
std::vector<std::vector<std::uint8_t>> make_frames(int count) {
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<std::vector<std::uint8_t>> frames;
  for (int f = 0; f < count; ++f) {
    std::vector<std::uint8_t> frame(640 * 480 * 2);
    for (int y = 0; y < 480; ++y) {
      for (int x = 0; x < 640; ++x) {
        const std::size_t p = (static_cast<std::size_t>(y) * 640 + x) * 2;
        const double luma = 60 + 0.2 * x + 0.1 * y + 40 * (((x + 4 * f) / 80 + y / 80) % 2) + noise(random);
        frame[p] = static_cast<std::uint8_t>(std::clamp(luma, 0.0, 255.0));
        frame[p + 1] = static_cast<std::uint8_t>(x % 2 == 0 ? 110 + (y / 60) : 140 - (x / 80));
      }
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

struct Counts {
  std::uint64_t published = 0;
};

struct Message {
  std::uint16_t channel;
  std::uint64_t log_time;
  std::vector<std::uint8_t> data;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct BenchmarkOptions {
  double duration_s = 10.0;
  int domain = 160;
  int zstd_level = 1;                         // the live recording's level, and the first offline MCAP line's
  int fast_level = recording::kMinZstdLevel;  // the second offline MCAP line's: the fastest level
  bool quick = false;  // 2 s live, one offline repetition: checks that it runs, figures rough
  std::string dir = std::filesystem::temp_directory_path().string();
};

int run(const BenchmarkOptions& options) {
  dds::DdsOptions dds_options;
  dds_options.domain_id = options.domain;
  dds_options.profile = "loopback";
  const std::string file = options.dir + "/naoloop-recording-benchmark.mcap";
  const double duration_s = options.duration_s;
  const int zstd_level = options.zstd_level;

  dds::RecorderOptions recorder_options;
  recorder_options.output = file;
  recorder_options.mcap.zstd_level = zstd_level;
  auto recorder = std::make_unique<dds::Recorder>(dds_options, recorder_options, "benchmark-recorder");

  dds::Participant participant(dds_options, "benchmark-publisher");
  dds::CameraImageWriter images(participant, dds::topics::kCameraImage);
  dds::JointStateWriter joints(participant, dds::topics::kJointState);
  dds::InertialStateWriter inertial(participant, dds::topics::kInertialState);
  dds::MarkerDetectionWriter detections(participant, dds::topics::kMarkerDetection);
  dds::CalibrationStatusWriter status(participant, dds::topics::kCalibrationStatus);
  const auto matched = [&] {
    return images.matched_readers() > 0 && joints.matched_readers() > 0 && inertial.matched_readers() > 0 &&
           detections.matched_readers() > 0 && status.matched_readers() > 0;
  };
  const auto match_deadline = Clock::now() + std::chrono::seconds(10);
  while (!matched() && Clock::now() < match_deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!matched()) {
    std::cerr << "recording_benchmark: the recorder's readers did not match in 10 s\n";
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  const auto frames = make_frames(8);
  std::map<std::string, Counts> published;
  msg::CameraImage image;
  image.robot_id("nao-1");
  image.camera(msg::CAMERA_TOP);
  image.width_px(640);
  image.height_px(480);
  image.format(msg::PIXEL_YUV422);
  msg::JointState joint;
  joint.robot_id("nao-1");
  msg::InertialState imu;
  imu.robot_id("nao-1");
  msg::MarkerDetection detection;
  detection.robot_id("nao-1");
  detection.found(true);
  detection.corners().resize(9);
  msg::CalibrationStatus state;
  state.robot_id("nao-1");
  state.source("robot");
  state.message("benchmark");

  const double cpu_start = cpu_seconds();
  const auto start = Clock::now();
  const auto end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  std::uint64_t tick = 0;  // 1 ms ticks: 100 Hz = every 10, 30 Hz = every 33.3, 10 Hz = every 100
  std::uint64_t frames_sent = 0;
  std::uint64_t refused = 0;
  for (auto next = start; next < end; next += std::chrono::milliseconds(1), ++tick) {
    std::this_thread::sleep_until(next);
    const std::uint64_t now = realtime_ns();
    if (tick % 10 == 0) {
      joint.stamp_ns(now);
      joint.sequence_number(tick / 10);
      for (int k = 0; k < 25; ++k)
        joint.position_rad()[k] = 0.001 * static_cast<double>(tick % 1000) + 0.01 * k;
      joints.write(joint);
      ++published["naoloop/joint_state"].published;
      imu.stamp_ns(now);
      imu.sequence_number(tick / 10);
      imu.accel_m_s2()[2] = 9.81;
      inertial.write(imu);
      ++published["naoloop/inertial_state"].published;
    }
    if (tick * 30 / 1000 != (tick == 0 ? std::uint64_t(-1) : (tick - 1) * 30 / 1000)) {
      image.stamp_ns(now);
      image.sequence_number(frames_sent);
      image.data(frames[frames_sent % frames.size()]);
      images.write(image);
      ++published["naoloop/camera_image"].published;
      detection.image_stamp_ns(now);
      detection.image_sequence_number(frames_sent);
      if (!detections.write(detection)) ++refused;
      ++published["naoloop/marker_detection"].published;
      ++frames_sent;
    }
    if (tick % 100 == 0) {
      state.stamp_ns(now);
      state.command_id(static_cast<std::uint32_t>(tick / 100));
      if (!status.write(state)) ++refused;
      ++published["naoloop/calibration_status"].published;
    }
  }
  detections.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  status.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double live_s = std::chrono::duration<double>(Clock::now() - start).count();
  recorder->close();
  const double cpu_live = cpu_seconds() - cpu_start;

  std::cout << std::fixed << std::setprecision(2);
  std::cout << "== live recording, " << duration_s << " s, zstd level " << zstd_level << " ==\n";
  std::cout << std::left << std::setw(30) << "topic" << std::right << std::setw(11) << "published"
            << std::setw(10) << "recorded" << std::setw(8) << "lost"
            << "  qos\n";
  std::uint64_t lost_reliable = 0;
  std::uint64_t lost_best_effort = 0;
  for (const auto& t : recorder->topics()) {
    auto p = published.find(t.topic);
    if (p == published.end()) continue;
    const std::uint64_t lost = p->second.published > t.written ? p->second.published - t.written : 0;
    (t.reliable ? lost_reliable : lost_best_effort) += lost;
    std::cout << std::left << std::setw(30) << t.topic << std::right << std::setw(11) << p->second.published
              << std::setw(10) << t.written << std::setw(8) << lost << "  "
              << (t.reliable ? "reliable" : "best effort") << "\n";
  }
  const double payload_mb = static_cast<double>(recorder->payload_bytes_written()) / 1e6;
  const double file_mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::cout << "recorded " << recorder->messages_written() << " messages, " << payload_mb
            << " MB of payload in " << live_s << " s = " << payload_mb / live_s << " MB/s; file " << file_mb
            << " MB (compression " << payload_mb / file_mb << "x)\n"
            << "process CPU (publisher + recorder + DDS): " << 100.0 * cpu_live / live_s << " % of one core\n"
            << "lost reliable samples: " << lost_reliable
            << "; best-effort samples not recorded: " << lost_best_effort << "; writes refused: " << refused
            << "\n";

  // --- offline: the same messages, MCAP writer against a plain file ---
  std::vector<Message> messages;
  std::map<std::uint16_t, recording::Channel> channels;
  std::map<std::uint16_t, recording::Schema> schemas;
  {
    const recording::McapReader reader(file);
    channels = reader.channels();
    schemas = reader.schemas();
    reader.for_each_message({}, [&](const recording::MessageView& m) {
      messages.push_back({m.channel->id, m.log_time_ns, std::vector<std::uint8_t>(m.data, m.data + m.size)});
    });
  }
  std::uint64_t bytes = 0;
  for (const auto& m : messages) bytes += m.data.size();
  const double total_mb = static_cast<double>(bytes) / 1e6;
  const std::string mcap_out = options.dir + "/naoloop-recording-benchmark-offline.mcap";
  const std::string plain_out = options.dir + "/naoloop-recording-benchmark-plain.bin";
  // Each timed write starts without the file of the last one: replacing an existing file would
  // also time the kernel freeing the old one's pages and blocks, which is no part of writing.
  const auto time_mcap = [&](int level) {
    std::filesystem::remove(mcap_out);
    const auto t0 = Clock::now();
    recording::McapWriterOptions o;
    o.zstd_level = level;
    recording::McapWriter w(mcap_out, o);
    std::map<std::uint16_t, std::uint16_t> schema_ids;
    std::map<std::uint16_t, std::uint16_t> channel_ids;
    for (const auto& [id, s] : schemas) schema_ids[id] = w.add_schema(s.name, s.encoding, s.data);
    for (const auto& [id, c] : channels) {
      channel_ids[id] = w.add_channel(schema_ids[c.schema_id], c.topic, c.message_encoding, c.metadata);
    }
    std::uint32_t sequence = 0;
    for (const auto& m : messages) {
      w.write(channel_ids[m.channel], sequence++, m.log_time, m.log_time, m.data.data(), m.data.size());
    }
    w.close();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto time_plain = [&] {
    std::filesystem::remove(plain_out);
    const auto t0 = Clock::now();
    const int fd = ::open(plain_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    for (const auto& m : messages) {
      if (::write(fd, m.data.data(), m.data.size()) != static_cast<ssize_t>(m.data.size()))
        std::perror("write");
    }
    ::fsync(fd);
    ::close(fd);
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  // zstd alone on the same bytes in memory, chunk by chunk on as many threads as the writer has
  // workers: what any zstd recorder could reach on this machine at that level.
  const int workers = recording::McapWriterOptions{}.compression_threads;
  std::vector<std::vector<std::uint8_t>> chunks(1);
  for (const auto& m : messages) {
    if (chunks.back().size() >= recording::McapWriterOptions{}.chunk_size_bytes) chunks.emplace_back();
    chunks.back().insert(chunks.back().end(), m.data.begin(), m.data.end());
  }
  const auto time_zstd_alone = [&](int level) {
    const auto t0 = Clock::now();
    std::vector<std::thread> threads;
    for (int t = 0; t < workers; ++t) {
      threads.emplace_back([&, t] {
        recording::ZstdChunkCompressor compressor(level);
        recording::ChunkBytes out;
        for (std::size_t k = static_cast<std::size_t>(t); k < chunks.size();
             k += static_cast<std::size_t>(workers))
          compressor.compress(chunks[k].data(), chunks[k].size(), out);
      });
    }
    for (auto& t : threads) t.join();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  struct Variant {
    Variant(std::string line_start, int zstd_level) : label(std::move(line_start)), level(zstd_level) {}
    std::string label;  // the line's start, padded to line up
    int level;
    std::vector<double> seconds;
    double file_mb = 0;
    std::vector<double> zstd_alone_seconds;  // for zstd levels
  };
  const auto label = [](const std::string& text) {
    return text + std::string(38 - std::min<std::size_t>(38, text.size()), ' ');
  };
  std::vector<Variant> variants = {
      {label("MCAP, zstd level " + std::to_string(options.zstd_level) + " chunks:"), options.zstd_level},
      {label("MCAP, zstd level " + std::to_string(options.fast_level) + " chunks:"), options.fast_level},
      {label("MCAP, uncompressed chunks:"), 0}};
  std::vector<double> plain;
  const int repetitions = options.quick ? 1 : 3;
  for (int i = 0; i < repetitions; ++i) {  // interleaved: each variant sees the same machine
    plain.push_back(time_plain());
    for (auto& v : variants) {
      v.seconds.push_back(time_mcap(v.level));
      v.file_mb = static_cast<double>(std::filesystem::file_size(mcap_out)) / 1e6;
      if (v.level != 0) v.zstd_alone_seconds.push_back(time_zstd_alone(v.level));
    }
  }
  const double plain_s = median(plain);
  std::cout << "== offline, " << messages.size() << " messages, " << total_mb << " MB, median of "
            << repetitions << " ==\n"
            << label("plain file (write + fsync):") << total_mb / plain_s << " MB/s\n";
  for (const auto& v : variants) {
    const double s = median(v.seconds);
    std::cout << v.label << total_mb / s << " MB/s  (" << plain_s / s << "x the plain file)  compression "
              << total_mb / v.file_mb << "x\n";
    if (v.level == 0) continue;
    const double alone_s = median(v.zstd_alone_seconds);
    std::cout << label("  zstd level " + std::to_string(v.level) + " alone, " + std::to_string(workers) +
                       " threads:")
              << total_mb / alone_s << " MB/s  (the MCAP writer reaches " << alone_s / s << "x of it)\n";
  }
  const double level_s = median(variants[0].seconds);
  std::cout << "the live streams need " << payload_mb / live_s << " MB/s: MCAP with zstd level "
            << options.zstd_level << " has " << (total_mb / level_s) / (payload_mb / live_s)
            << "x headroom\n";
  std::filesystem::remove(file);
  std::filesystem::remove(mcap_out);
  std::filesystem::remove(plain_out);
  return lost_reliable == 0 ? 0 : 1;
}

}  // namespace
}  // namespace naoloop

int main(int argc, char** argv) {
  CLI::App app{"recording throughput: live DDS recording, and the MCAP writer against a plain file"};
  naoloop::BenchmarkOptions options;
  auto* duration = app.add_option("--duration-s", options.duration_s, "how long to publish (10; --quick: 2)")
                       ->check(CLI::Range(1.0, 600.0));
  app.add_option("--domain", options.domain, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--zstd-level", options.zstd_level,
                 "live and first offline chunk compression level (0: none)")
      ->check(CLI::Range(naoloop::recording::kMinZstdLevel, naoloop::recording::kMaxZstdLevel));
  app.add_option("--fast-level", options.fast_level, "the second offline line's zstd level")
      ->check(CLI::Range(naoloop::recording::kMinZstdLevel, naoloop::recording::kMaxZstdLevel));
  app.add_flag("--quick", options.quick, "2 s live, one offline repetition (checks that it runs)");
  app.add_option("--dir", options.dir, "where to write the files (removed at the end)");
  CLI11_PARSE(app, argc, argv);
  if (options.quick && duration->count() == 0) options.duration_s = 2.0;
  try {
    return naoloop::run(options);
  } catch (const std::exception& e) {
    std::cerr << "recording_benchmark: " << e.what() << "\n";
    return 1;
  }
}
