// Tests the bus isolation and LCM's udpm transport inside it: this test runs through
// tools/netns-run, so it sees only loopback; a message published on udpm comes back.

#include <gtest/gtest.h>
#include <net/if.h>

#include <set>
#include <string>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/teleop_cmd_t.hpp"

namespace {

std::set<std::string> NetworkInterfaces() {
  std::set<std::string> names;
  // Asked of the kernel for this process's network namespace (/sys/class/net would show
  // the namespace that mounted /sys).
  if (struct if_nameindex* list = if_nameindex()) {
    for (struct if_nameindex* i = list; i->if_index != 0; ++i) names.insert(i->if_name);
    if_freenameindex(list);
  }
  return names;
}

TEST(UdpmLoopbackTest, RunsInAPrivateNamespaceWithOnlyLoopback) {
  EXPECT_EQ(NetworkInterfaces(), std::set<std::string>{"lo"});
}

TEST(UdpmLoopbackTest, PublishedMessageIsReceived) {
  std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm("udpm://239.255.76.67:7667?ttl=0"));
  int received = 0;
  hexapod::teleop_cmd_t got{};
  struct Handler {
    int* count;
    hexapod::teleop_cmd_t* got;
    void On(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      if (hexapod::bus::SafeDecode(rbuf, got) == hexapod::bus::DecodeStatus::kOk) ++*count;
    }
  } handler{&received, &got};
  lcm->subscribe(hexapod::channels::kTeleop, &Handler::On, &handler);

  hexapod::teleop_cmd_t msg{};
  msg.seq = 42;
  msg.sender = "udpm-test";
  msg.walk_m[0] = 0.03;
  for (int attempt = 0; attempt < 50 && received == 0; ++attempt) {
    lcm->publish(hexapod::channels::kTeleop, &msg);
    hexapod::bus::HandleFor(*lcm, 100);
  }
  ASSERT_GT(received, 0);
  EXPECT_EQ(got.seq, 42);
  EXPECT_EQ(got.sender, "udpm-test");
  EXPECT_EQ(got.walk_m[0], 0.03);
}

TEST(UdpmLoopbackTest, GarbageOnAChannelDecodesAsMalformed) {
  std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm(""));
  int malformed = 0;
  struct Handler {
    int* malformed;
    void On(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      hexapod::teleop_cmd_t m;
      if (hexapod::bus::SafeDecode(rbuf, &m) != hexapod::bus::DecodeStatus::kOk) ++*malformed;
    }
  } handler{&malformed};
  lcm->subscribe(hexapod::channels::kTeleop, &Handler::On, &handler);
  const char garbage[] = "not an lcm message";
  for (int attempt = 0; attempt < 50 && malformed == 0; ++attempt) {
    lcm->publish(hexapod::channels::kTeleop, garbage, sizeof garbage);
    hexapod::bus::HandleFor(*lcm, 100);
  }
  EXPECT_GT(malformed, 0);
}

}  // namespace
