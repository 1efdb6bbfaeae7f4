// LoLA's socket framing: maps back to back on a Unix stream socket, however the bytes are split.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "lola_test_frames.h"
#include "robot_io/lola/frame_stream.h"

namespace naoloop::lola {
namespace {

using namespace std::chrono_literals;

TEST(LolaFrameStream, ReadsWholeFramesHoweverTheBytesAreSplitAndTimesOutOtherwise) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("lola-test-" + std::to_string(::getpid()) + ".sock"))
          .string();
  LolaListener listener(path);
  auto client = connect_lola(path);
  auto server = listener.accept(1000ms);
  ASSERT_TRUE(server);
  const auto frame = test::robot_sensor_frame().bytes();
  Bytes two = frame;
  two.insert(two.end(), frame.begin(), frame.end());
  // One and a half frames, then the rest.
  server->write(Bytes(two.begin(), two.begin() + static_cast<std::ptrdiff_t>(frame.size() * 3 / 2)));
  auto first = client->read(500ms);
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, frame);
  EXPECT_FALSE(client->read(20ms));  // half a frame: not yet
  server->write(Bytes(two.begin() + static_cast<std::ptrdiff_t>(frame.size() * 3 / 2), two.end()));
  auto second = client->read(500ms);
  ASSERT_TRUE(second);
  EXPECT_EQ(*second, frame);
  EXPECT_EQ(split_frames(two).size(), 2u);
  server.reset();
  EXPECT_THROW(client->read(500ms), std::runtime_error);  // the robot side closed
}

TEST(LolaFrameStream, ConnectingWhereNothingListensNamesThePath) {
  try {
    connect_lola("/nonexistent/robocup");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robocup"), std::string::npos);
  }
}

}  // namespace
}  // namespace naoloop::lola
