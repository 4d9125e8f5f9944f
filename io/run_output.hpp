// RunOutput: a run's result folder, written as one set.
//
//   1. At the start the results of an earlier run in the folder are removed, summary.json first
//      (the mark of a complete run), then history.csv, events.csv and vtk/. From then on the
//      folder never shows an older run's results beside newer ones.
//   2. The run writes into a staging folder inside it, `.dropgrid-run-PID/`.
//   3. commit() moves the staged files into the folder, summary.json last, and removes the
//      staging folder. summary.json is therefore present only beside its own run's files.
//
// A run killed in between leaves its staging folder, which the next run into the same folder
// removes (its process is gone). A run that fails without commit (an output error) removes it
// at once: the folder is then empty of results, never half of them.
#pragma once

#include <cstdint>
#include <string>

namespace dropgrid {

class RunOutput {
 public:
  /// Creates `dir` (and parents), removes dead runs' staging folders and the earlier results,
  /// creates the staging folder. Throws OutputError naming the folder when it cannot.
  explicit RunOutput(std::string dir);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::string& dir() const { return dir_; }
  /// Where the run's writers write (history, events, summary, vtk/).
  const std::string& staging() const { return staging_; }

  /// Throws OutputError when `bytes` are more than the free space of the folder's disk.
  void check_space(std::uintmax_t bytes, const std::string& what) const;

  /// `message` with the staging folder's path replaced by dir()'s: the names of the files as
  /// the run's results will have them.
  std::string shown(std::string message) const;

  /// Moves the staged results into dir(), summary.json last.
  void commit();

  /// The result files a run writes, summary.json last.
  static constexpr const char* kResults[] = {"history.csv", "energy.csv", "members.csv", "deformed.csv", "events.csv", "vtk", "summary.json"};

 private:
  std::string dir_, staging_;
  bool committed_ = false;
};

}  // namespace dropgrid
