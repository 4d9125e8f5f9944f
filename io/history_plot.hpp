// Charts of the histories of one or several runs (`dropgrid plot`, `dropgrid report`): one
// quantity against time in ms, one line per node (or pad) and run.
#pragma once

#include <string>
#include <vector>

#include "io/gnuplot_chart.hpp"
#include "io/run_folder.hpp"

namespace dropgrid {

enum class PlotQuantity { w, v, a, force, crush };

/// "w", "v", "a", "force" or "crush"; throws InputError naming the word otherwise.
PlotQuantity parse_plot_quantity(const std::string& name);
const char* plot_quantity_name(PlotQuantity q);

/// At most this many lines when no nodes are given.
inline constexpr std::size_t kDefaultPlotLines = 10;

/// The chart of `q` for `nodes` (node ids; empty: the run's output nodes or pads, at most
/// kDefaultPlotLines) of every run. Throws InputError naming the run folder when a node has no
/// column there, or when the runs use different unit systems.
Chart history_chart(const std::vector<RunFolder>& runs, PlotQuantity q, const std::vector<int>& nodes);

}  // namespace dropgrid
