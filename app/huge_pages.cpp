#include "app/huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace dropgrid {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb=1";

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

void enable_huge_pages(int /*argc*/, char** argv) {
  if (std::getenv("DROPGRID_NO_HUGEPAGES") || sanitized() || !kernel_offers_thp()) return;
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;  // already set (or re-executed)
  const std::string value = current && *current ? std::string(current) + ":" + kTunable : std::string(kTunable);
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // execv failed (no /proc?): carry on with ordinary pages.
  unsetenv("GLIBC_TUNABLES");
  if (current) setenv("GLIBC_TUNABLES", current, 1);
}

}  // namespace dropgrid
