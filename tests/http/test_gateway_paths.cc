// The gateway's URL scheme for the rig displays (crewsim/http/gateway_paths.h).
#include "crewsim/http/gateway_paths.h"

#include <gtest/gtest.h>

namespace crewsim::http {
namespace {

TEST(GatewayPaths, RigPagesDataAndStreams) {
  const auto page = ParseRigPath("/rig/club-4x/3");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->crew, "club-4x");
  EXPECT_EQ(page->seat, 3);
  EXPECT_EQ(page->suffix, "");
  const auto data = ParseRigPath("/rig/a/12.json");
  ASSERT_TRUE(data);
  EXPECT_EQ(data->seat, 12);
  EXPECT_EQ(data->suffix, ".json");
  const auto events = ParseRigPath("/rig/a/8/events");
  ASSERT_TRUE(events);
  EXPECT_EQ(events->seat, 8);
  EXPECT_EQ(events->suffix, "/events");
}

TEST(GatewayPaths, AnythingElseIsNotARigPath) {
  for (const char* p : {"/", "/rig", "/rig/", "/rig//3", "/rig/a", "/rig/a/", "/rig/a/x", "/rig/a/123",
                        "/rig/a/3.js", "/rig/a/3/events/", "/rig/a/99999999999999999999", "/rigs/a/3", "rig/a/3"}) {
    EXPECT_FALSE(ParseRigPath(p)) << p;
  }
}

}  // namespace
}  // namespace crewsim::http
