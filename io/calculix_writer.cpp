#include "io/calculix_writer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/model/member_properties.hpp"
#include "core/number_text.hpp"

namespace dropgrid {
namespace {

constexpr double kKappa = 5.0 / 6.0;      // shear coefficient of a rectangle
constexpr double kShearTarget = 1e-2;     // the Timoshenko parameter the sections are made for
constexpr double kNu = 0;                 // the bricks' Poisson ratio (one brick across a section with nu > 0 bends E / (1 - nu²) too stiffly)

// St Venant's torsion constant of a b x h rectangle over its I = b h³ / 12 (bending about the
// b side): Roark's J = beta s t³ (s the long side, t the short, beta = 1/3 - 0.21 (t/s)
// (1 - (t/s)⁴ / 12)). Increasing in the aspect a = b / h, from 0 to 4.
double torsion_ratio(double a) {
  auto beta = [](double q) { return 1.0 / 3.0 - 0.21 * q * (1 - std::pow(q, 4) / 12); };  // q = short / long
  if (a >= 1) return 12 * beta(1 / a);     // J = beta b h³
  return 12 * beta(a) * a * a;             // J = beta h b³
}

struct Rect {
  double b = 0, h = 0, E = 0, nu = kNu;
  bool torsion = true;
};

// CalculiX reads at most 20 characters a number: 12 significant digits (1e-12 of the value, far
// below what a comparison of frequencies resolves).
// Always with a point: ccx's reading of a spring constant refuses "600" and takes "600.".
std::string num(double v) {
  std::string t = short_number(v, 12);
  if (t.find_first_of(".eEni") == std::string::npos) t += '.';
  return t;
}

// "B12": an element set's name (a letter for what it holds, a number).
std::string element_set(char kind, int number) {
  std::string s(1, kind);
  s += std::to_string(number);
  return s;
}

}  // namespace

CalculixExport calculix_inp(const Model& m, int modes) {
  CalculixExport out;
  const std::size_t nn = m.nodes.size();
  int min_id = 1;
  for (const Node& n : m.nodes) min_id = std::min(min_id, n.id);
  const int shift = 1 - min_id;  // CalculiX numbers nodes from 1
  if (shift > 0) out.notes.push_back("node ids shifted by " + std::to_string(shift) + ": CalculiX numbers nodes from 1");
  int next_node = 0;
  for (const Node& n : m.nodes) next_node = std::max(next_node, n.id + shift);
  auto ccx = [&](int node) { return m.nodes[static_cast<std::size_t>(node)].id + shift; };

  // A line model (every node at one y): torsion may be absent, its rx held.
  double y_min = 1e300, y_max = -1e300, extent = 0;
  for (const Node& n : m.nodes) y_min = std::min(y_min, n.y), y_max = std::max(y_max, n.y), extent = std::max({extent, std::abs(n.x), std::abs(n.y)});
  const bool on_x_line = y_max - y_min <= 1e-12 * std::max(extent, 1.0);

  for (std::size_t i = 0; i < m.members.size(); ++i)
    if (m.members[i].ends >= 0) {
      const MemberEnds& e = m.ends_of(m.members[i]);
      const bool plain = !e.a.bending && !e.a.torsion && !e.b.bending && !e.b.torsion && e.a.offset == 0 && e.b.offset == 0;
      if (!plain)
        throw ModelError("members[" + std::to_string(i) + "]", "releases, joints and rigid end zones have no CalculiX beam counterpart; "
                         "the export takes members rigidly joined at their nodes");
    }

  // The equivalent rectangle of every section its members use.
  std::vector<double> shortest(m.sections.size(), 1e300);
  for (const Member& mem : m.members) shortest[static_cast<std::size_t>(mem.section)] = std::min(shortest[static_cast<std::size_t>(mem.section)], member_length(m, mem));
  std::vector<Rect> rect(m.sections.size());
  bool hold_twist = false;
  for (std::size_t s = 0; s < m.sections.size(); ++s) {
    if (shortest[s] >= 1e300) continue;
    const Section& sec = m.sections[s];
    const std::string key = "sections." + sec.name;
    if (!(sec.EI > 0)) throw ModelError(key, "no bending stiffness to export");
    if (shortest[s] <= 0) throw ModelError(key, "a member of zero length");
    Rect& r = rect[s];
    double ratio = 1;  // J_rect / I_rect
    if (sec.GJ > 0) {
      const double gj_over_ei = sec.GJ / sec.EI;
      double want = 2 * (1 + r.nu) * gj_over_ei;
      if (want > 3.95) {  // beyond the thinnest wide strip: a smaller Poisson ratio stiffens the shear
        r.nu = 3.95 / (2 * gj_over_ei) - 1;
        if (r.nu < -0.45)
          throw ModelError(key, "GJ / EI = " + short_number(gj_over_ei, 4) + ": a CalculiX rectangle twists at most 3.6 times as stiffly as it bends");
        want = 3.95;
      }
      double lo = 1e-5, hi = 1e5;  // the aspect b / h whose torsion ratio is `want`
      for (int it = 0; it < 200; ++it) {
        const double mid = std::sqrt(lo * hi);
        (torsion_ratio(mid) < want ? lo : hi) = mid;
      }
      ratio = std::sqrt(lo * hi);
    } else {
      if (!on_x_line)
        throw ModelError(key, "no torsional stiffness (GJ = 0): a CalculiX beam always twists, and the export holds the twist only "
                         "for a model on one line along x");
      r.torsion = false;
      hold_twist = true;
    }
    // Depth from the Timoshenko parameter wanted on the shortest member: phi = 2 (1 + nu) h² / (kappa L²).
    r.h = shortest[s] * std::sqrt(kShearTarget * kKappa / (2 * (1 + r.nu)));
    r.b = ratio * r.h;
    r.E = sec.EI / (r.b * std::pow(r.h, 3) / 12);
    out.notes.push_back(key + ": rectangle b = " + short_number(r.b, 6) + ", h = " + short_number(r.h, 6) + ", E = " + short_number(r.E, 6) +
                        ", nu = " + short_number(r.nu, 4) + (r.torsion ? " (EI and GJ as the model's)" : " (EI as the model's, its twist held)"));
  }
  for (const Member& mem : m.members) {
    const Rect& r = rect[static_cast<std::size_t>(mem.section)];
    const double l = member_length(m, mem);
    out.max_shear_parameter = std::max(out.max_shear_parameter, 2 * (1 + r.nu) * r.h * r.h / (kKappa * l * l));
  }

  // Masses: the nodes' own and half of each member's (dropgrid lumps them so).
  std::vector<double> mass(nn, 0.0), ix(nn, 0.0), iy(nn, 0.0);
  for (const MassEntry& e : m.masses) {
    mass[static_cast<std::size_t>(e.node)] += e.m;
    ix[static_cast<std::size_t>(e.node)] += e.Ix;
    iy[static_cast<std::size_t>(e.node)] += e.Iy;
  }
  for (const Member& mem : m.members)
    if (const double mm = member_mass(m, mem); mm > 0) mass[static_cast<std::size_t>(mem.a)] += 0.5 * mm, mass[static_cast<std::size_t>(mem.b)] += 0.5 * mm;

  std::ostringstream nodes, elements, props, equations;
  nodes << "*NODE,NSET=Nall\n";
  for (std::size_t i = 0; i < nn; ++i) nodes << ccx(static_cast<int>(i)) << "," << num(m.nodes[i].x) << "," << num(m.nodes[i].y) << ",0\n";
  int next_element = 0;
  // Beams: a B32R per member, its middle node added; one element set per section and direction.
  std::map<std::pair<int, std::pair<long, long>>, std::vector<std::string>> beams;
  std::vector<char> on_beam(nn, 0);
  for (const Member& mem : m.members) {
    const Node &a = m.nodes[static_cast<std::size_t>(mem.a)], &b = m.nodes[static_cast<std::size_t>(mem.b)];
    const double l = member_length(m, mem), cx = (b.x - a.x) / l, cy = (b.y - a.y) / l;
    const int mid = ++next_node;
    nodes << mid << "," << num(0.5 * (a.x + b.x)) << "," << num(0.5 * (a.y + b.y)) << ",0\n";
    // Direction 1 horizontal, across the member (-cy, cx, 0): direction 2 is then +z, the depth h.
    const auto dir = std::pair{std::lround(-cy * 1e9), std::lround(cx * 1e9)};
    beams[{mem.section, dir}].push_back(std::to_string(++next_element) + "," + std::to_string(ccx(mem.a)) + "," + std::to_string(mid) + "," +
                                        std::to_string(ccx(mem.b)));
    on_beam[static_cast<std::size_t>(mem.a)] = on_beam[static_cast<std::size_t>(mem.b)] = 1;
  }
  int set = 0;
  for (const auto& [k, list] : beams) {
    const std::string elset = element_set('B', ++set);
    elements << "*ELEMENT,TYPE=B32R,ELSET=" << elset << "\n";
    for (const std::string& e : list) elements << e << "\n";
    const Rect& r = rect[static_cast<std::size_t>(k.first)];
    props << "*BEAM SECTION,ELSET=" << elset << ",MATERIAL=S" << k.first + 1 << ",SECTION=RECT\n"
          << num(r.b) << "," << num(r.h) << "\n" << num(k.second.first * 1e-9) << "," << num(k.second.second * 1e-9) << ",0\n";
  }
  double total_mass = 0, volume = 0;
  for (double x : mass) total_mass += x;
  for (const Member& mem : m.members) {
    const Rect& r = rect[static_cast<std::size_t>(mem.section)];
    volume += r.b * r.h * member_length(m, mem);
  }
  for (std::size_t s = 0; s < m.sections.size(); ++s) {
    if (shortest[s] >= 1e300) continue;
    // The beams' own mass is the lumped masses' (dropgrid's): their bricks get a density that
    // makes them weigh 1e-9 of the model.
    props << "*MATERIAL,NAME=S" << s + 1 << "\n*ELASTIC\n" << num(rect[s].E) << "," << num(rect[s].nu) << "\n*DENSITY\n"
          << num(1e-9 * std::max(total_mass, 1e-300) / std::max(volume, 1e-300)) << "\n";
  }
  // Point masses and springs in one element set per value (each set is a material to ccx).
  std::map<double, std::vector<int>> masses_of, springs_of;  // value -> nodes; k -> spring indices
  // A node of a beam takes no mass or spring element itself (ccx then makes it a knot, whose
  // translations cannot be held): those go on a node at its place whose w an equation ties to it.
  auto helper = [&](int ccx_id, double x, double y) {
    const int h = ++next_node;
    nodes << h << "," << num(x) << "," << num(y) << ",0\n";
    equations << "*EQUATION\n2\n" << h << ",3,1.," << ccx_id << ",3,-1.\n";
    return h;
  };
  std::map<int, int> helper_of;  // model node index -> its helper's ccx id
  auto w_of = [&](int node) {
    if (!on_beam[static_cast<std::size_t>(node)]) return ccx(node);
    auto [it, added] = helper_of.emplace(node, 0);
    if (added) it->second = helper(ccx(node), m.nodes[static_cast<std::size_t>(node)].x, m.nodes[static_cast<std::size_t>(node)].y);
    return it->second;
  };
  // Rotary inertia: point masses on stiff arms from the node (m/2 at +-d along x with
  // d² = Iy / m; with Ix too, m/4 at +-dx and +-dy, dx² = 2 Iy / m).
  double stiffest = 0;
  for (const Section& sec : m.sections) stiffest = std::max(stiffest, sec.EI);
  std::ostringstream arms[2];  // along x, along y
  double arm_side = 0;         // the arms' square section: 5 % of the shortest arm
  auto point_mass = [&](int node, double value) { masses_of[value].push_back(node); };
  for (std::size_t i = 0; i < nn; ++i) {
    if (ix[i] == 0 && iy[i] == 0) {
      if (mass[i] > 0) point_mass(w_of(static_cast<int>(i)), mass[i]);
      continue;
    }
    if (!(mass[i] > 0))
      throw ModelError("nodes." + std::to_string(m.nodes[i].id), "rotary inertia without mass: CalculiX 2.20 has none, and the export "
                       "represents it by point masses around the node");
    if (!on_beam[i]) throw ModelError("nodes." + std::to_string(m.nodes[i].id), "rotary inertia on a node no member holds");
    const int parts = (ix[i] > 0) + (iy[i] > 0);
    const double share = mass[i] / (2 * parts);
    auto satellite = [&](double dx, double dy) {
      const Node& n = m.nodes[i];
      const int mid = ++next_node, p = ++next_node;
      nodes << mid << "," << num(n.x + 0.5 * dx) << "," << num(n.y + 0.5 * dy) << ",0\n" << p << "," << num(n.x + dx) << "," << num(n.y + dy) << ",0\n";
      arms[dy != 0] << ++next_element << "," << ccx(static_cast<int>(i)) << "," << mid << "," << p << "\n";
      point_mass(helper(p, n.x + dx, n.y + dy), share);
      const double side = 0.05 * std::hypot(dx, dy);
      arm_side = arm_side == 0 ? side : std::min(arm_side, side);
    };
    if (iy[i] > 0) {
      const double d = std::sqrt(iy[i] / (2 * share));
      satellite(d, 0);
      satellite(-d, 0);
    }
    if (ix[i] > 0) {
      const double d = std::sqrt(ix[i] / (2 * share));
      satellite(0, d);
      satellite(0, -d);
    }
    out.notes.push_back("node " + std::to_string(m.nodes[i].id) + ": its rotary inertia as point masses on stiff arms around it");
  }
  for (int k = 0; k < 2; ++k) {
    if (arms[k].str().empty()) continue;
    const std::string elset = element_set('A', k + 1);
    elements << "*ELEMENT,TYPE=B32R,ELSET=" << elset << "\n" << arms[k].str();
    // 10⁴ times the stiffest member's EI: the arms bend 1e-4 as much as the structure does.
    const double e_arm = 1e4 * stiffest / (std::pow(arm_side, 4) / 12);
    props << "*BEAM SECTION,ELSET=" << elset << ",MATERIAL=ARM,SECTION=RECT\n" << num(arm_side) << "," << num(arm_side) << "\n"
          << (k == 0 ? "0,1,0" : "-1,0,0") << "\n";
    if (k == 0 || arms[0].str().empty())
      props << "*MATERIAL,NAME=ARM\n*ELASTIC\n" << num(e_arm) << ",0.\n*DENSITY\n" << num(1e-20) << "\n";
  }
  int mass_set = 0, spring_set = 0;
  for (const auto& [value, list] : masses_of) {
    const std::string elset = element_set('M', ++mass_set);
    elements << "*ELEMENT,TYPE=MASS,ELSET=" << elset << "\n";
    for (int node : list) elements << ++next_element << "," << node << "\n";
    props << "*MASS,ELSET=" << elset << "\n" << num(value) << "\n";
  }
  // Springs: vertical, between the w of their nodes.
  for (std::size_t i = 0; i < m.springs.size(); ++i) springs_of[m.springs[i].k].push_back(static_cast<int>(i));
  for (const auto& [k, list] : springs_of) {
    const std::string elset = element_set('K', ++spring_set);
    elements << "*ELEMENT,TYPE=SPRING2,ELSET=" << elset << "\n";
    for (int i : list) elements << ++next_element << "," << w_of(m.springs[static_cast<std::size_t>(i)].a) << "," << w_of(m.springs[static_cast<std::size_t>(i)].b) << "\n";
    props << "*SPRING,ELSET=" << elset << "\n3,3\n" << num(k) << "\n";
  }
  if (!m.dampers.empty()) out.notes.push_back(std::to_string(m.dampers.size()) + " dashpot(s) left out: a *FREQUENCY step has no damping");
  if (m.damping.alpha != 0 || m.damping.beta != 0) out.notes.push_back("Rayleigh damping left out: a *FREQUENCY step has no damping");
  if (!m.cushions.empty() || !m.loads.empty()) out.notes.push_back("pads, loads and the drop are not part of a *FREQUENCY step");

  std::ostringstream f;
  f << "** " << (m.name.empty() ? "dropgrid model" : m.name) << ": written by dropgrid export inp (docs/calculix.md)\n*HEADING\n"
    << (m.name.empty() ? "dropgrid model" : m.name) << "\n"
    << nodes.str() << elements.str();
  f << "*NSET,NSET=Nbeam\n";
  int count = 0;
  for (std::size_t i = 0; i < nn; ++i)
    if (on_beam[i]) f << ccx(static_cast<int>(i)) << "\n", ++count;
  f << equations.str();
  // The grid model's motion is out of plane: x, y and the rotation about z held everywhere.
  f << "*BOUNDARY\nNall,1,2\n";
  if (count > 0) f << "Nbeam,6,6\n" << (hold_twist ? "Nbeam,4,4\n" : "");
  f << props.str();
  f << "*STEP\n*FREQUENCY\n" << modes << "\n*END STEP\n";
  out.inp = f.str();
  return out;
}

}  // namespace dropgrid
