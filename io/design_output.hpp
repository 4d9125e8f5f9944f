// The result files of `dropgrid design`: design.csv (one row per stack) and report.html (the
// design, how it was proved, and the verification run's peaks against the target).
#pragma once

#include <optional>
#include <string>

#include "core/design/cushion_design.hpp"
#include "io/html_report.hpp"

namespace dropgrid {

/// Columns: pad (1-based), node (id), area, thickness, layers (empty without a layer thickness),
/// force (crush force of the stack), tributary_weight, stroke (crush available), stroke_used
/// (largest crush in the verification run), bottomed (0 or 1). Model units.
std::string design_csv(const CushionDesign& design, const Model& model);

/// The self-contained page; `plan` (the designed model's plan view) goes after the summary.
std::string design_report_html(const CushionDesign& design, const DesignTarget& target, const Model& model,
                               const std::string& model_file, const std::optional<ReportPlot>& plan);

}  // namespace dropgrid
