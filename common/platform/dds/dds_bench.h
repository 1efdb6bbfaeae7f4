// What `naoloop bench-dds` measures: the project's DDS path against raw Fast DDS, one row per
// message type and transport.
//
// A row sends the same sample through two paths in the same run, interleaved sample by sample:
//   project: participants built by dds::Participant from the project's XML profiles, a TypedWriter
//            and a TypedReader with a callback, as the services use them;
//   raw:     participants created directly by the DomainParticipantFactory from the QoS that
//            raw_participant_qos() builds (the same transport), a DataWriter and a DataReader with the
//            topic profile's QoS and a DataReaderListener that takes into one preallocated sample.
// Latency is one way: the writer stamps its sample with CLOCK_MONOTONIC (both ends are in this
// process; intra-process delivery is switched off, so every sample crosses the transport), the
// reader's callback subtracts. Throughput: a burst of samples written back to back per path.
//
// Transports: shm = the loopback profile (config/dds/loopback.xml: shared memory for data, UDP on
// 127.0.0.1 for discovery); udp = config/dds/loopback_udp.xml (UDP only, 127.0.0.1). A process
// loads one transport file, so `naoloop bench-dds` runs each transport in a child process.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"
#include "platform/util/percentiles.h"
#include "platform/util/stop_signal.h"

namespace naoloop::dds {

enum class BenchTransport { kShm, kUdp };
const char* transport_name(BenchTransport transport);

// The options the project-path participants of `transport` are built from (dds::Participant).
dds::DdsOptions project_dds_options(const dds::DdsOptions& base, BenchTransport transport);

// The one place the raw participants' QoS is built: the same transport as the project's path.
eprosima::fastdds::dds::DomainParticipantQos raw_participant_qos(const dds::DdsOptions& base,
                                                                 BenchTransport transport,
                                                                 const std::string& name);

struct BenchPathResult {
  util::Percentiles latency_us;
  std::size_t sent = 0;
  std::size_t received = 0;
  double throughput_msgs_s = 0.0;  // burst: samples received per second
  double throughput_mb_s = 0.0;    // the same in megabytes (10^6 bytes) of serialized payload
};

struct BenchRow {
  std::string type;
  BenchTransport transport = BenchTransport::kShm;
  std::size_t bytes = 0;  // serialized size of one sample (CDR, with encapsulation)
  double rate_hz = 0.0;
  BenchPathResult project;
  BenchPathResult raw;
};

struct BenchSettings {
  int samples = 400;             // latency samples per path (small messages)
  int image_samples = 200;       // latency samples per path (images)
  double rate_hz = 1.0 / 0.012;  // small messages: the robot's cycle (83.3 Hz, LoLA)
  double image_rate_hz = 30.0;
  int burst_samples = 400;       // throughput burst per path (small messages)
  int image_burst_samples = 60;  // throughput burst per path (images)
};

// The four participants of one transport (project writer side and reader side, raw likewise), kept
// for every row of that transport.
class BenchRig;

class BenchRunner {
 public:
  // Switches intra-process delivery off for this process, then creates the participants. After
  // `stop` is requested, run_all() ends early (its rows are then incomplete).
  BenchRunner(const dds::DdsOptions& base, BenchTransport transport, const util::StopSignal& stop);
  // (base's profile is replaced by the transport's.)
  ~BenchRunner();
  BenchRunner(const BenchRunner&) = delete;
  BenchRunner& operator=(const BenchRunner&) = delete;

  // Every row of this transport, in the order of the table.
  std::vector<BenchRow> run_all(const BenchSettings& settings);

 private:
  std::unique_ptr<BenchRig> rig_;
};

}  // namespace naoloop::dds
