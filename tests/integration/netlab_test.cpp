// The laboratory network: hosts in namespaces reach each other over the bridge, and only
// there; a partition, a link taken down and a loss rate act on real packets; nothing is left
// behind.
#include "swarm/netlab.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace swarm::netlab {
namespace {

// A port per exchange: datagrams an earlier one left queued (a neighbour not yet resolved while
// a link was down) must not count in a later one.
std::atomic<int> next_port{47100};

// Sends `count` datagrams from host `from` to `to_address` and counts those host `to`
// receives within the wait. Each side runs on a thread moved into its host.
int Deliver(const NetLab& lab,
            const std::string& from,
            const std::string& to,
            const std::string& to_address,
            int count) {
  const int port = next_port++;
  std::atomic<int> received{0};
  std::atomic<bool> bound{false};
  std::thread rx([&] {
    std::string error;
    if (!lab.Enter(to, &error)) return;
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    timeval tv{0, 200000};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
      close(fd);
      bound = true;
      return;
    }
    bound = true;
    char buf[64];
    int idle = 0;
    while (idle < 3) {
      if (recv(fd, buf, sizeof(buf), 0) > 0) {
        ++received;
        idle = 0;
      } else {
        ++idle;
      }
    }
    close(fd);
  });
  while (!bound) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::thread tx([&] {
    std::string error;
    if (!lab.Enter(from, &error)) return;
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    inet_pton(AF_INET, to_address.c_str(), &addr.sin_addr);
    for (int i = 0; i < count; ++i) {
      sendto(fd, "x", 1, 0, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    close(fd);
  });
  tx.join();
  rx.join();
  return received;
}

class NetLabTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!NetLab::Available(&why)) GTEST_SKIP() << "network namespaces not available: " << why;
    std::string error;
    lab_ = NetLab::Create({"a", "b", "c"}, &error);
    ASSERT_TRUE(lab_) << error;
  }
  const std::string& Addr(const std::string& h) { return lab_->host(h)->address; }
  std::unique_ptr<NetLab> lab_;
};

TEST_F(NetLabTest, HostsReachEachOtherAndPartitionsCut) {
  EXPECT_EQ(lab_->hosts().size(), 3u);
  EXPECT_EQ(Deliver(*lab_, "a", "b", Addr("b"), 50), 50);
  // Each host's loopback is its own: b gets nothing a sends to 127.0.0.1.
  EXPECT_EQ(Deliver(*lab_, "a", "b", "127.0.0.1", 5), 0);

  std::string error;
  ASSERT_TRUE(lab_->Partition({{"a"}, {"b"}}, &error)) << error;
  EXPECT_EQ(Deliver(*lab_, "a", "b", Addr("b"), 20), 0);
  EXPECT_EQ(Deliver(*lab_, "b", "a", Addr("a"), 20), 0);
  EXPECT_EQ(Deliver(*lab_, "a", "c", Addr("c"), 20), 20) << "c is in no group: it reaches all";
  EXPECT_EQ(Deliver(*lab_, "c", "b", Addr("b"), 20), 20);
  ASSERT_TRUE(lab_->Heal(&error)) << error;
  EXPECT_EQ(Deliver(*lab_, "a", "b", Addr("b"), 20), 20);
}

TEST_F(NetLabTest, LinkDownCutsAHostAndLinkUpRestoresIt) {
  std::string error;
  ASSERT_TRUE(lab_->SetLink("c", false, &error)) << error;
  EXPECT_EQ(Deliver(*lab_, "a", "c", Addr("c"), 20), 0);
  ASSERT_TRUE(lab_->SetLink("c", true, &error)) << error;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the veth carrier comes back
  EXPECT_EQ(Deliver(*lab_, "a", "c", Addr("c"), 20), 20);
}

TEST_F(NetLabTest, LossDropsAboutItsRate) {
  std::string error, applied;
  ASSERT_TRUE(lab_->Impair(0.5, 0.0, 0.0, &applied, &error)) << error;
  EXPECT_NE(applied.find("loss 0.500"), std::string::npos) << applied;
  const int got = Deliver(*lab_, "a", "b", Addr("b"), 400);
  EXPECT_GT(got, 140) << "at a 0.5 loss, 400 sent";
  EXPECT_LT(got, 260);
  ASSERT_TRUE(lab_->ClearImpairment(&error)) << error;
  EXPECT_EQ(Deliver(*lab_, "a", "b", Addr("b"), 50), 50);
}

TEST(NetLab, RemovesItsNamespaces) {
  std::string why;
  if (!NetLab::Available(&why)) GTEST_SKIP() << "network namespaces not available: " << why;
  std::string error;
  std::vector<std::string> names;
  {
    auto lab = NetLab::Create({"x", "y"}, &error);
    ASSERT_TRUE(lab) << error;
    for (const auto& h : lab->hosts()) names.push_back(h.ns);
    for (const auto& n : names) EXPECT_TRUE(std::filesystem::exists("/var/run/netns/" + n));
  }
  for (const auto& n : names) EXPECT_FALSE(std::filesystem::exists("/var/run/netns/" + n)) << n;
}

}  // namespace
}  // namespace swarm::netlab
