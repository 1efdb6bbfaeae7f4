// The participant id that never reuses a killed process's shared-memory port (participant_id.h).
#include "platform/dds/participant_id.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "platform/dds/participant.h"

namespace fs = std::filesystem;
using naoloop::dds::shared_memory_port_path;
using naoloop::dds::unused_shared_memory_participant_ids;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("naoloop-participant-id-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void touch(const std::string& file) { std::ofstream(file) << "port"; }

}  // namespace

TEST(ParticipantId, ThePortFileIsFastDdsUserUnicastPortOfTheId) {
  // 7400 + 250 x 141 + 11 + 2 x 0: what a participant of domain 141 with id 0 creates in /dev/shm.
  EXPECT_EQ(shared_memory_port_path(141, 0), "/dev/shm/fastrtps_port42661");
  EXPECT_EQ(shared_memory_port_path(0, 3, "/x"), "/x/fastrtps_port7417");
}

TEST(ParticipantId, TheLowestIdWithoutAPortIsTaken) {
  TempDir dir;
  EXPECT_EQ(unused_shared_memory_participant_ids(5, 4, dir.path.string()),
            (std::vector<std::uint32_t>{0, 1, 2, 3}));
  touch(shared_memory_port_path(5, 0, dir.path.string()));
  touch(shared_memory_port_path(5, 1, dir.path.string()));
  touch(shared_memory_port_path(5, 3, dir.path.string()));
  EXPECT_EQ(unused_shared_memory_participant_ids(5, 6, dir.path.string()),
            (std::vector<std::uint32_t>{2, 4, 5}));
  // Another domain's ports do not count.
  EXPECT_EQ(unused_shared_memory_participant_ids(6, 2, dir.path.string()),
            (std::vector<std::uint32_t>{0, 1}));
}

TEST(ParticipantId, NoIdWhenEveryPolledIdHasAPort) {
  TempDir dir;
  for (std::uint32_t id = 0; id < 4; ++id) touch(shared_memory_port_path(7, id, dir.path.string()));
  EXPECT_TRUE(unused_shared_memory_participant_ids(7, 4, dir.path.string()).empty());
  EXPECT_EQ(unused_shared_memory_participant_ids(7, 5, dir.path.string()), (std::vector<std::uint32_t>{4}));
}

// A participant of the loopback profile skips the port a killed process left behind: the
// port file of the lowest free id exists beforehand, so the participant takes the next id.
TEST(ParticipantId, AParticipantDoesNotReuseTheLeftPortOfAKilledProcess) {
  constexpr int kDomain = 147;
  const auto free_ids = unused_shared_memory_participant_ids(kDomain, 32);
  ASSERT_FALSE(free_ids.empty());
  const std::uint32_t first = free_ids[0];
  const std::string left_port = shared_memory_port_path(kDomain, first);
  touch(left_port);  // what SIGKILL leaves: the port file of a participant that is gone
  {
    naoloop::dds::Participant participant(naoloop::dds::DdsOptions(kDomain, "loopback"),
                                          "participant_id_test");
    EXPECT_TRUE(fs::exists(shared_memory_port_path(kDomain, first + 1)))
        << "the participant should take id " << first + 1 << ", the next one without a port";
  }
  EXPECT_FALSE(fs::exists(shared_memory_port_path(kDomain, first + 1))) << "a clean exit removes its port";
  fs::remove(left_port);
}

// Fast DDS's participant ids are process-wide: a process that holds id 0 on one domain cannot take
// it on another. Its first participant there takes the next id without a port, not Fast DDS's
// choice (which would be the left port of a killed process here).
TEST(ParticipantId, AnIdTheProcessHoldsOnAnotherDomainIsPassedOver) {
  constexpr int kFirstDomain = 148;
  constexpr int kSecondDomain = 149;
  const auto on_first = unused_shared_memory_participant_ids(kFirstDomain, 32);
  const auto on_second = unused_shared_memory_participant_ids(kSecondDomain, 32);
  ASSERT_GE(on_first.size(), 1u);
  ASSERT_GE(on_second.size(), 3u);
  naoloop::dds::Participant first(naoloop::dds::DdsOptions(kFirstDomain, "loopback"), "participant_id_test");
  ASSERT_TRUE(fs::exists(shared_memory_port_path(kFirstDomain, on_first[0])));
  // The second domain's lowest free id is the one the process now holds; the next one has a left port.
  if (on_second[0] != on_first[0])
    GTEST_SKIP() << "ports left on domain " << kSecondDomain << " by other runs";
  const std::string left_port = shared_memory_port_path(kSecondDomain, on_first[0] + 1);
  const bool made_left_port = !fs::exists(left_port);
  if (made_left_port) touch(left_port);
  {
    naoloop::dds::Participant second(naoloop::dds::DdsOptions(kSecondDomain, "loopback"),
                                     "participant_id_test");
    EXPECT_TRUE(fs::exists(shared_memory_port_path(kSecondDomain, on_first[0] + 2)))
        << "the participant should take id " << on_first[0] + 2;
    EXPECT_FALSE(fs::exists(shared_memory_port_path(kSecondDomain, on_first[0])))
        << "id " << on_first[0] << " is the process's on domain " << kFirstDomain;
  }
  if (made_left_port) fs::remove(left_port);
}
