#include "io/calculix_writer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/model/drop_attitude.hpp"
#include "core/model/member_properties.hpp"
#include "core/model/rigid_drop.hpp"
#include "core/number_text.hpp"
#include "io/calculix_sections.hpp"

namespace dropgrid {
namespace {

constexpr double kArmStiffening = 1e4;    // rotary inertia's arms (*FREQUENCY) bend 1e-4 as much as the structure
constexpr double kTinyMass = 1e-9;        // of the model's mass: the beams' bricks, and massless nodes off the beams in a drop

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

// A beam's orientation as ccx's direction 1: horizontal, across the member (-cy, cx, 0), so that
// direction 2 is +z, the depth h. Rounded so that parallel members share an element set.
using Direction = std::pair<long, long>;
Direction across(const Node& a, const Node& b) {
  const double l = std::hypot(b.x - a.x, b.y - a.y);
  return {std::lround(-(b.y - a.y) / l * 1e9), std::lround((b.x - a.x) / l * 1e9)};
}

// The deck as it is built: its node and element numbers, and the cards of each part.
class Deck {
 public:
  Deck(const Model& m, CalculixExport& out) : m_(m) {
    int min_id = 1;
    for (const Node& n : m.nodes) min_id = std::min(min_id, n.id);
    shift_ = 1 - min_id;  // CalculiX numbers nodes from 1
    if (shift_ > 0) out.notes.push_back("node ids shifted by " + std::to_string(shift_) + ": CalculiX numbers nodes from 1");
    for (const Node& n : m.nodes) next_node_ = std::max(next_node_, n.id + shift_);
    on_beam_.assign(m.nodes.size(), 0);
    for (const Member& mem : m.members) on_beam_[static_cast<std::size_t>(mem.a)] = on_beam_[static_cast<std::size_t>(mem.b)] = 1;
    nodes << "*NODE,NSET=Nall\n";
    for (std::size_t i = 0; i < m.nodes.size(); ++i) nodes << ccx(static_cast<int>(i)) << "," << num(m.nodes[i].x) << "," << num(m.nodes[i].y) << ",0\n";
  }

  int ccx(int node) const { return m_.nodes[static_cast<std::size_t>(node)].id + shift_; }
  bool on_beam(int node) const { return on_beam_[static_cast<std::size_t>(node)] != 0; }
  int element() { return ++next_element_; }

  int add_node(double x, double y, double z = 0) {
    const int n = ++next_node_;
    nodes << n << "," << num(x) << "," << num(y) << "," << num(z) << "\n";
    return n;
  }

  // A node at (x, y, z) whose w an equation ties to that of ccx node `to`.
  int tied(int to, double x, double y, double z = 0) {
    const int h = add_node(x, y, z);
    equations << "*EQUATION\n2\n" << h << ",3,1.," << to << ",3,-1.\n";
    return h;
  }

  // The ccx node that carries mass, springs and forces for the w of model node `node`: the node
  // itself off the beams; on a beam a tied node at its place (ccx makes a beam node that carries
  // a mass or spring element a knot, whose translations cannot then be held).
  int w_of(int node) {
    if (!on_beam(node)) return ccx(node);
    auto [it, added] = helper_of_.emplace(node, 0);
    const Node& n = m_.nodes[static_cast<std::size_t>(node)];
    if (added) it->second = tied(ccx(node), n.x, n.y);
    return it->second;
  }

  void point_mass(int ccx_node, double value) {
    masses_of_[value].push_back(ccx_node);
    mass_points.emplace_back(ccx_node, value);
  }

  // MASS element sets, one per value (each is a material to ccx).
  void write_masses() {
    int set = 0;
    for (const auto& [value, list] : masses_of_) {
      const std::string elset = element_set('M', ++set);
      elements << "*ELEMENT,TYPE=MASS,ELSET=" << elset << "\n";
      for (int node : list) elements << element() << "," << node << "\n";
      props << "*MASS,ELSET=" << elset << "\n" << num(value) << "\n";
    }
  }

  std::ostringstream nodes, elements, props, equations;
  std::vector<std::pair<int, double>> mass_points;  // (ccx node, mass) of every MASS element

 private:
  const Model& m_;
  int shift_ = 0, next_node_ = 0, next_element_ = 0;
  std::vector<char> on_beam_;
  std::map<int, int> helper_of_;  // model node index -> its tied node
  std::map<double, std::vector<int>> masses_of_;
};

}  // namespace

void check_calculix_drop(const Model& m) {
  if (m.cushions.empty()) return;
  if (!(m.drop.velocity < 0))
    throw ModelError("drop", "a `report` pad acts only on a node moving down at contact: the *DYNAMIC step of constant pad forces needs a drop");
  if (m.drop.rate_rx != 0 || m.drop.rate_ry != 0)
    throw ModelError("drop.rates", "the export gives every node the drop's vertical velocity; a structure turning at impact is not exported");
  const DropAttitude attitude(m);
  for (std::size_t p = 0; p < m.cushions.size(); ++p) {
    const Cushion& c = m.cushions[p];
    const std::string key = "cushions[" + std::to_string(p) + "]";
    if (c.law.value_or(m.analysis.cushion_law) != CushionLaw::report)
      throw ModelError(c.law ? key + ".law" : std::string("analysis.cushion_law"),
                       "law elastic_plastic: its force is not constant while the pad crushes; the *DYNAMIC step exports law `report` only");
    if (c.material >= 0 && !m.cushion_materials[static_cast<std::size_t>(c.material)].curve.empty())
      throw ModelError(key, "its crush force follows the material's curve; the *DYNAMIC step exports constant crush forces only");
    if (!(pad_plateau_force(m, c) > 0)) throw ModelError(key, "no crush force to export");
    if (attitude.pad_gap(static_cast<int>(p)) != 0)
      throw ModelError(m.drop.attitude_given ? std::string("drop.attitude") : key + ".gap",
                       "the pad touches the ground after impact (gap " + short_number(attitude.pad_gap(static_cast<int>(p)), 6) +
                           "); the *DYNAMIC step of constant pad forces needs every pad in contact at t = 0");
  }
}

CalculixExport calculix_inp(const Model& m, const CalculixOptions& options) {
  if (options.drop) check_calculix_drop(m);
  CalculixExport out;
  const std::size_t nn = m.nodes.size();
  Deck deck(m, out);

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

  bool hold_twist = false;
  const std::vector<CalculixSection> sections = calculix_sections(m, on_x_line, options.native_shapes, out.notes, hold_twist);
  for (const Member& mem : m.members) {
    const double l = member_length(m, mem);
    out.max_shear_parameter = std::max(out.max_shear_parameter, sections[static_cast<std::size_t>(mem.section)].phi_l2 / (l * l));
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
  double total_mass = 0, volume = 0;
  for (double x : mass) total_mass += x;
  for (const Member& mem : m.members) volume += sections[static_cast<std::size_t>(mem.section)].area * member_length(m, mem);
  // The beams' own mass is the lumped masses' (dropgrid's): their bricks get a density that
  // makes them weigh 1e-9 of the model.
  const double density = kTinyMass * std::max(total_mass, 1e-300) / std::max(volume, 1e-300);

  // Beams: a B32R per member, its middle node added; one element set per section and direction.
  std::map<std::pair<int, Direction>, std::vector<std::string>> beams;
  for (const Member& mem : m.members) {
    const Node &a = m.nodes[static_cast<std::size_t>(mem.a)], &b = m.nodes[static_cast<std::size_t>(mem.b)];
    const int mid = deck.add_node(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
    const auto key = std::pair{mem.section, across(a, b)};
    beams[key].push_back(std::to_string(deck.element()) + "," + std::to_string(deck.ccx(mem.a)) + "," + std::to_string(mid) + "," +
                         std::to_string(deck.ccx(mem.b)));
  }
  int set = 0;
  auto beam_section = [&](const std::string& elset, const CalculixSection& e, const std::string& material, Direction d) {
    deck.props << "*BEAM SECTION,ELSET=" << elset << ",MATERIAL=" << material << ",SECTION=" << e.type << "\n";
    for (std::size_t i = 0; i < e.data.size(); ++i) deck.props << (i ? "," : "") << num(e.data[i]);
    deck.props << "\n" << num(d.first * 1e-9) << "," << num(d.second * 1e-9) << ",0\n";
  };
  for (const auto& [k, list] : beams) {
    const std::string elset = element_set('B', ++set);
    deck.elements << "*ELEMENT,TYPE=B32R,ELSET=" << elset << "\n";
    for (const std::string& e : list) deck.elements << e << "\n";
    beam_section(elset, sections[static_cast<std::size_t>(k.first)], element_set('S', k.first + 1), k.second);
  }
  for (std::size_t s = 0; s < m.sections.size(); ++s)
    if (sections[s].E > 0)
      deck.props << "*MATERIAL,NAME=S" << s + 1 << "\n*ELASTIC\n" << num(sections[s].E) << "," << num(sections[s].nu) << "\n*DENSITY\n" << num(density)
                 << "\n";

  // Rotary inertia: point masses around the node (m/2 at +-d along x with d² = Iy / m; with Ix
  // too, m/4 at +-dx and +-dy, dx² = 2 Iy / m) that move as on rigid arms, w = w_node - dx ry +
  // dy rx. How ccx is told so depends on the step, from what was measured on M37:
  //  - in a drop, an equation ties the mass's w to the node's w and rotation. ccx takes a beam
  //    node's rotation there linearly. (Stiff arms of other beams make a knot, a nonlinear rigid
  //    body, at the node: that drop diverged at 8.5 ms for every increment below 1.5e-5 s.)
  //  - in a *FREQUENCY step that equation does not reach the beam's rotation (the rotary
  //    inertia is lost: 131 Hz came out 304), so the masses sit on arms: thin square bars 1e4
  //    times as stiff as the stiffest member.
  double stiffest = 0;
  for (const Section& sec : m.sections) stiffest = std::max(stiffest, sec.EI);
  std::ostringstream arms[2];  // along x, along y
  double arm_side = 0;         // the arms' square section: 5 % of the shortest arm
  for (std::size_t i = 0; i < nn; ++i) {
    if (ix[i] == 0 && iy[i] == 0) {
      if (mass[i] > 0) deck.point_mass(deck.w_of(static_cast<int>(i)), mass[i]);
      continue;
    }
    const std::string key = "nodes." + std::to_string(m.nodes[i].id);
    if (!(mass[i] > 0))
      throw ModelError(key, "rotary inertia without mass: CalculiX 2.20 has none, and the export represents it by point masses around the node");
    if (!deck.on_beam(static_cast<int>(i))) throw ModelError(key, "rotary inertia on a node no member holds");
    const int parts = (ix[i] > 0) + (iy[i] > 0);
    const double share = mass[i] / (2 * parts);
    const Node& n = m.nodes[i];
    const int node = deck.ccx(static_cast<int>(i));
    auto satellite = [&](double dx, double dy) {
      if (options.drop) {
        const int p = deck.add_node(n.x + dx, n.y + dy);
        deck.equations << "*EQUATION\n3\n" << p << ",3,1.," << node << ",3,-1.," << node << (dx != 0 ? ",5," + num(dx) : ",4," + num(-dy)) << "\n";
        deck.point_mass(p, share);
        return;
      }
      const int mid = deck.add_node(n.x + 0.5 * dx, n.y + 0.5 * dy), p = deck.add_node(n.x + dx, n.y + dy);
      arms[dy != 0] << deck.element() << "," << node << "," << mid << "," << p << "\n";
      deck.point_mass(deck.tied(p, n.x + dx, n.y + dy), share);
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
    out.notes.push_back("node " + std::to_string(n.id) + ": its rotary inertia as point masses around it, " +
                        (options.drop ? "tied to its rotation" : "on stiff arms"));
  }
  for (int k = 0; k < 2; ++k) {
    if (arms[k].str().empty()) continue;
    const std::string elset = element_set('A', k + 1);
    deck.elements << "*ELEMENT,TYPE=B32R,ELSET=" << elset << "\n" << arms[k].str();
    CalculixSection square;
    square.data = {arm_side, arm_side};
    beam_section(elset, square, "ARM", k == 0 ? Direction{0, 1000000000} : Direction{-1000000000, 0});
    if (k == 0 || arms[0].str().empty())
      deck.props << "*MATERIAL,NAME=ARM\n*ELASTIC\n" << num(kArmStiffening * stiffest / (std::pow(arm_side, 4) / 12)) << ",0.\n*DENSITY\n"
                 << num(density) << "\n";
  }
  // In a drop every w must carry some mass (ccx starts from the accelerations M a = f): a node
  // off the beams without mass (on springs only) gets 1e-9 of the model's.
  if (options.drop)
    for (std::size_t i = 0; i < nn; ++i)
      if (!deck.on_beam(static_cast<int>(i)) && !(mass[i] > 0)) deck.point_mass(deck.ccx(static_cast<int>(i)), kTinyMass * total_mass);
  deck.write_masses();

  // Springs: vertical, between the w of their nodes; one element set per stiffness (to ccx each
  // *SPRING is a material).
  std::map<double, std::vector<int>> springs_of;
  for (std::size_t i = 0; i < m.springs.size(); ++i) springs_of[m.springs[i].k].push_back(static_cast<int>(i));
  int spring_set = 0;
  for (const auto& [k, list] : springs_of) {
    const std::string elset = element_set('K', ++spring_set);
    deck.elements << "*ELEMENT,TYPE=SPRING2,ELSET=" << elset << "\n";
    for (int i : list) {
      const Spring& s = m.springs[static_cast<std::size_t>(i)];
      deck.elements << deck.element() << "," << deck.w_of(s.a) << "," << deck.w_of(s.b) << "\n";
    }
    deck.props << "*SPRING,ELSET=" << elset << "\n3,3\n" << num(k) << "\n";
  }
  // Dashpots (in a drop): a DASHPOTA acts along the line of its nodes, so its second node is a
  // node one length unit below the first, tied to the w of the dashpot's second node.
  if (options.drop && !m.dampers.empty()) {
    std::map<double, std::vector<int>> dampers_of;
    for (std::size_t i = 0; i < m.dampers.size(); ++i) dampers_of[m.dampers[i].c].push_back(static_cast<int>(i));
    int damper_set = 0;
    for (const auto& [c, list] : dampers_of) {
      const std::string elset = element_set('D', ++damper_set);
      deck.elements << "*ELEMENT,TYPE=DASHPOTA,ELSET=" << elset << "\n";
      for (int i : list) {
        const Damper& d = m.dampers[static_cast<std::size_t>(i)];
        const Node& a = m.nodes[static_cast<std::size_t>(d.a)];
        deck.elements << deck.element() << "," << deck.w_of(d.a) << "," << deck.tied(deck.w_of(d.b), a.x, a.y, -1) << "\n";
      }
      deck.props << "*DASHPOT,ELSET=" << elset << "\n\n" << num(c) << "\n";
    }
  } else if (!m.dampers.empty()) {
    out.notes.push_back(std::to_string(m.dampers.size()) + " dashpot(s) left out: a *FREQUENCY step has no damping");
  }
  const bool rayleigh = m.damping.alpha != 0 || m.damping.beta != 0;
  if (rayleigh && options.drop)
    deck.props << "*DAMPING,ALPHA=" << num(m.damping.alpha) << ",BETA=" << num(m.damping.beta) << "\n";
  else if (rayleigh)
    out.notes.push_back("Rayleigh damping left out: a *FREQUENCY step has no damping");
  if (!options.drop && (!m.cushions.empty() || !m.loads.empty())) out.notes.push_back("pads, loads and the drop are not part of a *FREQUENCY step");

  std::ostringstream f;
  f << "** " << (m.name.empty() ? "dropgrid model" : m.name) << ": written by dropgrid export inp (docs/calculix.md)\n*HEADING\n"
    << (m.name.empty() ? "dropgrid model" : m.name) << "\n"
    << deck.nodes.str() << deck.elements.str();
  f << "*NSET,NSET=Nbeam\n";
  int count = 0;
  for (std::size_t i = 0; i < nn; ++i)
    if (deck.on_beam(static_cast<int>(i))) f << deck.ccx(static_cast<int>(i)) << "\n", ++count;
  f << deck.equations.str();
  // The grid model's motion is out of plane: x, y and the rotation about z held everywhere.
  f << "*BOUNDARY\nNall,1,2\n";
  if (count > 0) f << "Nbeam,6,6\n" << (hold_twist ? "Nbeam,4,4\n" : "");
  f << deck.props.str();
  if (options.drop) f << "*INITIAL CONDITIONS,TYPE=VELOCITY\nNall,3," << num(m.drop.velocity) << "\n";
  // One step: ccx refuses a nonlinear step (the *DYNAMIC one where the beams make knots) after a
  // *FREQUENCY step that did not ask for energy output.
  if (!options.drop) f << "*STEP\n*FREQUENCY\n" << options.modes << "\n*END STEP\n";

  if (options.drop) {
    const CalculixDrop& drop = *options.drop;
    // Constant forces: the pads' crush forces, the weights of the mass points, the loads.
    std::map<int, double> force;  // ccx node -> force along z
    for (const Cushion& c : m.cushions) force[deck.ccx(c.node)] += pad_plateau_force(m, c);
    const double g = model_gravity(m);
    for (const auto& [node, value] : deck.mass_points) force[node] -= value * g;
    for (const Load& l : m.loads) force[deck.ccx(l.node)] += l.force;
    const long increments = std::lround(std::ceil(drop.t_end / drop.increment * (1 - 1e-12)));
    f << "*NSET,NSET=Nout\n";
    std::vector<int> printed = m.output_nodes;
    for (const Cushion& c : m.cushions)
      if (std::find(printed.begin(), printed.end(), c.node) == printed.end()) printed.push_back(c.node);
    for (int n : printed) f << deck.ccx(n) << "\n";
    // ALPHA = 0: the trapezoidal rule, without the numerical damping of ccx's default -0.05
    // (dropgrid's integrators have none).
    f << "*STEP,INC=" << increments + 10 << "\n*DYNAMIC,DIRECT,ALPHA=0.\n" << num(drop.increment) << "," << num(drop.t_end) << "\n*CLOAD\n";
    for (const auto& [node, value] : force)
      if (value != 0) f << node << ",3," << num(value) << "\n";
    f << "*NODE PRINT,NSET=Nout,FREQUENCY=" << drop.print_every << "\nU\n*NODE FILE\nU\n*END STEP\n";
    out.notes.push_back("*DYNAMIC step: " + std::to_string(increments) + " increments of " + short_number(drop.increment, 6) + " s to t = " +
                        short_number(drop.t_end, 6) + " s, every pad at its constant crush force, from every node at " +
                        short_number(m.drop.velocity, 6) + " (ALPHA = 0, the trapezoidal rule)");
    const RigidDrop rigid = rigid_drop(m);
    out.notes.push_back("as one rigid body the structure decelerates at " + short_number(rigid.deceleration_g, 10) + " g (g = " +
                        short_number(g, 10) + ")" + (rigid.stops ? ", at rest at t = " + short_number(rigid.stop_time, 6) + " s" : ""));
  }
  out.inp = f.str();
  return out;
}

}  // namespace dropgrid
