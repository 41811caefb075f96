// What rowsim hands glibc at its second start: its malloc tunables after
// the caller's, unless the caller chose malloc tunables of its own.

#include "sim/core/malloc_tunables.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rowsim {
namespace {

TEST(MallocTunables, AreRowsimsAloneWhenTheCallerSetNone) {
  EXPECT_EQ(tunablesToStartWith(nullptr), std::string(kRowsimMallocTunables));
  EXPECT_EQ(tunablesToStartWith(""), std::string(kRowsimMallocTunables));
}

TEST(MallocTunables, FollowTheCallersOtherTunables) {
  EXPECT_EQ(tunablesToStartWith("glibc.rtld.nns=4"),
            "glibc.rtld.nns=4:" + std::string(kRowsimMallocTunables));
}

TEST(MallocTunables, LeaveTheCallersOwnMallocChoiceAlone) {
  EXPECT_EQ(tunablesToStartWith("glibc.malloc.arena_max=4"), std::nullopt);
  EXPECT_EQ(tunablesToStartWith("glibc.rtld.nns=4:glibc.malloc.hugetlb=0"), std::nullopt);
}

}  // namespace
}  // namespace rowsim
