// The participant id that never reuses a killed process's shared-memory port (participant_id.h).
#include "platform/dds/participant_id.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "platform/dds/participant.h"

namespace fs = std::filesystem;
using naoloop::dds::shared_memory_port_path;
using naoloop::dds::unused_shared_memory_participant_id;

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
  EXPECT_EQ(unused_shared_memory_participant_id(5, 32, dir.path.string()), 0u);
  touch(shared_memory_port_path(5, 0, dir.path.string()));
  touch(shared_memory_port_path(5, 1, dir.path.string()));
  touch(shared_memory_port_path(5, 3, dir.path.string()));
  EXPECT_EQ(unused_shared_memory_participant_id(5, 32, dir.path.string()), 2u);
  // Another domain's ports do not count.
  EXPECT_EQ(unused_shared_memory_participant_id(6, 32, dir.path.string()), 0u);
}

TEST(ParticipantId, NoIdWhenEveryPolledIdHasAPort) {
  TempDir dir;
  for (std::uint32_t id = 0; id < 4; ++id) touch(shared_memory_port_path(7, id, dir.path.string()));
  EXPECT_FALSE(unused_shared_memory_participant_id(7, 4, dir.path.string()).has_value());
  EXPECT_EQ(unused_shared_memory_participant_id(7, 5, dir.path.string()), 4u);
}

// A participant of the loopback profile skips the port a killed process left behind: the
// port file of the lowest free id exists beforehand, so the participant takes the next id.
TEST(ParticipantId, AParticipantDoesNotReuseTheLeftPortOfAKilledProcess) {
  constexpr int kDomain = 147;
  const auto first = unused_shared_memory_participant_id(kDomain, 32);
  ASSERT_TRUE(first.has_value());
  const std::string left_port = shared_memory_port_path(kDomain, *first);
  touch(left_port);  // what SIGKILL leaves: the port file of a participant that is gone
  {
    naoloop::dds::Participant participant(naoloop::dds::DdsOptions(kDomain, "loopback"),
                                          "participant_id_test");
    EXPECT_TRUE(fs::exists(shared_memory_port_path(kDomain, *first + 1)))
        << "the participant should take id " << *first + 1 << ", the next one without a port";
  }
  EXPECT_FALSE(fs::exists(shared_memory_port_path(kDomain, *first + 1))) << "a clean exit removes its port";
  fs::remove(left_port);
}
