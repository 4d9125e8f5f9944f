// Where a result came from, written with it (summary.json's "dropgrid" block, the report): the
// program's version, when the run started, the model file and the SHA-256 of its bytes (the same
// as `sha256sum FILE`), and the --set changes made to it on the command line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dropgrid {

/// dropgrid's version, "MAJOR.MINOR.PATCH" (CMake's project version).
const char* dropgrid_version();

struct RunMetadata {
  std::string version = dropgrid_version();
  std::string started;       // UTC, ISO 8601: "2026-12-21T18:40:05Z"
  std::string model_file;    // as given; empty for a model built in memory
  std::string model_sha256;  // of the file's bytes; empty with no file
  std::vector<std::string> settings;  // "KEY=VALUE" of --set, in order
  /// Wall time of the run's phases before the integration, in order ("read", "set_up"); the
  /// integration's own is stats.wall_time_s.
  std::vector<std::pair<std::string, double>> seconds;
};

/// The current time as RunMetadata::started writes it.
std::string utc_now_iso8601();

struct LoadedModel;
/// The metadata of a run of `loaded` starting now: its file (none for a name in angle brackets,
/// "<model>", a model made in memory) and checksum.
RunMetadata run_metadata(const LoadedModel& loaded);

}  // namespace dropgrid
