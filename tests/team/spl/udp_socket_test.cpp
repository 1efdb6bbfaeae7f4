// Real datagrams on 127.0.0.1: send, receive with the sender's address, over-size reported.
#include "team/spl/udp_socket.h"

#include <gtest/gtest.h>

#include "platform/util/input_error.h"
#include "team/spl/endpoint.h"

namespace naoloop::spl {
namespace {

using namespace std::chrono_literals;

TEST(UdpSocket, DatagramsCrossLoopbackWithTheSendersAddress) {
  UdpSocket receiver(Endpoint{"127.0.0.1", 0});
  UdpSocket sender(Endpoint{"127.0.0.1", 0});
  const std::vector<std::uint8_t> payload = {1, 2, 3, 250};
  ASSERT_TRUE(sender.send_to(receiver.local(), payload));
  const auto d = receiver.receive(2000ms);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->bytes, payload);
  EXPECT_FALSE(d->truncated);
  EXPECT_EQ(d->sender, sender.local());
  EXPECT_FALSE(receiver.receive(50ms).has_value());
}

TEST(UdpSocket, OverSizeDatagramsAreMarkedTruncated) {
  UdpSocket receiver(Endpoint{"127.0.0.1", 0});
  UdpSocket sender(Endpoint{"127.0.0.1", 0});
  ASSERT_TRUE(sender.send_to(receiver.local(), std::vector<std::uint8_t>(UdpSocket::kMaxDatagram + 10, 7)));
  const auto d = receiver.receive(2000ms);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->truncated);
}

TEST(Endpoint, ParsesAddressAndPortAndRefusesNonsenseNamingTheFlag) {
  const auto e = parse_endpoint("127.0.0.1:10012", "--team-dest");
  EXPECT_EQ(e.address, "127.0.0.1");
  EXPECT_EQ(e.port, 10012);
  for (const char* bad : {"127.0.0.1", "localhost:10", "127.0.0.1:0", "127.0.0.1:70000", "1.2.3.4:x"}) {
    try {
      parse_endpoint(bad, "--team-dest");
      ADD_FAILURE() << bad;
    } catch (const util::InputError& error) {
      EXPECT_EQ(error.source(), "--team-dest") << bad;
    }
  }
}

}  // namespace
}  // namespace naoloop::spl
