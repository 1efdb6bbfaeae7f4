#include "platform/dds/dds_bench.h"

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <time.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "platform/dds/messages.h"
#include "platform/util/config_dir.h"
#include "platform/util/stop_signal.h"

namespace naoloop::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr const char* kRobot = "bench-1";
constexpr double kMatchTimeoutS = 10.0;

std::uint64_t monotonic_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000ULL + static_cast<std::uint64_t>(t.tv_nsec);
}

void sleep_until_ns(std::uint64_t deadline_ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(deadline_ns / 1000000000ULL);
  t.tv_nsec = static_cast<long>(deadline_ns % 1000000000ULL);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) != 0) {
  }
}

// Every participant of this process sends through its transport, never by intra-process delivery.
void switch_off_intraprocess_delivery() {
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  eprosima::fastrtps::LibrarySettingsAttributes settings = XMLProfileManager::library_settings();
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  XMLProfileManager::library_settings(settings);
}

// What a reader's callback records: one-way latencies while measuring latency, the count and the
// time of the last sample during a burst. Filled from the listener thread, read after it. Samples
// stamped before start() (a late one of the previous phase) are not counted.
class Reception {
 public:
  void start(std::size_t capacity) {
    std::lock_guard<std::mutex> lock(mutex_);
    latency_us_.clear();
    latency_us_.reserve(capacity);
    capacity_ = capacity;
    count_ = 0;
    last_ns_ = 0;
    since_ns_ = monotonic_ns();
  }
  void record(std::uint64_t stamp_ns) {
    const std::uint64_t now = monotonic_ns();
    std::lock_guard<std::mutex> lock(mutex_);
    if (stamp_ns < since_ns_) return;
    ++count_;
    if (latency_us_.size() < capacity_) latency_us_.push_back(static_cast<double>(now - stamp_ns) / 1000.0);
    last_ns_ = now;
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  std::uint64_t last_ns() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_ns_;
  }
  std::vector<double> latencies_us() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latency_us_;
  }

 private:
  mutable std::mutex mutex_;
  std::uint64_t since_ns_ = std::numeric_limits<std::uint64_t>::max();
  std::size_t capacity_ = 0;
  std::vector<double> latency_us_;
  std::size_t count_ = 0;
  std::uint64_t last_ns_ = 0;
};

fdds::DomainParticipant* create_raw_participant(const dds::DdsOptions& base, BenchTransport transport,
                                                const std::string& name) {
  auto* participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(base.domain_id), raw_participant_qos(base, transport, name));
  if (participant == nullptr) throw std::runtime_error("could not create the raw DDS participant " + name);
  return participant;
}

void delete_raw_participant(fdds::DomainParticipant* participant) {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

// The raw pair: a DataWriter and a DataReader with the topic profile's QoS on topic "bench_raw/...".
template <typename Message, typename PubSubType, typename StampOf>
class RawPair : private fdds::DataReaderListener {
 public:
  RawPair(fdds::DomainParticipant& writer_side, fdds::DomainParticipant& reader_side,
          const dds::TopicSpec& spec, Reception& reception, StampOf stamp_of)
      : writer_side_(writer_side), reader_side_(reader_side), reception_(reception), stamp_of_(stamp_of) {
    const std::string topic_name = "bench_raw/" + std::string(spec.name);
    for (auto* p : {&writer_side_, &reader_side_}) {
      fdds::TypeSupport type(new PubSubType());
      if (type.register_type(p) != ReturnCode_t::RETCODE_OK) throw std::runtime_error("raw: register_type");
    }
    writer_topic_ = find_or_create_topic(writer_side_, topic_name, std::string(spec.type_name));
    reader_topic_ = find_or_create_topic(reader_side_, topic_name, std::string(spec.type_name));
    publisher_ = writer_side_.create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = reader_side_.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::DataWriterQos writer_qos;
    fdds::DataReaderQos reader_qos;
    if (publisher_->get_datawriter_qos_from_profile(std::string(spec.writer_profile), writer_qos) !=
            ReturnCode_t::RETCODE_OK ||
        subscriber_->get_datareader_qos_from_profile(std::string(spec.reader_profile), reader_qos) !=
            ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("raw: no QoS profile for " + std::string(spec.name));
    }
    writer_ = publisher_->create_datawriter(writer_topic_, writer_qos);
    reader_ =
        subscriber_->create_datareader(reader_topic_, reader_qos, this, fdds::StatusMask::data_available());
    if (writer_ == nullptr || reader_ == nullptr) throw std::runtime_error("raw: could not create the pair");
  }
  ~RawPair() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    publisher_->delete_datawriter(writer_);
    reader_side_.delete_subscriber(subscriber_);
    writer_side_.delete_publisher(publisher_);
  }
  RawPair(const RawPair&) = delete;
  RawPair& operator=(const RawPair&) = delete;

  bool write(Message& message) { return writer_->write(&message); }
  bool matched() const {
    fdds::PublicationMatchedStatus w;
    fdds::SubscriptionMatchedStatus r;
    writer_->get_publication_matched_status(w);
    reader_->get_subscription_matched_status(r);
    return w.current_count > 0 && r.current_count > 0;
  }

 private:
  static fdds::Topic* find_or_create_topic(fdds::DomainParticipant& p, const std::string& name,
                                           const std::string& type) {
    if (auto* existing = dynamic_cast<fdds::Topic*>(p.lookup_topicdescription(name))) return existing;
    auto* topic = p.create_topic(name, type, fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("raw: could not create topic " + name);
    return topic;
  }
  void on_data_available(fdds::DataReader* reader) override {
    while (reader->take_next_sample(&sample_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (info_.valid_data) reception_.record(stamp_of_(sample_));
    }
  }

  fdds::DomainParticipant& writer_side_;
  fdds::DomainParticipant& reader_side_;
  Reception& reception_;
  StampOf stamp_of_;
  Message sample_;
  fdds::SampleInfo info_;
  fdds::Topic* writer_topic_ = nullptr;
  fdds::Topic* reader_topic_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

double seconds_between(std::uint64_t from_ns, std::uint64_t to_ns) {
  return to_ns > from_ns ? static_cast<double>(to_ns - from_ns) * 1e-9 : 0.0;
}

// Waits until `done`, `timeout_s` or a stop; false unless done.
template <typename Done>
bool wait_for(Done done, double timeout_s, const util::StopSignal& stop) {
  const std::uint64_t deadline = monotonic_ns() + static_cast<std::uint64_t>(timeout_s * 1e9);
  while (!done()) {
    if (monotonic_ns() > deadline || stop.requested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// --- the samples: the project's real messages, filled as the services fill them ---

msg::JointState joint_state() {
  msg::JointState m;
  m.robot_id(kRobot);
  for (std::size_t i = 0; i < 25; ++i) {
    m.position_rad()[i] = 0.01 * static_cast<double>(i);
    m.raw_position_rad()[i] = 0.01 * static_cast<double>(i);
    m.commanded_rad()[i] = 0.01 * static_cast<double>(i);
    m.current_a()[i] = 0.1f;
    m.temperature_c()[i] = 40.0f;
    m.stiffness()[i] = 1.0;
  }
  m.offsets_version(3);
  m.offsets_station_id("station-1");
  return m;
}

msg::InertialState inertial_state() {
  msg::InertialState m;
  m.robot_id(kRobot);
  m.torso_roll_rad(0.01);
  m.torso_pitch_rad(-0.02);
  m.gyro_rad_s()[2] = 0.1;
  m.accel_m_s2()[2] = 9.81;
  return m;
}

msg::CameraImage camera_image(std::uint32_t width_px, std::uint32_t height_px) {
  msg::CameraImage m;
  m.robot_id(kRobot);
  m.camera(msg::CAMERA_TOP);
  m.width_px(width_px);
  m.height_px(height_px);
  m.format(msg::PIXEL_YUV422);
  m.data().resize(static_cast<std::size_t>(width_px) * height_px * 2);
  for (std::size_t i = 0; i < m.data().size(); ++i) m.data()[i] = static_cast<std::uint8_t>(i * 7);
  return m;
}

msg::MarkerDetection marker_detection() {
  msg::MarkerDetection m;
  m.robot_id(kRobot);
  m.camera(msg::CAMERA_BOTTOM);
  m.width_px(640);
  m.height_px(480);
  m.found(true);
  m.quality(0.9);
  for (std::uint32_t id = 0; id < 9; ++id) {
    msg::MarkerCorner corner;
    corner.id(id);
    corner.u_px(200.0 + 40.0 * (id % 3));
    corner.v_px(300.0 + 40.0 * (id / 3));
    m.corners().push_back(corner);
  }
  return m;
}

msg::CalibrationSample calibration_sample() {
  msg::CalibrationSample m;
  m.robot_id(kRobot);
  m.session_id("session-20261215-103000");
  m.station_id("station-1");
  m.sample_index(4);
  for (std::size_t i = 0; i < 25; ++i) m.joint_position_rad()[i] = 0.02 * static_cast<double>(i);
  m.detection(marker_detection());
  return m;
}

msg::CalibrationOffsets calibration_offsets() {
  msg::CalibrationOffsets m;
  m.robot_id(kRobot);
  m.version(7);
  m.session_id("session-20261215-103000");
  m.station_id("station-1");
  const char* names[] = {"LHipYawPitch", "LHipRoll",      "LHipPitch",     "LKneePitch",    "LAnklePitch",
                         "LAnkleRoll",   "RHipRoll",      "RHipPitch",     "RKneePitch",    "RAnklePitch",
                         "RAnkleRoll",   "HeadYaw",       "HeadPitch",     "TopCameraX",    "TopCameraY",
                         "TopCameraZ",   "BottomCameraX", "BottomCameraY", "BottomCameraZ", "ImuRoll"};
  for (const char* name : names) {
    msg::ParameterEstimate p;
    p.name(name);
    p.value_rad(0.001);
    p.stddev_rad(0.0001);
    m.parameters().push_back(p);
  }
  m.samples(12);
  m.accepted(true);
  m.verdict("accepted");
  return m;
}

}  // namespace

const char* transport_name(BenchTransport transport) {
  return transport == BenchTransport::kShm ? "shm" : "udp";
}

dds::DdsOptions project_dds_options(const dds::DdsOptions& base, BenchTransport transport) {
  dds::DdsOptions options = base;
  options.profile =
      transport == BenchTransport::kShm ? "loopback" : util::config_path("dds/loopback_udp.xml");
  return options;
}

fdds::DomainParticipantQos raw_participant_qos(const dds::DdsOptions& base, BenchTransport transport,
                                               const std::string& name) {
  const dds::DdsOptions options = project_dds_options(base, transport);
  dds::load_dds_profiles(options);
  fdds::DomainParticipantQos qos;
  if (fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
          dds::kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("DDS participant profile '") + dds::kParticipantProfile +
                             "' not found in " + dds::transport_profile_path(options.profile));
  }
  qos.name(name);
  return qos;
}

class BenchRig {
 public:
  BenchRig(const dds::DdsOptions& base, BenchTransport transport, const util::StopSignal& stop)
      : transport_(transport),
        stop_(stop),
        project_writer_side_(project_dds_options(base, transport), "naoloop-bench-dds/project-writer"),
        project_reader_side_(project_dds_options(base, transport), "naoloop-bench-dds/project-reader"),
        raw_writer_side_(create_raw_participant(base, transport, "naoloop-bench-dds/raw-writer")),
        raw_reader_side_(create_raw_participant(base, transport, "naoloop-bench-dds/raw-reader")) {}
  ~BenchRig() {
    delete_raw_participant(raw_reader_side_);
    delete_raw_participant(raw_writer_side_);
  }
  BenchRig(const BenchRig&) = delete;
  BenchRig& operator=(const BenchRig&) = delete;

  // One row: `sample` through both paths. `stamp` gives the sample's stamp field to write into.
  template <typename Message, typename PubSubType, typename Stamp>
  BenchRow run_row(const std::string& type, const dds::Topic<Message>& spec, Message sample, Stamp stamp,
                   int samples, double rate_hz, int burst) {
    BenchRow row;
    row.type = type;
    row.transport = transport_;
    row.rate_hz = rate_hz;
    PubSubType pubsub;
    row.bytes = pubsub.getSerializedSizeProvider(&sample)();

    auto stamp_of = [stamp](const Message& m) { return stamp(const_cast<Message&>(m)); };
    Reception project_in;
    Reception raw_in;
    dds::TypedWriter<Message, PubSubType> project_writer(project_writer_side_, spec);
    dds::TypedReader<Message, PubSubType> project_reader(
        project_reader_side_, spec, [&project_in, &stamp_of](const Message& m, const fdds::SampleInfo&) {
          project_in.record(stamp_of(m));
        });
    RawPair<Message, PubSubType, decltype(stamp_of)> raw(*raw_writer_side_, *raw_reader_side_, spec, raw_in,
                                                         stamp_of);
    if (!wait_for(
            [&] {
              return project_writer.matched_readers() > 0 && project_reader.matched_writers() > 0 &&
                     raw.matched();
            },
            kMatchTimeoutS, stop_)) {
      throw std::runtime_error("bench-dds: the " + type + " writers and readers did not match within " +
                               std::to_string(kMatchTimeoutS) + " s (" + transport_name(transport_) + ")");
    }
    // A few samples first, so both paths have their buffers and caches warm.
    const std::uint64_t period_ns = static_cast<std::uint64_t>(1e9 / rate_hz);
    const int warmup = 5;
    auto interleave = [&](int count) {
      std::uint64_t next = monotonic_ns();
      for (int i = 0; i < count && !stop_.requested(); ++i) {
        stamp(sample) = monotonic_ns();
        project_writer.write(sample);
        sleep_until_ns(next + period_ns / 2);
        stamp(sample) = monotonic_ns();
        raw.write(sample);
        next += period_ns;
        sleep_until_ns(next);
      }
    };
    project_in.start(0);
    raw_in.start(0);
    interleave(warmup);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));

    project_in.start(static_cast<std::size_t>(samples));
    raw_in.start(static_cast<std::size_t>(samples));
    interleave(samples);
    const auto all_in = [&] {
      return project_in.count() >= static_cast<std::size_t>(samples) &&
             raw_in.count() >= static_cast<std::size_t>(samples);
    };
    wait_for(all_in, 1.0, stop_);
    row.project.sent = row.raw.sent = static_cast<std::size_t>(samples);
    row.project.received = project_in.count();
    row.raw.received = raw_in.count();
    row.project.latency_us = util::percentiles(project_in.latencies_us());
    row.raw.latency_us = util::percentiles(raw_in.latencies_us());

    // Throughput: each path on its own, samples back to back.
    auto measure_burst = [&](Reception& in, auto&& write_one, BenchPathResult& out) {
      in.start(0);
      const std::uint64_t start = monotonic_ns();
      for (int i = 0; i < burst && !stop_.requested(); ++i) {
        stamp(sample) = monotonic_ns();
        write_one();
      }
      const std::size_t want = static_cast<std::size_t>(burst);
      // Settled: everything in, or nothing new for 100 ms.
      std::size_t seen = 0;
      for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const std::size_t now = in.count();
        if (now >= want || now == seen) break;
        seen = now;
      }
      const double elapsed_s = seconds_between(start, in.last_ns());
      if (elapsed_s > 0.0) {
        out.throughput_msgs_s = static_cast<double>(in.count()) / elapsed_s;
        out.throughput_mb_s = out.throughput_msgs_s * static_cast<double>(row.bytes) * 1e-6;
      }
    };
    measure_burst(
        project_in, [&] { project_writer.write(sample); }, row.project);
    measure_burst(
        raw_in, [&] { raw.write(sample); }, row.raw);
    return row;
  }

  BenchTransport transport() const { return transport_; }

 private:
  BenchTransport transport_;
  const util::StopSignal& stop_;  // the benchmark's: loops and waits end early
  dds::Participant project_writer_side_;
  dds::Participant project_reader_side_;
  fdds::DomainParticipant* raw_writer_side_ = nullptr;
  fdds::DomainParticipant* raw_reader_side_ = nullptr;
};

BenchRunner::BenchRunner(const dds::DdsOptions& base, BenchTransport transport,
                         const util::StopSignal& stop) {
  dds::load_dds_profiles(project_dds_options(base, transport));
  switch_off_intraprocess_delivery();
  rig_ = std::make_unique<BenchRig>(base, transport, stop);
}

BenchRunner::~BenchRunner() = default;

std::vector<BenchRow> BenchRunner::run_all(const BenchSettings& s) {
  std::vector<BenchRow> rows;
  auto& rig = *rig_;
  auto stamp_field = [](auto& m) -> std::uint64_t& { return m.stamp_ns(); };
  rows.push_back(rig.run_row<msg::JointState, msg::JointStatePubSubType>(
      "joint_state", dds::topics::kJointState, joint_state(), stamp_field, s.samples, s.rate_hz,
      s.burst_samples));
  rows.push_back(rig.run_row<msg::InertialState, msg::InertialStatePubSubType>(
      "inertial_state", dds::topics::kInertialState, inertial_state(), stamp_field, s.samples, s.rate_hz,
      s.burst_samples));
  rows.push_back(rig.run_row<msg::CameraImage, msg::CameraImagePubSubType>(
      "camera_image_640x480", dds::topics::kCameraImage, camera_image(640, 480), stamp_field, s.image_samples,
      s.image_rate_hz, s.image_burst_samples));
  rows.push_back(rig.run_row<msg::CameraImage, msg::CameraImagePubSubType>(
      "camera_image_1280x960", dds::topics::kCameraImage, camera_image(1280, 960), stamp_field,
      s.image_samples, s.image_rate_hz, s.image_burst_samples));
  rows.push_back(rig.run_row<msg::MarkerDetection, msg::MarkerDetectionPubSubType>(
      "marker_detection", dds::topics::kMarkerDetection, marker_detection(),
      [](msg::MarkerDetection& m) -> std::uint64_t& { return m.image_stamp_ns(); }, s.samples, s.rate_hz,
      s.burst_samples));
  rows.push_back(rig.run_row<msg::CalibrationSample, msg::CalibrationSamplePubSubType>(
      "calibration_sample", dds::topics::kCalibrationSample, calibration_sample(), stamp_field, s.samples,
      s.rate_hz, s.burst_samples));
  rows.push_back(rig.run_row<msg::CalibrationOffsets, msg::CalibrationOffsetsPubSubType>(
      "calibration_offsets", dds::topics::kCalibrationOffsets, calibration_offsets(), stamp_field, s.samples,
      s.rate_hz, s.burst_samples));
  return rows;
}

}  // namespace naoloop::dds
