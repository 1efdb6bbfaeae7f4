// The XML profiles: every file parses, and the QoS of each kind of topic is what the design says.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/xmlparser/XMLParser.h>
#include <fastrtps/xmlparser/XMLTree.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "platform/dds/dds_options.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"

namespace naoloop::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

TEST(Profiles, EveryProfileFileParses) {
  for (const char* name : {"loopback", "lan", "discovery-client"}) {
    eprosima::fastrtps::xmlparser::up_base_node_t root;
    EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLParser::loadXML(transport_profile_path(name), root),
              eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK)
        << name;
  }
  eprosima::fastrtps::xmlparser::up_base_node_t root;
  EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLParser::loadXML(qos_profile_path(), root),
            eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK);
}

// Writer and reader QoS profiles are read through a publisher and a subscriber (Fast DDS 2.9).
class LoadedProfiles : public ::testing::Test {
 protected:
  void SetUp() override {
    participant = std::make_unique<Participant>(DdsOptions{100, "loopback"}, "profiles-test");
    publisher = participant->get().create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber = participant->get().create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ReturnCode_t writer_qos(std::string_view profile, fdds::DataWriterQos& qos) {
    return publisher->get_datawriter_qos_from_profile(std::string(profile), qos);
  }
  ReturnCode_t reader_qos(std::string_view profile, fdds::DataReaderQos& qos) {
    return subscriber->get_datareader_qos_from_profile(std::string(profile), qos);
  }
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  std::unique_ptr<Participant> participant;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
};

TEST_F(LoadedProfiles, LoopbackParticipantUsesOnlyShmAndLoopbackUdpWithUnicastDiscovery) {
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile(kParticipantProfile, qos), ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  bool has_shm = false;
  bool has_udp = false;
  for (const auto& descriptor : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(descriptor)) {
      has_udp = true;
      ASSERT_EQ(udp->interfaceWhiteList.size(), 1u);
      EXPECT_EQ(udp->interfaceWhiteList[0], "127.0.0.1");
    } else if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(descriptor)) {
      has_shm = true;
    } else {
      ADD_FAILURE() << "unexpected transport in the loopback profile";
    }
  }
  EXPECT_TRUE(has_shm);
  EXPECT_TRUE(has_udp);
  const auto& builtin = qos.wire_protocol().builtin;
  ASSERT_FALSE(builtin.initialPeersList.empty());
  for (const auto& locator : builtin.initialPeersList) {
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "127.0.0.1");
  }
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
}

TEST_F(LoadedProfiles, SensorStreamsAreBestEffortKeepLast) {
  fdds::DataWriterQos writer;
  fdds::DataReaderQos reader;
  ASSERT_EQ(writer_qos(topics::kJointState.writer_profile, writer), ReturnCode_t::RETCODE_OK);
  ASSERT_EQ(reader_qos(topics::kJointState.reader_profile, reader), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(writer.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(writer.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(reader.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(reader.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_GE(reader.resource_limits().max_instances, 64);
}

TEST_F(LoadedProfiles, CommandsAndSamplesAreReliable) {
  for (const TopicSpec& spec :
       std::initializer_list<TopicSpec>{topics::kCalibrationCommand, topics::kCalibrationSample,
                                        topics::kMarkerDetection, topics::kCalibrationStatus}) {
    fdds::DataWriterQos writer;
    fdds::DataReaderQos reader;
    ASSERT_EQ(writer_qos(spec.writer_profile, writer), ReturnCode_t::RETCODE_OK);
    ASSERT_EQ(reader_qos(spec.reader_profile, reader), ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(writer.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS) << spec.name;
    EXPECT_EQ(reader.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS) << spec.name;
    EXPECT_GE(reader.resource_limits().max_instances, 64) << spec.name;
  }
}

TEST_F(LoadedProfiles, OffsetsAreDurableKeepLastOnePerRobotForAWholeLeague) {
  fdds::DataWriterQos writer;
  fdds::DataReaderQos reader;
  ASSERT_EQ(writer_qos(topics::kCalibrationOffsets.writer_profile, writer), ReturnCode_t::RETCODE_OK);
  ASSERT_EQ(reader_qos(topics::kCalibrationOffsets.reader_profile, reader), ReturnCode_t::RETCODE_OK);
  for (const auto* q : {&writer.reliability(), &reader.reliability()}) {
    EXPECT_EQ(q->kind, fdds::RELIABLE_RELIABILITY_QOS);
  }
  EXPECT_EQ(writer.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(reader.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(writer.history().depth, 1);
  EXPECT_EQ(reader.history().depth, 1);
  EXPECT_GE(writer.resource_limits().max_instances, 64);
  EXPECT_GE(reader.resource_limits().max_instances, 64);
  EXPECT_GE(writer.resource_limits().max_samples, writer.resource_limits().max_instances);
}

TEST_F(LoadedProfiles, ImagesAreBestEffortWithDynamicPayloads) {
  fdds::DataWriterQos writer;
  ASSERT_EQ(writer_qos(topics::kCameraImage.writer_profile, writer), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(writer.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer.endpoint().history_memory_policy, eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
}

TEST(Topics, EveryTopicIsFoundByFullAndShortName) {
  for (const TopicSpec& spec : topics::kAll) {
    EXPECT_EQ(find_topic(spec.name), &spec);
    const auto short_name = spec.name.substr(spec.name.find('/') + 1);
    EXPECT_EQ(find_topic(short_name), &spec);
  }
  EXPECT_EQ(find_topic("naoloop/nothing"), nullptr);
}

}  // namespace
}  // namespace naoloop::dds
