#include "io/text_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/input_error.hpp"
#include "io/printable.hpp"

namespace dropgrid {
namespace {

std::string limit_text(std::size_t bytes) {
  if (bytes % (std::size_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const std::string name = printable(path);
  auto fail = [&](const std::string& message) -> std::string { throw InputError(name + ": " + message, path, 0, 0, "", message); };
  struct stat info{};
  if (::stat(path.c_str(), &info) != 0) fail("cannot open the " + what + ": " + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) fail("is a folder, not a " + what);
  if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) fail("is a device, not a " + what);
  if (S_ISSOCK(info.st_mode)) fail("is a socket, not a " + what);
  if (S_ISREG(info.st_mode) && static_cast<unsigned long long>(info.st_size) > max_bytes)
    fail("the " + what + " is " + std::to_string(info.st_size) + " bytes, above the limit of " + limit_text(max_bytes));

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) fail("cannot open the " + what + ": " + std::strerror(errno));
  std::string text;
  if (S_ISREG(info.st_mode)) text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {  // a pipe has no size: read it in pieces, up to the limit
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    if (got > 0) {
      if (text.size() + got > max_bytes) fail("the " + what + " is above the limit of " + limit_text(max_bytes));
      text.append(buffer, got);
    }
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get())) fail("cannot read the " + what + ": " + std::strerror(errno));
  return text;
}

}  // namespace dropgrid
