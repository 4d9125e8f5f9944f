#include "io/design_output.hpp"

#include <sstream>

#include "core/number_text.hpp"
#include "io/html_page.hpp"

namespace dropgrid {
namespace {

using html::escape;
using html::num;
using html::table;

struct UnitNames {
  const char *length, *force, *area;
};

UnitNames unit_names(const Model& m) { return m.units == UnitSystem::si ? UnitNames{"m", "N", "m²"} : UnitNames{"in", "lbf", "in²"}; }

std::string id(const Model& m, int node) { return std::to_string(m.nodes[static_cast<std::size_t>(node)].id); }

}  // namespace

std::string design_csv(const CushionDesign& d, const Model& m) {
  std::ostringstream c;
  c << "pad,node,area,thickness,layers,force,tributary_weight,stroke,stroke_used,bottomed\n";
  for (std::size_t j = 0; j < d.pads.size(); ++j) {
    const DesignedPad& p = d.pads[j];
    c << j + 1 << ',' << id(m, p.node) << ',' << exact_number(p.area) << ',' << exact_number(p.thickness) << ','
      << (p.layers > 0 ? std::to_string(p.layers) : "") << ',' << exact_number(p.force) << ',' << exact_number(p.tributary_weight) << ','
      << exact_number(p.stroke) << ',' << exact_number(p.stroke_used) << ',' << (p.bottomed ? 1 : 0) << '\n';
  }
  return c.str();
}

std::string design_report_html(const CushionDesign& d, const DesignTarget& t, const Model& m, const std::string& model_file,
                               const std::optional<ReportPlot>& plan) {
  const UnitNames u = unit_names(m);
  const std::string title = "Cushion design of " + (m.name.empty() ? model_file : m.name);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
    << " - dropgrid</title>\n<style>" << html::kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>" << escape(title) << "</h1>\n<p class=\"note\">dropgrid design of " << escape(model_file) << "</p>\n";

  const CushionMaterial& hc = m.cushion_materials[static_cast<std::size_t>(t.material)];
  const DesignRun& last = d.runs.back();
  double total = 0;
  for (const DesignedPad& p : d.pads) total += p.force;
  h << table({}, {{"target", "peak deceleration of the main masses at most " + num(t.g) + " g and at least " + num((1 - t.band) * t.g) + " g"},
                  {"honeycomb", escape(hc.name) + ": crush stress " + num(*hc.stress) + ", densification strain " +
                                    num(*hc.densification_strain) + (hc.layer ? ", layers of " + num(*hc.layer) + " " + u.length : "")},
                  {"drop", "impact at " + num(impact_speed(m)) + " " + u.length + "/s"},
                  {"weight", num(d.distribution.weight) + " " + u.force + ", centre of mass at (" + num(d.distribution.cg_x) + ", " +
                                 num(d.distribution.cg_y) + ")"},
                  {"distribution", std::string(distribution_rule_name(d.distribution.rule)) +
                                       (d.distribution.exact ? " (a stack under every loaded node: each carries its own node's weight)"
                                        : d.distribution.rule == DistributionRule::tributary
                                            ? " (each node's weight to its nearest stacks along the members, balanced about the centre of mass)"
                                            : " (the balanced forces that bend the structure least: its reactions on rigid supports)")},
                  {"stacks", std::to_string(d.pads.size()) + ", crush force " + num(total) + " " + u.force + " in all: a mean deceleration of " +
                                 num(last.mean_g) + " g"},
                  {"verification", std::to_string(d.runs.size()) + " run(s); the last: peak " + num(last.peak_g) + " g at node " +
                                       id(m, last.peak_node) + (last.min_margin ? ", smallest margin " + num(*last.min_margin, 3) : "")}});
  if (d.met) {
    h << "<p class=\"ok\">The design meets its target: the main masses peak within the band, no stack bottoms"
      << (last.min_margin ? ", and every member keeps a positive margin of safety" : "") << ".</p>\n";
  } else {
    h << "<div class=\"warn\"><p>The design does not meet its target:</p><ul>\n";
    for (const std::string& w : d.unmet) h << "<li>" << escape(w) << "</li>\n";
    h << "</ul></div>\n";
  }
  if (plan) h << "<figure>\n" << html::strip_prolog(plan->svg) << "\n<figcaption>" << escape(plan->caption) << "</figcaption>\n</figure>\n";

  std::vector<std::vector<std::string>> rows;
  for (std::size_t j = 0; j < d.pads.size(); ++j) {
    const DesignedPad& p = d.pads[j];
    rows.push_back({std::to_string(j + 1), id(m, p.node), num(p.tributary_weight), num(p.force), num(p.area), num(p.thickness),
                    p.layers > 0 ? std::to_string(p.layers) : "-", num(p.stroke), num(p.stroke_used),
                    p.stroke > 0 ? num(100 * p.stroke_used / p.stroke, 3) + "&nbsp;%" : "-", p.bottomed ? "yes" : "no"});
  }
  h << "<h2>The stacks</h2>\n"
    << table({"pad", "node", std::string("weight carried (") + u.force + ")", std::string("force (") + u.force + ")",
              std::string("area (") + u.area + ")", std::string("thickness (") + u.length + ")", "layers",
              std::string("stroke (") + u.length + ")", std::string("used (") + u.length + ")", "of stroke", "bottomed"},
             rows, "Force = crush stress x area. Stroke = thickness x densification strain; used: the largest crush in the last run.");

  rows.clear();
  for (std::size_t k = 0; k < d.runs.size(); ++k) {
    const DesignRun& r = d.runs[k];
    rows.push_back({std::to_string(k + 1), num(r.scale, 5), num(r.mean_g), num(r.peak_g), id(m, r.peak_node), std::to_string(r.bottomed),
                    r.min_margin ? num(*r.min_margin, 3) : "-", std::to_string(r.steps), num(r.wall_time_s, 3)});
  }
  h << "<h2>How it was proved</h2>\n"
    << table({"run", "area scale", "mean g", "peak g", "at node", "bottomed", "min margin", "steps", "time (s)"}, rows,
             "Each run is the drop with the stacks of that step. The areas are scaled by one factor (the forces stay balanced about "
             "the centre of mass) until the largest peak lies in the band. Before each run every stack is sized to use 90 % of its "
             "stroke at the crush the rigid body needs at that mean deceleration, times what the stack crushed beyond that in the "
             "run before; up to 95 % is accepted.");

  rows.clear();
  for (std::size_t i = 0; i < d.verification.nodes.size(); ++i) {
    const NodePeaks& n = d.verification.nodes[i];
    rows.push_back({std::to_string(n.node_id), num(n.peak_accel_g), num(n.peak_accel_g / t.g, 3), num(n.min_w)});
  }
  h << "<h2>Peaks of the main masses against G</h2>\n"
    << table({"node", "peak g", "of G", std::string("lowest w (") + u.length + ")"}, rows,
             "Main masses: the nodes that carry at least 10 % of the heaviest node's weight. Raw peaks of the continuous solution.");
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace dropgrid
