#include "app/process_start.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

namespace dropgrid {
namespace {

constexpr const char* kHugePages = "glibc.malloc.hugetlb=1";
constexpr const char* kSpinCount = "1000";

bool kernel_offers_thp() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(f, line)) return false;
  return line.find("[never]") == std::string::npos;
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  return false;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> process_environment(const std::function<const char*(const char*)>& get,
                                                                     bool thp, bool sanitized_build) {
  std::vector<std::pair<std::string, std::string>> set;
  const char* tunables = get("GLIBC_TUNABLES");
  if (!get("DROPGRID_NO_HUGEPAGES") && !sanitized_build && thp && !(tunables && std::strstr(tunables, "glibc.malloc.hugetlb")))
    set.emplace_back("GLIBC_TUNABLES", tunables && *tunables ? std::string(tunables) + ":" + kHugePages : std::string(kHugePages));
  if (!get("OMP_WAIT_POLICY") && !get("GOMP_SPINCOUNT")) set.emplace_back("GOMP_SPINCOUNT", kSpinCount);
  return set;
}

bool small_input(int argc, char** argv) {
  bool file = false;
  for (int i = 1; i < argc; ++i) {
    struct stat st {};
    if (stat(argv[i], &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (st.st_size >= kSmallInputBytes) return false;
    file = true;
  }
  return file;
}

void prepare_process(int argc, char** argv, bool unless_small_input) {
  if (unless_small_input && small_input(argc, argv)) return;
  const auto changes = process_environment([](const char* name) { return std::getenv(name); }, kernel_offers_thp(), sanitized());
  if (changes.empty()) return;  // as wanted already (or re-executed)
  std::vector<std::pair<std::string, std::string>> before;
  for (const auto& [name, value] : changes) {
    const char* old = std::getenv(name.c_str());
    before.emplace_back(name, old ? old : "");
    if (setenv(name.c_str(), value.c_str(), 1) != 0) return;
  }
  execv("/proc/self/exe", argv);
  // execv failed (no /proc?): carry on as started.
  for (const auto& [name, value] : before) {
    if (value.empty()) unsetenv(name.c_str());
    else setenv(name.c_str(), value.c_str(), 1);
  }
}

}  // namespace dropgrid
