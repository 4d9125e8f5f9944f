#include "io/results_writer.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/model/drop_attitude.hpp"
#include "io/atomic_file.hpp"
#include "io/output_error.hpp"
#include "io/run_output.hpp"

namespace dropgrid {

namespace fs = std::filesystem;

HistoryWriter::HistoryWriter(const std::string& dir, const std::vector<std::string>& columns, const std::string& file_name) {
  final_ = (fs::path(dir) / file_name).string();
  temp_ = (fs::path(dir) / ("." + file_name + ".partial")).string();
  temp_.append(std::to_string(::getpid()));
  file_ = std::fopen(temp_.c_str(), "w");
  if (!file_) throw OutputError(final_ + ": cannot write");
  std::fputs("t", file_);
  for (const std::string& c : columns) {
    std::fputc(',', file_);
    std::fputs(c.c_str(), file_);
  }
  std::fputc('\n', file_);
}

HistoryWriter::~HistoryWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(temp_.c_str());  // never finished: leave nothing that looks complete
  }
}

void HistoryWriter::row(double t, const double* values, std::size_t count) {
  bool ok = std::fprintf(file_, "%.10g", t) > 0;
  for (std::size_t i = 0; i < count; ++i) ok = std::fprintf(file_, ",%.10g", values[i]) > 0 && ok;
  ok = std::fputc('\n', file_) != EOF && ok;
  if (!ok) {  // a full disk shows here, within a buffer of rows: stop the run now, not at its end
    const int error = errno;
    throw OutputError(final_ + ": cannot write: " + std::strerror(error));
  }
}

void HistoryWriter::finish() {
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) {
    std::remove(temp_.c_str());
    throw OutputError(final_ + ": cannot write (disk full?)");
  }
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) throw OutputError(final_ + ": cannot write: " + ec.message());
}

std::vector<std::string> energy_columns() {
  return {"kinetic", "strain", "cushion", "cushion_stored", "cushion_dissipated", "damping", "external_work", "balance_error"};
}

std::vector<double> energy_row(const EnergySummary& e) {
  return {e.kinetic, e.strain, e.cushion, e.cushion_stored, e.cushion_dissipated, e.damping, e.external_work, e.balance_error};
}

void write_deformed_csv(const std::string& dir, const Model& model, const DeformedShape& shape) {
  if (shape.member < 0) return;
  std::string text = "node,x,y,w\n";
  char line[128];
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    std::snprintf(line, sizeof line, "%d,%.10g,%.10g,%.10g\n", model.nodes[n].id, model.nodes[n].x, model.nodes[n].y, shape.w[n]);
    text += line;
  }
  write_file_atomically((fs::path(dir) / "deformed.csv").string(), text);
}

void write_events_csv(const std::string& dir, const std::vector<PadEvent>& events) {
  std::string text = "t,node,from,to\n";
  char line[128];
  for (const PadEvent& e : events) {
    std::snprintf(line, sizeof line, "%.12g,%d,%s,%s\n", e.t, e.node_id, pad_state_name(e.from), pad_state_name(e.to));
    text += line;
  }
  write_file_atomically((fs::path(dir) / "events.csv").string(), text);
}

void write_run_folder(const std::string& dir, const std::vector<std::string>& columns, const double* rows, std::size_t n_rows,
                      const double* energy, const std::vector<PadEvent>& events, const std::string& summary) {
  RunOutput output(dir);
  auto write_table = [&](const std::vector<std::string>& names, const double* table, const std::string& file) {
    HistoryWriter writer(output.staging(), names, file);
    const std::size_t width = names.size() + 1;
    for (std::size_t r = 0; r < n_rows; ++r) writer.row(table[r * width], table + r * width + 1, names.size());
    writer.finish();
  };
  write_table(columns, rows, "history.csv");
  if (energy) write_table(energy_columns(), energy, "energy.csv");
  write_events_csv(output.staging(), events);
  write_file_atomically((fs::path(output.staging()) / "summary.json").string(), summary);
  output.commit();
}

std::string summary_json(const StructuralSystem& system, const DropResult& r, const RunMetadata& meta) {
  using json = nlohmann::ordered_json;
  const Model& m = system.model();
  json s;
  s["name"] = m.name;
  s["units"] = unit_system_name(m.units);
  s["integrator"] = integrator_name(r.integrator.method);
  if (r.integrator.automatic) s["integrator_choice"] = {{"given", "auto"}, {"reason", r.integrator.reason}};
  s["gravity"] = m.gravity;
  s["model"] = {{"nodes", m.nodes.size()},         {"members", m.members.size()},
                {"masses", m.masses.size()},       {"cushions", m.cushions.size()},
                {"impact_velocity", m.drop.velocity}, {"t_end", m.analysis.t_end},
                {"output_interval", m.analysis.output_interval}, {"rtol", m.analysis.rtol},
                {"cushion_law", cushion_law_name(m.analysis.cushion_law)},
                {"newton_solver", newton_solver_name(m.analysis.newton_solver)}, {"event_window", m.analysis.event_window}};
  if (m.drop.attitude_given) {  // degrees and degrees per second, as given; the pads' gaps at impact
    const DropAttitude attitude(m);
    json gaps = json::array();
    for (std::size_t p = 0; p < m.cushions.size(); ++p) gaps.push_back(attitude.pad_gap(static_cast<int>(p)));
    s["model"]["attitude"] = {{"rx", m.drop.attitude_rx}, {"ry", m.drop.attitude_ry}};
    s["model"]["rates"] = {{"rx", m.drop.rate_rx}, {"ry", m.drop.rate_ry}};
    s["model"]["centre_of_mass"] = {attitude.cg_x(), attitude.cg_y()};
    s["model"]["pad_gaps"] = gaps;
  }
  // The unit of every history.csv column, by the prefix of its name (the header stays the
  // contract's; these are dropgrid's addition).
  const std::string L = m.units == UnitSystem::ips ? "in" : "m", F = m.units == UnitSystem::ips ? "lbf" : "N";
  s["history_units"] = {{"t", "s"}, {"w_", L}, {"v_", L + "/s"}, {"a_", L + "/s^2"}, {"cushion_force_", F}, {"cushion_crush_", L},
                         {"rx_", "rad"}, {"ry_", "rad"}};
  s["complete"] = r.complete;
  if (!r.complete) s["failure"] = r.failure;
  if (r.interrupted) s["interrupted"] = true;
  s["warnings"] = r.warnings;
  s["t_reached"] = r.t_reached;
  s["dofs"] = {{"active", system.dofs().n_active()}, {"mass", system.n_massed()}, {"condensed", system.n_massless()}};
  s["stats"] = {{"steps", r.stats.steps}, {"rhs_evals", r.stats.rhs_evals}, {"events", r.events_count}, {"restarts", r.restarts},
                {"newton_setups", r.stats.newton_setups},
                {"iterative_solves", r.stats.iterative_solves}, {"cg_iterations", r.stats.linear_iterations}, {"wall_time_s", r.wall_time_s}};
  if (r.integrator.method == Integrator::exact) s["stats"]["propagators"] = r.stats.propagators;
  if (m.analysis.event_window > 0)
    s["stats"]["event_window"] = {{"window_s", m.analysis.event_window}, {"stops_delayed", r.stops_delayed},
                                  {"groups", r.stop_groups}, {"restarts_saved", r.stops_delayed - r.stop_groups},
                                  {"largest_delay_s", r.largest_stop_delay}};
  json nodes = json::object();
  for (const NodePeaks& n : r.nodes)
    nodes[std::to_string(n.node_id)] = {{"peak_accel_g", n.peak_accel_g}, {"min_accel_g", n.min_accel_g},
                                        {"min_w", n.min_w}, {"max_w", n.max_w}};
  s["nodes"] = nodes;
  if (r.filter_class > 0) {
    json filtered = {{"class", "CFC" + std::to_string(r.filter_class)}};
    if (!r.filter_note.empty()) filtered["skipped"] = r.filter_note;
    json fnodes = json::object();
    for (const NodePeaks& n : r.nodes)
      if (n.peak_accel_g_filtered)
        fnodes[std::to_string(n.node_id)] = {{"peak_accel_g", *n.peak_accel_g_filtered}, {"min_accel_g", *n.min_accel_g_filtered}};
    if (r.filter_note.empty()) filtered["nodes"] = fnodes;
    s["filtered"] = filtered;
  }
  json pads = json::array();
  for (const PadSummary& p : r.pads)
    pads.push_back({{"node", p.node_id}, {"max_crush", p.max_crush},
                    {"stop_time", p.stop_time ? json(*p.stop_time) : json(nullptr)},
                    {"bottomed", p.bottomed}, {"energy", p.energy}, {"stored", p.stored}, {"dissipated", p.dissipated}});
  s["cushions"] = pads;
  json members = json::array();
  for (const MemberPeaks& mp : r.members) {
    json e = {{"nodes", {mp.a_id, mp.b_id}}, {"max_moment", mp.max_moment}, {"max_torque", mp.max_torque}};
    if (mp.max_stress) {
      e["max_stress"] = *mp.max_stress;
      e["max_stress_time"] = *mp.max_stress_time;
    }
    if (mp.margin) {
      e["margin"] = *mp.margin;
      e["first_yield_time"] = mp.first_yield_time ? json(*mp.first_yield_time) : json(nullptr);
    }
    members.push_back(e);
  }
  s["members"] = members;
  if (const std::vector<std::size_t> order = members_by_margin(r.members); !order.empty()) {
    const MemberPeaks& mp = r.members[order.front()];
    s["min_margin"] = {{"member", order.front()}, {"nodes", {mp.a_id, mp.b_id}}, {"margin", *mp.margin}};
  } else {
    s["min_margin"] = nullptr;
  }
  if (const DeformedShape& d = r.largest_moment_shape; d.member >= 0) {
    const Member& e = m.members[static_cast<std::size_t>(d.member)];
    s["largest_moment"] = {{"t", d.t},
                           {"nodes", {m.nodes[static_cast<std::size_t>(e.a)].id, m.nodes[static_cast<std::size_t>(e.b)].id}},
                           {"moment", d.moment}};
  }
  const EnergySummary& e = r.energy;
  s["energy"] = {{"initial", e.initial}, {"kinetic", e.kinetic}, {"strain", e.strain}, {"external_work", e.external_work},
                 {"cushion", e.cushion}, {"damping", e.damping}, {"balance_error", e.balance_error},
                 {"cushion_stored", e.cushion_stored}, {"cushion_dissipated", e.cushion_dissipated}};
  json made = {{"version", meta.version}, {"started", meta.started}};
  if (!meta.model_file.empty()) made["model_file"] = meta.model_file;
  if (!meta.model_sha256.empty()) made["model_sha256"] = meta.model_sha256;
  if (!meta.settings.empty()) made["settings"] = meta.settings;
  if (!meta.seconds.empty()) {
    json seconds = json::object();
    for (const auto& [phase, s_] : meta.seconds) seconds[phase] = s_;
    made["seconds"] = seconds;
  }
  s["dropgrid"] = made;
  return s.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void write_summary_json(const std::string& dir, const StructuralSystem& system, const DropResult& result, const RunMetadata& meta) {
  write_file_atomically((fs::path(dir) / "summary.json").string(), summary_json(system, result, meta));
}

}  // namespace dropgrid
