#include "io/html_report.hpp"

#include "io/html_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"

namespace dropgrid {
namespace fs = std::filesystem;
namespace {

using html::escape;
using html::kStyle;
using html::num;
using html::strip_prolog;
using html::table;

}  // namespace

std::vector<std::string> report_warnings(const RunFolder& run, const ReportOptions& o) {
  std::vector<std::string> w;
  const DropResult& r = run.result;
  if (!r.complete) w.push_back("The run did not complete: " + r.failure + ".");
  for (const PadSummary& p : r.pads)
    if (p.bottomed) w.push_back("The pad on node " + std::to_string(p.node_id) + " bottomed (crushed to its densification strain).");
  if (run.has_ledger)
    for (const PadSummary& p : r.pads)
      if (p.dissipated < -o.energy_warning * std::max(r.energy.initial, std::abs(r.energy.external_work)))
        w.push_back("The pad on node " + std::to_string(p.node_id) + " gave out " + num(-p.dissipated, 3) +
                    " more energy than it stored: its law put energy into the structure.");
  if (r.energy.balance_error > o.energy_warning)
    w.push_back("The energy balance error is " + num(r.energy.balance_error, 3) + ", above " + num(o.energy_warning, 3) +
                ": tighten analysis.rtol.");
  if (o.limit_g > 0)
    for (const NodePeaks& n : r.nodes)
      if (n.peak_accel_g > o.limit_g)  // the raw peak: a filter may hide what a stiffer gauge would see
        w.push_back("Node " + std::to_string(n.node_id) + " reaches " + num(n.peak_accel_g) + " g" +
                    (n.peak_accel_g_filtered ? " (" + num(*n.peak_accel_g_filtered) + " g through CFC " + std::to_string(r.filter_class) + ")" : "") +
                    ", above the limit of " + num(o.limit_g) + " g.");
  for (std::size_t i : members_by_margin(r.members)) {
    const MemberPeaks& m = r.members[i];
    if (*m.margin >= 0) break;
    w.push_back("Member " + std::to_string(m.a_id) + "-" + std::to_string(m.b_id) + " yields: margin " + num(*m.margin, 3) + ", stress " +
                num(*m.max_stress) + " at " + num(*m.max_stress_time * 1e3) + " ms" +
                (m.first_yield_time ? ", first yield at " + num(*m.first_yield_time * 1e3) + " ms" : std::string()) + ".");
  }
  std::size_t not_stopped = 0;
  for (const PadSummary& p : r.pads)
    if (!p.stop_time && p.max_crush > 0) ++not_stopped;
  if (not_stopped > 0)
    w.push_back(std::to_string(not_stopped) + " pad(s) in contact never stopped the downward motion before the run ended.");
  return w;
}

std::string html_report(const RunFolder& run, const std::vector<ReportPlot>& plots, const ReportOptions& o,
                        const std::optional<ReportPlot>& plan) {
  const DropResult& r = run.result;
  const std::string L = run.length_unit(), F = run.force_unit();
  std::ostringstream h;
  const std::string title = run.name.empty() ? "dropgrid run" : run.name;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
    << " - dropgrid report</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>" << escape(title) << "</h1>\n<p class=\"note\">dropgrid drop report of " << escape(run.dir) << "</p>\n";

  // Facts.
  std::vector<std::vector<std::string>> facts = {
      {"units", escape(run.units) + " (length " + L + ", force " + F + ", g = " + num(run.gravity, 6) + ")"},
      {"degrees of freedom", std::to_string(run.dofs_active) + " active: " + std::to_string(run.dofs_mass) + " with mass, " +
                                 std::to_string(run.dofs_condensed) + " condensed"},
      {"integrator", escape(run.integrator) + (run.rtol > 0 ? ", rtol " + num(run.rtol, 3) : "")},
      {"result", r.complete ? "complete" : "incomplete: " + escape(r.failure)},
      {"steps", std::to_string(r.stats.steps) + " steps, " + std::to_string(r.stats.rhs_evals) + " right-hand sides, " +
                    std::to_string(r.events_count) + " events, " + num(r.wall_time_s, 3) + " s"}};
  if (run.model_nodes > 0) {
    facts.insert(facts.begin(), {"model", std::to_string(run.model_nodes) + " nodes, " + std::to_string(run.model_members) +
                                              " members, " + std::to_string(run.model_masses) + " masses, " +
                                              std::to_string(run.model_cushions) + " pads" +
                                              (run.cushion_law.empty() ? "" : " (law " + escape(run.cushion_law) + ")")});
    const double v = std::abs(run.impact_velocity);
    facts.push_back({"impact", num(v) + " " + L + "/s (a free fall of " + num(v * v / (2 * run.gravity)) + " " + L +
                                   "), simulated for " + num(run.t_end * 1e3) + " ms"});
    if (const auto& a = run.attitude)
      facts.push_back({"attitude", "rx " + num((*a)[0]) + "&deg;, ry " + num((*a)[1]) + "&deg; about the centre of mass, turning at rx' " +
                                       num((*a)[2]) + "&deg;/s, ry' " + num((*a)[3]) + "&deg;/s"});
  }
  if (!run.made.version.empty()) {
    std::string made = "dropgrid " + escape(run.made.version) + (run.made.started.empty() ? "" : ", started " + escape(run.made.started));
    if (!run.made.model_file.empty()) made += "; model " + escape(run.made.model_file);
    if (!run.made.model_sha256.empty()) made += " (SHA-256 " + escape(run.made.model_sha256) + ")";
    facts.push_back({"made by", made});
    if (!run.made.settings.empty()) {
      std::string set;
      for (const std::string& kv : run.made.settings) set += (set.empty() ? "" : ", ") + escape(kv);
      facts.push_back({"changed by --set", set});
    }
  }
  if (plan)
    h << "<figure>\n" << strip_prolog(plan->svg) << "\n<figcaption>" << escape(plan->caption) << "</figcaption>\n</figure>\n";
  h << "<h2>Model and run</h2>\n" << table({}, facts);

  // Warnings.
  const std::vector<std::string> warnings = report_warnings(run, o);
  h << "<h2>Warnings</h2>\n";
  if (warnings.empty()) {
    h << "<div class=\"ok\">None: the run completed, no pad bottomed, the energy balance closes to "
      << num(r.energy.balance_error, 2) << (o.limit_g > 0 ? ", every peak is below " + num(o.limit_g) + " g" : "") << ".</div>\n";
  } else {
    h << "<div class=\"warn\"><ul>\n";
    for (const std::string& w : warnings) h << "<li>" << escape(w) << "</li>\n";
    h << "</ul></div>\n";
  }

  // Plots.
  if (!plots.empty()) {
    h << "<h2>Histories</h2>\n";
    for (const ReportPlot& p : plots)
      h << "<figure>\n" << strip_prolog(p.svg) << "\n<figcaption>" << escape(p.caption) << "</figcaption>\n</figure>\n";
  }

  // Nodes, largest peak first.
  std::vector<NodePeaks> nodes = r.nodes;
  std::stable_sort(nodes.begin(), nodes.end(), [](const NodePeaks& a, const NodePeaks& b) { return a.peak_accel_g > b.peak_accel_g; });
  std::vector<std::vector<std::string>> rows;
  const bool filtered = r.filter_class > 0 && r.filter_note.empty();
  const std::string cfc = "CFC " + std::to_string(r.filter_class);
  for (std::size_t i = 0; i < nodes.size() && i < o.max_table_rows; ++i) {
    std::vector<std::string> row = {std::to_string(nodes[i].node_id), num(nodes[i].peak_accel_g), num(nodes[i].min_accel_g)};
    if (filtered)
      for (const std::optional<double>& v : {nodes[i].peak_accel_g_filtered, nodes[i].min_accel_g_filtered}) row.push_back(v ? num(*v) : "-");
    row.push_back(num(nodes[i].min_w));
    row.push_back(num(nodes[i].max_w));
    rows.push_back(row);
  }
  std::vector<std::string> header = {"node", "peak g", "min g"};
  if (filtered) {
    header.push_back("peak g, " + cfc);
    header.push_back("min g, " + cfc);
  }
  header.push_back("min w (" + L + ")");
  header.push_back("max w (" + L + ")");
  h << "<h2>Output nodes</h2>\n"
    << table(header, rows,
             nodes.size() > o.max_table_rows ? "The " + std::to_string(o.max_table_rows) + " largest peaks of " +
                                                   std::to_string(nodes.size()) + " nodes; summary.json has them all."
                                             : "");

  if (!r.pads.empty()) {
    std::vector<PadSummary> pads = r.pads;
    std::stable_sort(pads.begin(), pads.end(), [](const PadSummary& a, const PadSummary& b) { return a.max_crush > b.max_crush; });
    rows.clear();
    for (std::size_t i = 0; i < pads.size() && i < o.max_table_rows; ++i)
      rows.push_back({std::to_string(pads[i].node_id), num(pads[i].max_crush),
                      pads[i].stop_time ? num(*pads[i].stop_time * 1e3) : "-", pads[i].bottomed ? "yes" : "no",
                      num(pads[i].energy)});
    h << "<h2>Cushions</h2>\n"
      << table({"pad node", "max crush (" + L + ")", "stop time (ms)", "bottomed", "energy (" + F + "&middot;" + L + ")"}, rows,
               pads.size() > o.max_table_rows ? "The " + std::to_string(o.max_table_rows) + " largest strokes of " +
                                                    std::to_string(pads.size()) + " pads."
                                              : "");
  }

  if (const std::vector<std::size_t> order = members_by_margin(r.members); !order.empty()) {
    const std::string S = run.units == "ips" ? "psi" : "Pa";
    const std::size_t shown = std::min<std::size_t>(order.size(), o.max_table_rows);
    rows.clear();
    for (std::size_t k = 0; k < shown; ++k) {
      const MemberPeaks& m = r.members[order[k]];
      rows.push_back({std::to_string(m.a_id) + " &ndash; " + std::to_string(m.b_id), num(*m.margin, 3), num(*m.max_stress),
                      num(*m.max_stress_time * 1e3), m.first_yield_time ? num(*m.first_yield_time * 1e3) : "-", num(m.max_moment),
                      num(m.max_torque)});
    }
    h << "<h2>Members by margin of safety</h2>\n"
      << table({"member", "margin", "max stress (" + S + ")", "at (ms)", "first yield (ms)", "max moment (" + F + "&middot;" + L + ")",
                "max torque (" + F + "&middot;" + L + ")"},
               rows,
               "margin = yield / max stress &minus; 1, the stress sqrt(&sigma;&sup2; + 3&tau;&sup2;) at the more loaded end." +
                   (order.size() > shown ? " The " + std::to_string(shown) + " smallest of " + std::to_string(order.size()) + " margins."
                                         : std::string()));
  }

  if (!r.members.empty()) {
    std::vector<MemberPeaks> members = r.members;
    std::stable_sort(members.begin(), members.end(), [](const MemberPeaks& a, const MemberPeaks& b) { return a.max_moment > b.max_moment; });
    const std::size_t shown = std::min<std::size_t>(members.size(), 20);
    rows.clear();
    for (std::size_t i = 0; i < shown; ++i)
      rows.push_back({std::to_string(members[i].a_id) + " &ndash; " + std::to_string(members[i].b_id), num(members[i].max_moment),
                      num(members[i].max_torque)});
    h << "<h2>Members</h2>\n"
      << table({"member", "max bending moment (" + F + "&middot;" + L + ")", "max torque (" + F + "&middot;" + L + ")"}, rows,
               members.size() > shown ? "The " + std::to_string(shown) + " largest moments of " + std::to_string(members.size()) +
                                            " members."
                                      : "");
  }

  const EnergySummary& e = r.energy;
  h << "<h2>Energy balance</h2>\n"
    << table({"term", "energy (" + F + "&middot;" + L + ")"},
             {{"kinetic energy at impact", num(e.initial, 6)},
              {"+ work of gravity and loads", num(e.external_work, 6)},
              {"&minus; kinetic energy at the end", num(e.kinetic, 6)},
              {"&minus; strain energy at the end", num(e.strain, 6)},
              {"&minus; work done on the cushions", num(e.cushion, 6)},
              {"&minus; energy dissipated by damping", num(e.damping, 6)},
              {"relative balance error", num(e.balance_error, 3)}});
  if (run.has_ledger)
    h << "<p>Of the work done on the cushions, " << num(e.cushion_dissipated, 6) << " was crushed away and "
      << num(e.cushion_stored, 6) << " is still stored elastically in the pads.</p>\n";

  if (!run.events.empty()) {
    std::map<std::string, int> kinds;
    for (const EventRecord& ev : run.events) ++kinds[ev.from + " &rarr; " + ev.to];
    rows.clear();
    for (const auto& [k, n] : kinds) rows.push_back({k, std::to_string(n)});
    h << "<h2>Events</h2>\n" << table({"state change", "count"}, rows);
    rows.clear();
    for (std::size_t i = 0; i < run.events.size() && i < 30; ++i)
      rows.push_back({num(run.events[i].t * 1e3, 6), std::to_string(run.events[i].node), escape(run.events[i].from),
                      escape(run.events[i].to)});
    h << table({"t (ms)", "pad node", "from", "to"}, rows,
               run.events.size() > 30 ? "The first 30 of " + std::to_string(run.events.size()) + " events; events.csv has them all." : "");
  }
  h << "</body>\n</html>\n";
  return h.str();
}

std::string sweep_report_html(const std::string& dir, const SweepTable& t, const std::vector<ReportPlot>& plots) {
  std::ifstream in(fs::path(dir) / "sweep.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json s = nlohmann::json::parse(text.str(), nullptr, false);
  if (s.is_discarded() || !s.is_object()) throw InputError((fs::path(dir) / "sweep.json").string() + ": not a sweep's sweep.json");
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>sweep " << escape(dir)
    << " - dropgrid report</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>Sweep of " << t.rows.size() << " cases</h1>\n<p class=\"note\">dropgrid sweep report of " << escape(dir) << "</p>\n";
  std::string varied;
  for (const std::string& p : t.paths) varied += (varied.empty() ? "" : ", ") + escape(p);
  h << table({}, {{"cases", std::to_string(s.value("cases", 0)) + " (" + std::to_string(s.value("complete", 0)) + " complete, " +
                                std::to_string(s.value("failed", 0)) + " failed)"},
                  {"varied", varied}});

  h << "<h2>Statistics</h2>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, c] : s["columns"].items()) {
    if (!c.is_object()) continue;
    rows.push_back({escape(name), std::to_string(c["count"].get<long>()), num(c["min"].get<double>()), num(c["mean"].get<double>()),
                    num(c["max"].get<double>()), num(c["p5"].get<double>()), num(c["p50"].get<double>()), num(c["p95"].get<double>())});
  }
  h << table({"column", "cases", "min", "mean", "max", "5 %", "50 %", "95 %"}, rows,
             "Over the complete cases; percentiles linear between order statistics.");
  if (s.contains("rank_correlation") && !s["rank_correlation"].empty()) {
    rows.clear();
    for (const auto& [name, r] : s["rank_correlation"].items())
      rows.push_back({escape(name), r.contains("peak_g") ? num(r["peak_g"].get<double>(), 3) : "-",
                      r.contains("min_margin") ? num(r["min_margin"].get<double>(), 3) : "-"});
    h << "<h2>What drives them</h2>\n"
      << table({"parameter", "with peak g", "with min margin"}, rows,
               "Spearman's rank correlation over the complete cases: +1 or -1 where the output follows the parameter "
               "monotonically, near 0 where it does not depend on it (or not monotonically).");
  }
  if (s.contains("limits") && !s["limits"].empty()) {
    rows.clear();
    for (const auto& [name, l] : s["limits"].items())
      rows.push_back({escape(name), std::string(l["beyond"].get<std::string>() == "above" ? "above " : "below ") + num(l["limit"].get<double>()),
                      std::to_string(l["count"].get<long>()) + " of " + std::to_string(l["cases"].get<long>()),
                      num(100 * l["fraction"].get<double>(), 3) + " %",
                      num(100 * l["interval_95"][0].get<double>(), 3) + " - " + num(100 * l["interval_95"][1].get<double>(), 3) + " %"});
    h << "<h2>Beyond the limits</h2>\n"
      << table({"column", "beyond", "cases", "fraction", "95 % interval"}, rows, "Wilson score interval of the fraction.");
  }

  // The five cases of the largest peak g.
  const int g = t.column("peak_g"), c = t.column("case"), node = t.column("peak_node"), margin = t.column("min_margin");
  std::vector<const std::vector<std::string>*> order;
  for (const std::vector<std::string>& r : t.rows)
    if (!r[static_cast<std::size_t>(g)].empty()) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [&](const auto* a, const auto* b) {
    return std::strtod((*a)[static_cast<std::size_t>(g)].c_str(), nullptr) > std::strtod((*b)[static_cast<std::size_t>(g)].c_str(), nullptr);
  });
  rows.clear();
  for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()); ++k) {
    const std::vector<std::string>& r = *order[k];
    const std::string id = r[static_cast<std::size_t>(c)];
    const fs::path run = fs::path("runs") / ("case_" + id);
    std::vector<std::string> row = {fs::exists(fs::path(dir) / run) ? "<a href=\"" + escape(run.string()) + "/summary.json\">" + escape(id) + "</a>" : escape(id)};
    for (std::size_t p = 0; p < t.paths.size(); ++p) row.push_back(num(std::strtod(r[1 + p].c_str(), nullptr), 5));
    row.push_back(num(std::strtod(r[static_cast<std::size_t>(g)].c_str(), nullptr)));
    row.push_back(escape(r[static_cast<std::size_t>(node)]));
    row.push_back(r[static_cast<std::size_t>(margin)].empty() ? "-" : num(std::strtod(r[static_cast<std::size_t>(margin)].c_str(), nullptr), 3));
    rows.push_back(row);
  }
  std::vector<std::string> header = {"case"};
  for (const std::string& p : t.paths) header.push_back(escape(p));
  header.insert(header.end(), {"peak g", "at node", "min margin"});
  h << "<h2>The worst cases</h2>\n"
    << table(header, rows, "The five of the largest peak g" + std::string(fs::exists(fs::path(dir) / "runs") ? "; each links to its run folder (--keep)." : "; run with --keep for their run folders."));

  if (!plots.empty()) h << "<h2>Pictures</h2>\n";
  for (const ReportPlot& p : plots) h << "<figure>" << strip_prolog(p.svg) << "<figcaption>" << escape(p.caption) << "</figcaption></figure>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace dropgrid
