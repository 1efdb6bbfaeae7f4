// Recording throughput, with a baseline in the same process.
//
//   recording_benchmark [--quick] [--duration-s 10] [--domain 160] [--zstd-level 1] [--fast-level -50]
//                       [--dir /tmp] [--video /usr/share/doc/opencv-doc/examples/data/vtest.avi]
//
// Live: one participant publishes camera images (640x480 YUV422, 30 Hz), joint and inertial
// states (100 Hz, best effort by design), marker detections (30 Hz) and calibration status
// (10 Hz), both reliable; a Recorder (the same class as `naoloop record`) in a second participant
// records everything over the loopback profile. Reported: samples published, recorded and lost
// per topic (no reliable sample may be lost), recorded MB/s and the process's CPU share.
// Offline: the recorded messages are written again as fast as possible, as MCAP (chunks with zstd
// at --zstd-level, at the fast --fast-level, and uncompressed; indexes, CRCs; each payload handed
// over in its own buffer, as the recorder does) and as their bare
// payload bytes to a plain file, each with a final fsync, interleaved, each from a settled disk (the
// last file removed and synced away before the clock starts), in 5 rounds (medians) after one that
// warms up and is not counted (--quick: one round, no warm-up); the ratios are the cost of
// the MCAP writer against the bare disk write, and each line gives its file's compression. Under
// each zstd line, zstd alone on the same chunks in memory on the writer's threads, in wall time
// (the target) and in the process's processor time (which other load moves much less).
// Two data sets, interleaved: the recorded messages as they are (camera frames with sensor noise,
// sigma 3 on luma), and the same messages with a real video's frames as the camera images
// (--video, cropped to 640x480 YUYV; skipped if it cannot be read). A last table puts the MCAP
// writer's ratio to zstd alone side by side for both sets and both levels, against its target, with
// the load average around the offline runs.
// Exit code 1 if a reliable sample was lost.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "calibration/vision/yuv422.h"
#include "platform/dds/messages.h"
#include "platform/dds/raw_recorder.h"
#include "platform/recording/cdr_decode.h"
#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "platform/recording/zstd_chunk_compressor.h"
#include "platform/util/sample_memory.h"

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
  std::string video = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";  // the real frames' source
};

// One set of messages to write offline: the recorded streams, with camera images of one kind.
struct DataSet {
  std::string name;  // the kind of frames, for the headings
  std::vector<Message> messages;
};

// What the offline comparison found for one data set.
struct OfflineResult {
  double level_ratio = 0;      // MCAP at --zstd-level against zstd alone at that level (median times)
  double fast_ratio = 0;       // the same at --fast-level
  double level_cpu_ratio = 0;  // the same in processor time (the process's, all threads)
  double fast_cpu_ratio = 0;
  double level_mb_s = 0;  // MCAP at --zstd-level, MB/s of payload
};

// One timed run: wall-clock seconds and the process's processor seconds (user + system, all threads).
struct Timing {
  double wall_s = 0;
  double cpu_s = 0;
};

// Times `run`; the processor time is the whole process's, so nothing else of it may run meanwhile.
template <typename Run>
Timing timed(Run&& run) {
  const double cpu0 = cpu_seconds();
  const auto t0 = Clock::now();
  run();
  return {std::chrono::duration<double>(Clock::now() - t0).count(), cpu_seconds() - cpu0};
}

// The 1-minute load average (other processes compete for the same processors), or -1.
double load_average() {
  double load = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  return load;
}

// The ratio the recorder should reach against zstd alone, at both levels and on both kinds of frames.
constexpr double kTargetRatio = 0.9;

// A line's start, padded so that the figures after it line up.
std::string label(const std::string& text) {
  return text + std::string(38 - std::min<std::size_t>(38, text.size()), ' ');
}

// The recorded messages with every camera image's pixels replaced by the next of `frames` (in turn,
// from the first again when there are more images than frames); the other topics unchanged.
std::vector<Message> with_camera_frames(const std::vector<Message>& messages, std::uint16_t camera_channel,
                                        const std::vector<std::vector<std::uint8_t>>& frames) {
  std::vector<Message> out = messages;
  std::size_t next = 0;
  for (auto& m : out) {
    if (m.channel != camera_channel) continue;
    msg::CameraImage image;
    if (!recording::decode_cdr(m.data.data(), m.data.size(), image)) {
      throw std::runtime_error("a recorded camera image does not decode");
    }
    image.data(frames[next++ % frames.size()]);
    m.data = recording::encode_cdr(image);
  }
  return out;
}

// Up to `count` frames of a video as the camera's 640x480 YUYV: the centre of larger frames,
// smaller ones scaled up. Empty if the video cannot be read.
std::vector<std::vector<std::uint8_t>> load_video_frames(const std::string& path, std::size_t count) {
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  std::vector<std::vector<std::uint8_t>> frames;
  cv::VideoCapture video(path);
  if (!video.isOpened()) return frames;
  cv::Mat bgr;
  while (frames.size() < count && video.read(bgr)) {
    cv::Mat sized;
    if (bgr.cols >= kWidth && bgr.rows >= kHeight) {
      sized = bgr(cv::Rect((bgr.cols - kWidth) / 2, (bgr.rows - kHeight) / 2, kWidth, kHeight)).clone();
    } else {
      cv::resize(bgr, sized, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_LINEAR);
    }
    const cv::Mat yuyv = vision::bgr_to_yuyv(sized);
    frames.emplace_back(yuyv.datastart, yuyv.dataend);
  }
  return frames;
}

// Removes the last run's file and waits until the disk has settled: its blocks freed (on a file
// system mounted with `discard` the freeing is a trim that the next journal commit would wait for,
// inside the next run's first fsync) and what the run before wrote on its way to the disk. Each
// timed write then starts from the same idle disk, whatever the lines before it wrote.
void start_from_a_settled_disk(const std::string& path) {
  std::filesystem::remove(path);
  ::sync();
}

// The payloads of `messages` to a plain file (write + fsync), as a baseline: wall seconds.
double time_plain(const std::vector<Message>& messages, const std::string& path) {
  start_from_a_settled_disk(path);
  const auto t0 = Clock::now();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  for (const auto& m : messages) {
    if (::write(fd, m.data.data(), m.data.size()) != static_cast<ssize_t>(m.data.size()))
      std::perror("write");
  }
  ::fsync(fd);
  ::close(fd);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// zstd alone on `chunks` in memory on `workers` threads, each with its context as the writer's workers.
// Each thread takes the next chunk left (not every other one), so that neither idles at the end
// while the other still has two chunks: the best that many threads can do.
Timing time_zstd_alone(const std::vector<std::vector<std::uint8_t>>& chunks, int level, int workers) {
  return timed([&] {
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < workers; ++t) {
      threads.emplace_back([&] {
        recording::ZstdChunkCompressor compressor(level);
        recording::ChunkBytes out;
        for (std::size_t k = next++; k < chunks.size(); k = next++)
          compressor.compress(chunks[k].data(), chunks[k].size(), out);
      });
    }
    for (auto& t : threads) t.join();
  });
}

// One MCAP line of the offline comparison and its timings.
struct OfflineVariant {
  OfflineVariant(std::string line_start, int zstd_level) : label(std::move(line_start)), level(zstd_level) {}
  std::string label;  // the line's start, padded to line up
  int level;
  std::vector<double> seconds;
  std::vector<double> cpu_seconds;
  double file_mb = 0;
  std::vector<double> zstd_alone_seconds;  // for zstd levels
  std::vector<double> zstd_alone_cpu_seconds;
};

// One data set's offline runs.
struct OfflineSet {
  std::vector<std::vector<std::uint8_t>> chunks;  // the payloads as the writer's chunks hold them
  double total_mb = 0;
  std::vector<double> plain;
  std::vector<OfflineVariant> variants;
};

OfflineSet prepare_offline_set(const DataSet& set, const BenchmarkOptions& options) {
  OfflineSet run;
  run.chunks.emplace_back();
  std::uint64_t bytes = 0;
  for (const auto& m : set.messages) {
    if (run.chunks.back().size() >= recording::McapWriterOptions{}.chunk_size_bytes)
      run.chunks.emplace_back();
    run.chunks.back().insert(run.chunks.back().end(), m.data.begin(), m.data.end());
    bytes += m.data.size();
  }
  run.total_mb = static_cast<double>(bytes) / 1e6;
  run.variants = {
      {label("MCAP, zstd level " + std::to_string(options.zstd_level) + " chunks:"), options.zstd_level},
      {label("MCAP, zstd level " + std::to_string(options.fast_level) + " chunks:"), options.fast_level},
      {label("MCAP, uncompressed chunks:"), 0}};
  return run;
}

// Prints one data set's lines and returns its ratios to zstd alone.
OfflineResult report_offline_set(const DataSet& set, const OfflineSet& run, int repetitions, int workers,
                                 const BenchmarkOptions& options) {
  const double plain_s = median(run.plain);
  std::cout << "== offline, " << set.name << ": " << set.messages.size() << " messages, " << run.total_mb
            << " MB, median of " << repetitions << " ==\n"
            << label("plain file (write + fsync):") << run.total_mb / plain_s << " MB/s\n";
  OfflineResult result;
  for (const auto& v : run.variants) {
    const double s = median(v.seconds);
    std::cout << v.label << run.total_mb / s << " MB/s  (" << plain_s / s << "x the plain file)  compression "
              << run.total_mb / v.file_mb << "x\n";
    if (v.level == 0) continue;
    const double alone_s = median(v.zstd_alone_seconds);
    const double cpu_ratio = median(v.zstd_alone_cpu_seconds) / median(v.cpu_seconds);
    std::cout << label("  zstd level " + std::to_string(v.level) + " alone, " + std::to_string(workers) +
                       " threads:")
              << run.total_mb / alone_s << " MB/s  (the MCAP writer reaches " << alone_s / s
              << "x of it; in processor time " << cpu_ratio << "x)\n";
    (v.level == options.zstd_level ? result.level_ratio : result.fast_ratio) = alone_s / s;
    (v.level == options.zstd_level ? result.level_cpu_ratio : result.fast_cpu_ratio) = cpu_ratio;
  }
  result.level_mb_s = run.total_mb / median(run.variants.front().seconds);
  return result;
}

// Wall time is the target's measure; processor time (zstd alone's over the writer's) shows what the
// writer costs beyond zstd whatever else runs on the machine, which moves the wall-time figures.
void print_ratio_table(const std::vector<DataSet>& sets, const std::vector<OfflineResult>& results,
                       const BenchmarkOptions& options) {
  std::cout << "== the MCAP writer against zstd alone on the same chunks and threads (target >= "
            << kTargetRatio << "x) ==\n"
            << label("frames") << std::setw(9) << ("level " + std::to_string(options.zstd_level))
            << std::setw(12) << ("level " + std::to_string(options.fast_level))
            << "   processor time: " << ("level " + std::to_string(options.zstd_level)) << std::setw(12)
            << ("level " + std::to_string(options.fast_level)) << "\n";
  for (std::size_t k = 0; k < sets.size(); ++k) {
    std::cout << label(sets[k].name) << std::setw(8) << results[k].level_ratio << "x" << std::setw(11)
              << results[k].fast_ratio << "x" << std::setw(24) << results[k].level_cpu_ratio << "x"
              << std::setw(11) << results[k].fast_cpu_ratio << "x\n";
  }
}

// The offline comparison for each data set, the sets interleaved round by round so that each
// line sees the same machine: the MCAP writer at the two zstd levels and uncompressed against a
// plain file of the payloads, and zstd alone on the same chunks in memory on as many threads as
// the writer has workers (what any zstd recorder could reach on this machine at that level).
std::vector<OfflineResult> run_offline(const std::vector<DataSet>& sets,
                                       const std::map<std::uint16_t, recording::Channel>& channels,
                                       const std::map<std::uint16_t, recording::Schema>& schemas,
                                       const BenchmarkOptions& options) {
  const std::string mcap_out = options.dir + "/naoloop-recording-benchmark-offline.mcap";
  const std::string plain_out = options.dir + "/naoloop-recording-benchmark-plain.bin";
  // Each timed write starts without the file of the last one: replacing an existing file would
  // also time the kernel freeing the old one's pages and blocks, which is no part of writing.
  const auto time_mcap = [&](const std::vector<Message>& messages, int level) {
    start_from_a_settled_disk(mcap_out);
    // Each payload in a buffer of its own that the writer takes over, as the recorder holds the
    // samples it received (copied here, before the clock starts; freed by the writer, timed).
    std::vector<std::vector<std::uint8_t>> payloads;
    payloads.reserve(messages.size());
    for (const auto& m : messages) payloads.push_back(m.data);
    return timed([&] {
      recording::McapWriterOptions o;
      o.zstd_level = level;
      recording::McapWriter w(mcap_out, o);
      std::map<std::uint16_t, std::uint16_t> schema_ids;
      std::map<std::uint16_t, std::uint16_t> channel_ids;
      for (const auto& [id, s] : schemas) schema_ids[id] = w.add_schema(s.name, s.encoding, s.data);
      for (const auto& [id, c] : channels) {
        channel_ids[id] = w.add_channel(schema_ids[c.schema_id], c.topic, c.message_encoding, c.metadata);
      }
      for (std::size_t k = 0; k < messages.size(); ++k) {
        const auto& m = messages[k];
        w.write(channel_ids[m.channel], static_cast<std::uint32_t>(k), m.log_time, m.log_time,
                std::move(payloads[k]));
      }
      w.close();
    });
  };
  const int workers = recording::McapWriterOptions{}.compression_threads;
  std::vector<OfflineSet> runs;
  for (const auto& set : sets) runs.push_back(prepare_offline_set(set, options));
  // One round: every line once, for each data set in turn. The first round warms up and is not
  // counted: the process's first writer faults in its chunk buffers and its first payloads' heap
  // (tens of ms, once per recorder process, which a recording of minutes does not notice).
  const auto round = [&](bool counted) {
    for (std::size_t k = 0; k < sets.size(); ++k) {
      auto& run = runs[k];
      const double plain_s = time_plain(sets[k].messages, plain_out);
      if (counted) run.plain.push_back(plain_s);
      for (auto& v : run.variants) {
        const Timing mcap = time_mcap(sets[k].messages, v.level);
        v.file_mb = static_cast<double>(std::filesystem::file_size(mcap_out)) / 1e6;
        const Timing alone = v.level == 0 ? Timing{} : time_zstd_alone(run.chunks, v.level, workers);
        if (!counted) continue;
        v.seconds.push_back(mcap.wall_s);
        v.cpu_seconds.push_back(mcap.cpu_s);
        if (v.level == 0) continue;
        v.zstd_alone_seconds.push_back(alone.wall_s);
        v.zstd_alone_cpu_seconds.push_back(alone.cpu_s);
      }
    }
  };
  const int repetitions = options.quick ? 1 : 5;
  const double load_before = load_average();
  if (!options.quick) round(false);
  for (int i = 0; i < repetitions; ++i) round(true);
  std::cout << "(load average " << load_before << " before the offline runs, " << load_average()
            << " after, on " << std::thread::hardware_concurrency() << " processors)\n";
  std::vector<OfflineResult> results;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    results.push_back(report_offline_set(sets[k], runs[k], repetitions, workers, options));
  }
  print_ratio_table(sets, results, options);
  std::filesystem::remove(mcap_out);
  std::filesystem::remove(plain_out);
  return results;
}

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

  // --- offline: the same messages, MCAP writer against a plain file, on two kinds of frames ---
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
  std::uint16_t camera_channel = 0;
  for (const auto& [id, c] : channels) {
    if (c.topic == dds::topics::kCameraImage.name) camera_channel = id;
  }
  const auto camera_images = static_cast<std::size_t>(std::count_if(
      messages.begin(), messages.end(), [&](const Message& m) { return m.channel == camera_channel; }));
  std::vector<DataSet> sets;
  sets.push_back({"noisy frames (sigma 3 on luma)", std::move(messages)});
  const auto video = load_video_frames(options.video, camera_images);
  if (video.empty()) {
    std::cout << "video frames: cannot read " << options.video
              << " (opencv-doc's vtest.avi): no video rows\n";
  } else {
    sets.push_back({"video frames (" + std::filesystem::path(options.video).filename().string() + ")",
                    with_camera_frames(sets.front().messages, camera_channel, video)});
  }
  const auto results = run_offline(sets, channels, schemas, options);

  const auto& noisy = results.front();
  std::cout << "the live streams need " << payload_mb / live_s << " MB/s: MCAP with zstd level "
            << options.zstd_level << " has " << noisy.level_mb_s / (payload_mb / live_s) << "x headroom\n";
  std::filesystem::remove(file);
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
  app.add_option("--video", options.video,
                 "the video whose frames make the second offline data set (opencv-doc's vtest.avi)");
  CLI11_PARSE(app, argc, argv);
  if (options.quick && duration->count() == 0) options.duration_s = 2.0;
  // The process keeps freed samples' memory as `naoloop record` does, so that the writer frees the
  // payloads it took over as the recorder's writer does.
  if (const std::string refused = naoloop::util::keep_freed_sample_memory(); !refused.empty()) {
    std::cerr << "recording_benchmark: " << refused << "\n";
  }
  try {
    return naoloop::run(options);
  } catch (const std::exception& e) {
    std::cerr << "recording_benchmark: " << e.what() << "\n";
    return 1;
  }
}
