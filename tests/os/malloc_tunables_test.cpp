// What rowsim hands glibc at its second start: its malloc tunables after
// the caller's, unless the caller chose malloc tunables of its own; which
// commands start again (those that step, and the studies whose cases are
// forked copies of them); what an exec'd case starts with.

#include "sim/os/malloc_tunables.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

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

TEST(MallocTunables, OnlyTheCommandsThatStepOrRunCasesStartAgain) {
  const auto startsAgain = [](std::vector<const char*> argv) {
    return commandStartsAgain(static_cast<int>(argv.size()), argv.data());
  };
  EXPECT_TRUE(startsAgain({"rowsim"}));  // the built-in default run
  // A study's cases are forked copies of it: they inherit its tunables.
  for (const char* command : {"run", "bench", "sweep-case", "sweep", "validate", "tune"}) {
    EXPECT_TRUE(startsAgain({"rowsim", command, "x.yaml"})) << command;
  }
  // Short commands never win back a second start.
  for (const char* command : {"keys", "metrics", "--version", "--help", "model-check"}) {
    EXPECT_FALSE(startsAgain({"rowsim", command})) << command;
  }
}

std::vector<std::string> tunableEntries(const std::vector<std::string>& environment) {
  std::vector<std::string> found;
  for (const std::string& entry : environment) {
    if (entry.rfind("GLIBC_TUNABLES=", 0) == 0 ||
        entry.rfind("ROWSIM_CALLER_GLIBC_TUNABLES=", 0) == 0) {
      found.push_back(entry);
    }
  }
  return found;
}

TEST(MallocTunables, AStudysCaseStartsWithThemAndTheMarkToRestoreTheCallers) {
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::string saved = before != nullptr ? before : "";
  ::unsetenv("GLIBC_TUNABLES");
  const std::vector<std::string> unset = tunableEntries(environmentForRowsimChild());
  ::setenv("GLIBC_TUNABLES", "glibc.rtld.nns=4", 1);
  const std::vector<std::string> other = tunableEntries(environmentForRowsimChild());
  ::setenv("GLIBC_TUNABLES", "glibc.malloc.arena_max=2", 1);
  const std::vector<std::string> own = tunableEntries(environmentForRowsimChild());
  if (before != nullptr) {
    ::setenv("GLIBC_TUNABLES", saved.c_str(), 1);
  } else {
    ::unsetenv("GLIBC_TUNABLES");
  }
#ifdef ROWSIM_SANITIZED
  // The sanitizers' allocator is not glibc's: the environment as it is.
  EXPECT_TRUE(unset.empty());
#else
  EXPECT_EQ(unset, (std::vector<std::string>{"GLIBC_TUNABLES=" + std::string(kRowsimMallocTunables),
                                             "ROWSIM_CALLER_GLIBC_TUNABLES=unset"}));
  EXPECT_EQ(other, (std::vector<std::string>{
                       "GLIBC_TUNABLES=glibc.rtld.nns=4:" + std::string(kRowsimMallocTunables),
                       "ROWSIM_CALLER_GLIBC_TUNABLES=set:glibc.rtld.nns=4"}));
#endif
  // A caller's own malloc choice is left as it is.
  EXPECT_EQ(own, std::vector<std::string>{"GLIBC_TUNABLES=glibc.malloc.arena_max=2"});
}

}  // namespace
}  // namespace rowsim
