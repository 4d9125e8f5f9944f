#include "io/plan_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/model/rigid_drop.hpp"
#include "io/printable.hpp"

namespace dropgrid {
namespace {

constexpr const char* kSectionColours[] = {"#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#17becf", "#7f7f7f", "#bcbd22", "#004d40"};
constexpr const char* kLawColours[] = {"#ff7f0e", "#d62728"};  // report, elastic_plastic
constexpr std::size_t kMaxLabels = 150;

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }

const char* length_unit(const Model& m) { return m.units == UnitSystem::ips ? "in" : "m"; }
const char* force_unit(const Model& m) { return m.units == UnitSystem::ips ? "lbf" : "N"; }

// The median member length (or the model's extent over ten): the scale of markers.
double typical_length(const Model& m) {
  std::vector<double> lengths;
  for (const Member& e : m.members) {
    const Node &a = m.nodes[static_cast<std::size_t>(e.a)], &b = m.nodes[static_cast<std::size_t>(e.b)];
    lengths.push_back(std::hypot(a.x - b.x, a.y - b.y));
  }
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    if (lengths[lengths.size() / 2] > 0) return lengths[lengths.size() / 2];
  }
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  for (const Node& n : m.nodes) lo_x = std::min(lo_x, n.x), hi_x = std::max(hi_x, n.x), lo_y = std::min(lo_y, n.y), hi_y = std::max(hi_y, n.y);
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  return extent > 0 ? extent / 10 : 1.0;
}

CushionLaw law_of(const Model& m, const Cushion& c) { return c.law ? *c.law : m.analysis.cushion_law; }

// The gnuplot terminal line of a plan picture.
std::string terminal(ChartFormat format, int width, int height) {
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  return format == ChartFormat::png ? "set terminal pngcairo size " + size + " noenhanced font 'DejaVu Sans,10' linewidth 1.2\n"
                                    : "set terminal svg size " + size + " noenhanced font 'DejaVu Sans,10' linewidth 1.2 background 'white'\n";
}

}  // namespace

std::string plan_view_script(const Model& m, ChartFormat format, const std::string& output, int width, int height) {
  std::ostringstream s;
  s.precision(10);
  s << terminal(format, width, height);
  const std::string L = length_unit(m);
  s << "set output " << quoted(output) << "\nset size ratio -1\nset key below maxrows 3\nset grid\n"
    << "set title " << quoted((m.name.empty() ? std::string("model") : printable(m.name)) + ": plan view") << "\n"
    << "set xlabel " << quoted("x (" + L + ")") << "\nset ylabel " << quoted("y (" + L + ")") << "\n";
  const double scale = typical_length(m);
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Node& n : m.nodes) lo_x = std::min(lo_x, n.x), hi_x = std::max(hi_x, n.x), lo_y = std::min(lo_y, n.y), hi_y = std::max(hi_y, n.y);
  const double pad = 0.6 * scale;
  s << "set xrange [" << lo_x - pad << ":" << hi_x + pad << "]\nset yrange [" << lo_y - pad << ":" << hi_y + pad << "]\n";

  std::vector<std::string> plots;
  // Members, one data block per section, the section with the most members first (underneath:
  // a platform's grid below the frame that stands on it).
  std::vector<std::size_t> members_of(m.sections.size(), 0), order(m.sections.size());
  for (const Member& e : m.members) ++members_of[static_cast<std::size_t>(e.section)];
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return members_of[a] > members_of[b]; });
  for (std::size_t sec : order) {
    std::ostringstream block;
    block.precision(10);
    std::size_t count = 0;
    for (const Member& e : m.members)
      if (static_cast<std::size_t>(e.section) == sec) {
        const Node &a = m.nodes[static_cast<std::size_t>(e.a)], &b = m.nodes[static_cast<std::size_t>(e.b)];
        block << a.x << " " << a.y << " " << b.x - a.x << " " << b.y - a.y << "\n";
        ++count;
      }
    if (count == 0) continue;
    s << "$section" << sec << " << EOD\n" << block.str() << "EOD\n";
    plots.push_back("$section" + std::to_string(sec) + " using 1:2:3:4 with vectors nohead lw 2 lc rgb '" +
                    kSectionColours[sec % (sizeof kSectionColours / sizeof kSectionColours[0])] + "' title " +
                    quoted("section " + m.sections[sec].name + " (" + std::to_string(count) + ")"));
  }
  // Pads, by law, drawn to their area.
  for (int law = 0; law < 2; ++law) {
    std::ostringstream block;
    block.precision(10);
    std::size_t count = 0;
    for (const Cushion& c : m.cushions)
      if (static_cast<int>(law_of(m, c)) == law) {
        const Node& n = m.nodes[static_cast<std::size_t>(c.node)];
        const double half = c.area ? 0.5 * std::sqrt(*c.area) : 0.1 * scale;
        block << n.x << " " << n.y << " " << half << "\n";
        ++count;
      }
    if (count == 0) continue;
    s << "$pads" << law << " << EOD\n" << block.str() << "EOD\n";
    plots.push_back("$pads" + std::to_string(law) + " using 1:2:3:3 with boxxy fc rgb '" + kLawColours[law] +
                    "' fs transparent solid 0.35 border lc rgb '" + kLawColours[law] + "' title " +
                    quoted(std::string("pads, ") + cushion_law_name(static_cast<CushionLaw>(law)) + " (" + std::to_string(count) + ")"));
  }
  // Masses: disc area in proportion to weight, the largest 0.3 of the typical length across.
  double heaviest = 0;
  for (const MassEntry& e : m.masses) heaviest = std::max(heaviest, e.m);
  if (heaviest > 0) {
    s << "$masses << EOD\n";
    for (const MassEntry& e : m.masses) {
      const Node& n = m.nodes[static_cast<std::size_t>(e.node)];
      s << n.x << " " << n.y << " " << 0.15 * scale * std::sqrt(e.m / heaviest) << "\n";
    }
    s << "EOD\n";
    plots.push_back("$masses using 1:2:3 with circles fs transparent solid 0.5 noborder lc rgb '#444444' title " +
                    quoted("masses, area as weight (" + std::to_string(m.masses.size()) + ")"));
  }
  // Springs and dashpots.
  auto links = [&](const char* name, const char* colour, auto&& list) {
    if (list.empty()) return;
    std::ostringstream at, apart;
    at.precision(10);
    apart.precision(10);
    for (const auto& k : list) {
      const Node &a = m.nodes[static_cast<std::size_t>(k.a)], &b = m.nodes[static_cast<std::size_t>(k.b)];
      if (std::hypot(a.x - b.x, a.y - b.y) <= 1e-9 * (1 + std::abs(a.x) + std::abs(a.y))) at << a.x << " " << a.y << "\n";
      else apart << a.x << " " << a.y << " " << b.x - a.x << " " << b.y - a.y << "\n";
    }
    const std::string tag = std::string(name) + "s";
    if (!at.str().empty()) {
      s << "$" << tag << "_at << EOD\n" << at.str() << "EOD\n";
      plots.push_back("$" + tag + "_at using 1:2 with points pt 6 ps 1.8 lw 1.5 lc rgb '" + colour + "' title " + quoted(std::string(name) + "s (" +
                      std::to_string(list.size()) + ")"));
    }
    if (!apart.str().empty()) {
      s << "$" << tag << "_apart << EOD\n" << apart.str() << "EOD\n";
      plots.push_back("$" + tag + "_apart using 1:2:3:4 with vectors nohead dt 2 lw 2 lc rgb '" + colour + "' title " +
                      quoted(std::string(name) + "s apart in plan"));
    }
  };
  links("spring", "#e377c2", m.springs);
  links("dashpot", "#000080", m.dampers);
  // Node ids, while legible.
  if (m.nodes.size() <= kMaxLabels) {
    s << "$ids << EOD\n";
    for (const Node& n : m.nodes) s << n.x << " " << n.y << " " << n.id << "\n";
    s << "EOD\n";
    plots.push_back("$ids using 1:2:3 with labels offset 0.9,0.7 font ',8' tc rgb '#333333' notitle");
  }
  const RigidDrop r = rigid_drop(m);
  if (r.mass > 0) {
    s << "$cg << EOD\n" << r.cg_x << " " << r.cg_y << "\nEOD\n";
    plots.push_back("$cg using 1:2 with points pt 3 ps 3 lw 2 lc rgb '#000000' title 'centre of mass'");
  }
  s << "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", \\\n     " : "") << plots[i];
  if (plots.empty()) s << "NaN notitle";
  s << "\nset output\n";
  return s.str();
}

std::string deformed_view_script(const std::string& deformed_csv, const Model* m, const std::string& title,
                                 const std::string& L, ChartFormat format, const std::string& output, int width, int height) {
  std::ostringstream s;
  s.precision(10);
  s << terminal(format, width, height);
  s << "set output " << quoted(output) << "\nset size ratio -1\nset grid\nset datafile separator ','\n"
    << "set title " << quoted(printable(title)) << "\nset xlabel " << quoted("x (" + L + ")") << "\nset ylabel "
    << quoted("y (" + L + ")") << "\nset cblabel " << quoted("w (" + L + ")") << "\n"
    << "set palette defined (0 '#08306b', 0.5 '#6baed6', 0.8 '#fdd0a2', 1 '#a63603')\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n";
  std::string members;
  if (m && !m->members.empty()) {
    s << "$members << EOD\n";
    for (const Member& e : m->members) {
      const Node &a = m->nodes[static_cast<std::size_t>(e.a)], &b = m->nodes[static_cast<std::size_t>(e.b)];
      s << a.x << "," << a.y << "," << b.x - a.x << "," << b.y - a.y << "\n";  // commas: the separator set above
    }
    s << "EOD\n";
    members = "$members using 1:2:3:4 with vectors nohead lw 1 lc rgb '#bbbbbb' notitle, ";
  }
  s << "plot " << members << quoted(deformed_csv) << " skip 1 using 2:3:4 with points pt 7 ps 1.6 palette notitle\nset output\n";
  return s.str();
}

int plan_view_height(const Model& m, int width) {
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Node& n : m.nodes) lo_x = std::min(lo_x, n.x), hi_x = std::max(hi_x, n.x), lo_y = std::min(lo_y, n.y), hi_y = std::max(hi_y, n.y);
  if (m.nodes.empty()) return width / 2;
  const double margin = 1.2 * typical_length(m);
  const double aspect = (hi_y - lo_y + margin) / (hi_x - lo_x + margin);
  const double plot_width = 0.85 * width;
  return static_cast<int>(std::clamp(plot_width * aspect + 200.0, 320.0, 1.4 * width));
}

std::string model_echo(const Model& m) {
  std::ostringstream s;
  char line[256];
  const std::string L = length_unit(m), F = force_unit(m);
  std::snprintf(line, sizeof line, "%s: %zu nodes, %zu members, %zu masses, %zu pads, %zu springs, %zu dashpots, %zu loads\n",
                m.name.empty() ? "model" : printable(m.name).c_str(), m.nodes.size(), m.members.size(), m.masses.size(), m.cushions.size(),
                m.springs.size(), m.dampers.size(), m.loads.size());
  s << line;
  const RigidDrop r = rigid_drop(m);
  std::snprintf(line, sizeof line, "total weight %.6g %s (less the loads); centre of gravity at x = %.4g, y = %.4g %s\n", r.weight,
                F.c_str(), r.cg_x, r.cg_y, L.c_str());
  s << line;
  if (!m.cushions.empty()) {
    std::snprintf(line, sizeof line, "pads: crush forces %.6g %s in all, %.3g x the weight: a mean deceleration of %.3g g\n", r.pad_force,
                  F.c_str(), r.weight > 0 ? r.pad_force / r.weight : 0.0, r.deceleration_g);
    s << line;
  }
  const double g = model_gravity(m);
  std::snprintf(line, sizeof line, "drop: impact at %.4g %s/s (a free fall of %.4g %s)", r.impact_velocity, L.c_str(),
                r.impact_velocity * r.impact_velocity / (2 * g), L.c_str());
  s << line;
  if (r.stops) {
    std::snprintf(line, sizeof line, "; as a rigid body it stops in %.4g %s of crush, in %.4g ms\n", r.stroke, L.c_str(), r.stop_time * 1e3);
    s << line;
  } else {
    s << (m.cushions.empty() ? "\n" : "; the pads do not hold the weight: a rigid body would not stop\n");
  }
  if (m.cushions.empty()) return s.str();
  std::snprintf(line, sizeof line, "%8s %-16s %14s %14s %14s %10s\n", "pad", "law", ("force (" + F + ")").c_str(),
                ("stroke (" + L + ")").c_str(), ("needed (" + L + ")").c_str(), "margin");
  s << line;
  for (const Cushion& c : m.cushions) {
    const std::optional<double> stroke = pad_stroke(m, c);
    char have[32] = "-", margin[32] = "-", needed[32] = "-";
    if (stroke) std::snprintf(have, sizeof have, "%.4g", *stroke);
    if (r.stops) std::snprintf(needed, sizeof needed, "%.4g", r.stroke + c.gap);
    if (stroke && r.stops) std::snprintf(margin, sizeof margin, "%.0f%%", 100 * (*stroke - r.stroke) / r.stroke);
    std::snprintf(line, sizeof line, "%8d %-16s %14.6g %14s %14s %10s\n", m.nodes[static_cast<std::size_t>(c.node)].id,
                  cushion_law_name(law_of(m, c)), pad_plateau_force(m, c), have, needed, margin);
    s << line;
  }
  s << "(the rigid-body estimate: every pad crushes the same; the run finds how the structure shares it)\n";
  return s.str();
}

}  // namespace dropgrid
