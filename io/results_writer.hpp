// Result files of a drop run (model-format.md, "Result files"):
//   history.csv  one row per output time, streamed to a temporary name and renamed at the end
//   events.csv   t,node,from,to for every pad state change
//   summary.json peaks, pads, members, energy balance, statistics, complete/failure
// Every file appears under its final name only once it is completely written.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "core/drop/drop_simulation.hpp"

namespace dropgrid {

class HistoryWriter {
 public:
  HistoryWriter(const std::string& dir, const std::vector<std::string>& columns);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  void row(double t, const std::vector<double>& values);
  /// Flushes and renames to history.csv.
  void finish();

 private:
  std::string temp_, final_;
  std::FILE* file_ = nullptr;
};

void write_events_csv(const std::string& dir, const std::vector<PadEvent>& events);
std::string summary_json(const StructuralSystem& system, const DropResult& result);
void write_summary_json(const std::string& dir, const StructuralSystem& system, const DropResult& result);

}  // namespace dropgrid
