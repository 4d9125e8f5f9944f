#include "io/run_output.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "io/output_error.hpp"
#include "io/printable.hpp"

namespace dropgrid {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kStagingPrefix = ".dropgrid-run-";

// Whether the staging folder `name` belongs to a process that is gone.
bool abandoned(const std::string& name) {
  if (name.rfind(kStagingPrefix, 0) != 0) return false;
  const std::string digits = name.substr(kStagingPrefix.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  const long pid = std::strtol(digits.c_str(), nullptr, 10);
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

RunOutput::RunOutput(std::string dir) : dir_(std::move(dir)) {
  const std::string shown = printable(dir_);
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw OutputError(shown + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
  for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec))
    if (e.is_directory() && abandoned(e.path().filename().string())) fs::remove_all(e.path(), ec);
  // The earlier run's results, its completeness mark first.
  for (const char* name : {"summary.json", "history.csv", "energy.csv", "members.csv", "deformed.csv", "events.csv", "vtk"}) {
    fs::remove_all(fs::path(dir_) / name, ec);
    if (ec) throw OutputError(shown + "/" + name + ": cannot remove the earlier run's result: " + ec.message());
  }
  staging_ = (fs::path(dir_) / (std::string(kStagingPrefix) + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw OutputError(printable(staging_) + ": cannot create the staging folder: " + ec.message());
}

RunOutput::~RunOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunOutput::check_space(std::uintmax_t bytes, const std::string& what) const {
  std::error_code ec;
  const fs::space_info space = fs::space(dir_, ec);
  if (ec || bytes <= space.available) return;
  char message[256];
  std::snprintf(message, sizeof message, ": %s needs about %.3g MB, the disk has %.3g MB free", what.c_str(), bytes / 1e6,
                static_cast<double>(space.available) / 1e6);
  throw OutputError(printable(dir_) + message);
}

std::string RunOutput::shown(std::string message) const {
  for (std::size_t at = message.find(staging_); at != std::string::npos; at = message.find(staging_, at + dir_.size()))
    message.replace(at, staging_.size(), dir_);
  return message;
}

void RunOutput::commit() {
  std::error_code ec;
  for (const char* name : kResults) {
    const fs::path from = fs::path(staging_) / name;
    if (!fs::exists(from)) continue;
    fs::rename(from, fs::path(dir_) / name, ec);
    if (ec) throw OutputError(printable(dir_) + "/" + name + ": cannot move the result into place: " + ec.message());
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
}

}  // namespace dropgrid
