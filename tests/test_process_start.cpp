// The environment the program sets for itself before it starts (app/process_start): what it
// adds, and that it never overrides what the user chose.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "app/process_start.hpp"

namespace {

using dropgrid::process_environment;
using dropgrid::small_input;
using Env = std::map<std::string, std::string>;

Env changes(const Env& env, bool thp = true, bool sanitized = false) {
  const auto get = [&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  Env out;
  for (const auto& [name, value] : process_environment(get, thp, sanitized)) out[name] = value;
  return out;
}

// libgomp spins 300,000 turns by default before a waiting thread sleeps; on a busy 2-core machine
// that made a drop 4x slower than one thread (README, "Threads on a busy machine").
TEST(ProcessStart, OpenMPThreadsWaitBrieflyUnlessTheUserChose) {
  EXPECT_EQ(changes({}).at("GOMP_SPINCOUNT"), "1000");
  EXPECT_EQ(changes({{"OMP_WAIT_POLICY", "active"}}).count("GOMP_SPINCOUNT"), 0u);
  EXPECT_EQ(changes({{"GOMP_SPINCOUNT", "infinite"}}).count("GOMP_SPINCOUNT"), 0u);
  EXPECT_EQ(changes({}, false, true).at("GOMP_SPINCOUNT"), "1000") << "also without huge pages";
}

TEST(ProcessStart, HugePagesWhereTheKernelOffersThemAndNoSanitizer) {
  EXPECT_EQ(changes({}).at("GLIBC_TUNABLES"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(changes({{"GLIBC_TUNABLES", "glibc.malloc.arena_max=2"}}).at("GLIBC_TUNABLES"),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1")
      << "the user's tunables are kept";
  EXPECT_EQ(changes({}, false).count("GLIBC_TUNABLES"), 0u);
  EXPECT_EQ(changes({}, true, true).count("GLIBC_TUNABLES"), 0u);
  EXPECT_EQ(changes({{"DROPGRID_NO_HUGEPAGES", "1"}}).count("GLIBC_TUNABLES"), 0u);
}

// After the re-execution everything is set: no second one (an endless exec loop otherwise).
TEST(ProcessStart, NothingToChangeOnceSet) {
  Env env;
  for (const auto& [name, value] : changes({})) env[name] = value;
  EXPECT_TRUE(changes(env).empty());
}

// A run of a small model starts once; a large one, or a command without a file (generate,
// plot of a folder), is re-executed with the settings above.
TEST(ProcessStart, OnlyCommandLinesOfSmallFilesStartOnce) {
  const std::string dir = ::testing::TempDir();
  const std::string small = dir + "/dropgrid_small.yaml", large = dir + "/dropgrid_large.yaml";
  std::FILE* f = std::fopen(small.c_str(), "w");
  std::fputs("units: ips\n", f);
  std::fclose(f);
  f = std::fopen(large.c_str(), "w");
  const std::string line(1023, '#');
  for (long k = 0; k < dropgrid::kSmallInputBytes / 1024; ++k) std::fprintf(f, "%s\n", line.c_str());
  std::fclose(f);
  auto check = [](std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return small_input(static_cast<int>(argv.size()), argv.data());
  };
  EXPECT_TRUE(check({"dropgrid", "run", small, "--out", dir + "/out"}));
  EXPECT_FALSE(check({"dropgrid", "run", large, "--out", dir + "/out"}));  // exactly 64 KiB
  EXPECT_FALSE(check({"dropgrid", "generate", "grid", "--nx", "577"}));
  EXPECT_FALSE(check({"dropgrid", "plot", dir}));
  std::remove(small.c_str());
  std::remove(large.c_str());
}

}  // namespace
