#include "io/deck1970_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>

#include "core/number_text.hpp"
#include "io/fortran_cards.hpp"
#include "io/input_error.hpp"

namespace dropgrid {
namespace {

constexpr double kProgramGravity = 386.04;  // G = 386.04 in the listing
// Deck numbers are punched to a few digits: a constant force left over after gravity that is
// smaller than this share of the coordinate's weight is the deck's rounding, not a load.
constexpr double kRoundOff = 1e-4;

struct MemberCard {
  int card = 0;
  int a = 0, b = 0;
  double ai = 0, sl = 0;
};

struct Structure {
  int n11 = 0, n22 = 0, nch = 0, control_card = 0;
  int mbr = 0, np = 0, jnt = 0;
  double e = 0;
  std::vector<MemberCard> members;
  std::vector<int> nod;  // new coordinate i (0-based) -> old coordinate (1-based)
};

// The arrays of a run: as read by it, or left from the runs before.
struct RunData {
  int card = 0;  // of its run card
  double h = 0, dt = 0, tend = 0;
  std::optional<std::vector<double>> wm, wg, yj0, sq;
  std::optional<std::vector<int>> nv;
  std::optional<double> v0;
  int wm_card = 0, wg_card = 0, nv_card = 0, v_card = 0, sq_card = 0;
};

struct Coordinate {
  int joint = 0;  // 1-based
  bool rotation = false;
};

Coordinate coordinate(const Structure& s, int old) {
  const int jm = s.jnt - s.np;
  if (old <= 2 * jm) return {(old + 1) / 2, old % 2 == 0};
  return {old - jm, false};
}

Model build(const FortranCards& c, const Structure& s, const RunData& r, std::vector<std::string>& notes) {
  Model m;
  m.units = UnitSystem::ips;
  m.gravity = kProgramGravity;
  const int jm = s.jnt - s.np, jc = 2 * s.jnt - s.np;
  for (int j = 1; j <= s.jnt; ++j) m.nodes.push_back({j, 0.0, 0.0});
  m.index_nodes();

  // Members: beams from the lower joint to the higher, springs; a section per distinct I.
  m.materials.push_back({.name = "deck_E", .E = s.e});
  std::map<double, int> section_of;
  std::vector<std::vector<std::pair<int, double>>> next(static_cast<std::size_t>(s.jnt) + 1);  // joint -> (joint, dx)
  for (const MemberCard& mc : s.members) {
    if (mc.a < 1 || mc.a > s.jnt || mc.b < 1 || mc.b > s.jnt || mc.a == mc.b)
      c.fail(mc.card, "columns 1-20: joints " + std::to_string(mc.a) + " and " + std::to_string(mc.b) + " are not two of the deck's 1 to " +
                          std::to_string(s.jnt));
    if (mc.sl < 0) c.fail(mc.card, "columns 61-80: a negative length");
    if (mc.ai <= 0) c.fail(mc.card, "columns 21-40: the moment of inertia or spring constant must be positive");
    const int a = std::min(mc.a, mc.b) - 1, b = std::max(mc.a, mc.b) - 1;
    if (mc.sl > 0) {
      if (b + 1 > jm) c.fail(mc.card, "a beam between joints " + std::to_string(a + 1) + " and " + std::to_string(b + 1) +
                                          ", but joints above " + std::to_string(jm) + " (JNT - NP) are spring joints");
      auto [it, added] = section_of.emplace(mc.ai, static_cast<int>(m.sections.size()));
      if (added) {
        Section sec;
        sec.name = "I_" + std::to_string(m.sections.size() + 1);
        sec.material = 0;
        sec.I = mc.ai;
        sec.EI = s.e * mc.ai;
        m.sections.push_back(sec);
      }
      m.members.push_back({a, b, it->second});
      next[static_cast<std::size_t>(a) + 1].emplace_back(b + 1, mc.sl);
      next[static_cast<std::size_t>(b) + 1].emplace_back(a + 1, -mc.sl);
    } else {
      m.springs.push_back({a, b, mc.ai});
      next[static_cast<std::size_t>(a) + 1].emplace_back(b + 1, 0.0);
      next[static_cast<std::size_t>(b) + 1].emplace_back(a + 1, 0.0);
    }
  }
  // Positions on the x axis: along the beams (the higher joint SL beyond the lower one), a spring
  // joint under the joint it hangs from.
  std::vector<char> placed(static_cast<std::size_t>(s.jnt) + 1, 0);
  for (int start = 1; start <= s.jnt; ++start) {
    if (placed[static_cast<std::size_t>(start)]) continue;
    if (start > 1 && next[static_cast<std::size_t>(start)].empty())
      c.fail(s.control_card + 1, "joint " + std::to_string(start) + " is joined to nothing by the member cards");
    std::queue<int> todo;
    todo.push(start);
    placed[static_cast<std::size_t>(start)] = 1;
    double x0 = 0;
    for (int j = 1; j < start; ++j) x0 = std::max(x0, m.nodes[static_cast<std::size_t>(j) - 1].x + 12);  // a separate piece beside the others
    m.nodes[static_cast<std::size_t>(start) - 1].x = start == 1 ? 0 : x0;
    while (!todo.empty()) {
      const int j = todo.front();
      todo.pop();
      for (const auto& [k, dx] : next[static_cast<std::size_t>(j)]) {
        const double x = m.nodes[static_cast<std::size_t>(j) - 1].x + dx;
        if (placed[static_cast<std::size_t>(k)]) {
          if (std::abs(m.nodes[static_cast<std::size_t>(k) - 1].x - x) > 1e-9 * std::max(1.0, std::abs(x)))
            c.fail(s.control_card + 1, "the beam lengths put joint " + std::to_string(k) + " at two places on the line (" +
                                           short_number(m.nodes[static_cast<std::size_t>(k) - 1].x, 6) + " and " + short_number(x, 6) +
                                           "): dropgrid lays the program's one-dimensional model out along x");
          continue;
        }
        placed[static_cast<std::size_t>(k)] = 1;
        m.nodes[static_cast<std::size_t>(k) - 1].x = x;
        todo.push(k);
      }
    }
  }

  // Masses on the first N11 coordinates of the (new) order.
  auto old_of = [&](int i) { return s.nod.empty() ? i + 1 : s.nod[static_cast<std::size_t>(i)]; };
  std::vector<double> weight(static_cast<std::size_t>(jc), 0.0);  // per new coordinate: m g (0 for a rotation)
  std::map<int, MassEntry> mass_of;
  for (int i = 0; i < s.n11; ++i) {
    const double w = (*r.wm)[static_cast<std::size_t>(i)];
    if (!(w > 0)) c.fail(r.wm_card, "the mass WM(" + std::to_string(i + 1) + ") of a coordinate with mass must be positive");
    const Coordinate co = coordinate(s, old_of(i));
    MassEntry& e = mass_of[co.joint];
    e.node = co.joint - 1;
    (co.rotation ? e.Iy : e.m) += w;
    if (!co.rotation) weight[static_cast<std::size_t>(i)] = w * kProgramGravity;
  }
  for (auto& [joint, e] : mass_of) m.masses.push_back(e);

  // Pads on the cushioned coordinates: the program's SQ is the net force while a pad crushes
  // (pad less weight), and -WG once it has stopped; dropgrid's pad force is SQ + WG.
  std::vector<char> cushioned(static_cast<std::size_t>(jc), 0);
  for (int v : *r.nv) {
    if (v < 1 || v > jc) c.fail(r.nv_card, "cushioned coordinate " + std::to_string(v) + " is not one of 1 to " + std::to_string(jc));
    const Coordinate co = coordinate(s, old_of(v - 1));
    if (co.rotation) c.fail(r.nv_card, "cushioned coordinate " + std::to_string(v) + " is a rotation (joint " + std::to_string(co.joint) + ")");
    cushioned[static_cast<std::size_t>(v) - 1] = 1;
    const double force = (*r.sq)[static_cast<std::size_t>(v) - 1] + (*r.wg)[static_cast<std::size_t>(v) - 1];
    if (!(force > 0))
      c.fail(r.sq_card, "coordinate " + std::to_string(v) + ": SQ + WG = " + short_number(force, 6) + ": a pad must push");
    Cushion cu;
    cu.node = co.joint - 1;
    cu.force = force;
    m.cushions.push_back(cu);
  }
  // What is left of the constant forces beyond gravity becomes loads.
  std::map<int, double> load_of;
  for (int i = 0; i < jc; ++i) {
    const Coordinate co = coordinate(s, old_of(i));
    const double sq = (*r.sq)[static_cast<std::size_t>(i)], wg = (*r.wg)[static_cast<std::size_t>(i)];
    const double extra = cushioned[static_cast<std::size_t>(i)] ? weight[static_cast<std::size_t>(i)] - wg : sq + weight[static_cast<std::size_t>(i)];
    const double scale = std::max({std::abs(sq), std::abs(wg), weight[static_cast<std::size_t>(i)]});
    if (std::abs(extra) <= kRoundOff * scale || extra == 0) continue;
    if (co.rotation) c.fail(r.sq_card, "coordinate " + std::to_string(i + 1) + " (the rotation of joint " + std::to_string(co.joint) +
                                           ") has a constant moment, which a dropgrid model cannot carry");
    load_of[co.joint - 1] += extra;
  }
  for (const auto& [node, f] : load_of) {
    m.loads.push_back({node, f});
    notes.push_back("joint " + std::to_string(node + 1) + ": a constant force of " + short_number(f, 6) +
                    " beyond its weight (SQ and WG against WM x 386.04) is a load");
  }

  // The drop: every displacement starts at V0, every rotation at rest.
  for (int i = 0; i < jc; ++i) {
    const Coordinate co = coordinate(s, old_of(i));
    const double y = (*r.yj0)[static_cast<std::size_t>(i)];
    if (y != (co.rotation ? 0.0 : 1.0))
      c.fail(r.v_card + 1, "YJ0(" + std::to_string(i + 1) + ") = " + short_number(y, 4) + ": dropgrid imports level drops only (1 at every "
                           "displacement, 0 at every rotation)");
  }
  m.drop.given = true;
  m.drop.velocity = -std::abs(*r.v0);
  m.analysis.given = true;
  m.analysis.t_end = r.tend;
  m.analysis.output_interval = r.dt;
  m.analysis.integrator = Integrator::rk4;
  m.analysis.h = r.h;
  m.analysis.cushion_law = CushionLaw::report;
  if (r.tend <= 0 || r.dt <= 0) c.fail(r.card, "DT and TEND must be positive");
  return m;
}

}  // namespace

DeckImport import_deck1970(const std::string& text, const std::string& file, int structure, int run) {
  FortranCards c(text, file);
  DeckImport out;
  out.structures = c.read_integers("16I5", 1, "the number of structures (NS)")[0];
  const int ns_card = c.card();
  if (out.structures < 1) c.fail(ns_card, "columns 1-5: NS, the number of structures, must be at least 1");
  if (structure < 1 || structure > out.structures)
    throw InputError(file + ": the deck has " + std::to_string(out.structures) + " structure(s); --structure " + std::to_string(structure));
  std::optional<Model> chosen;
  for (int si = 1; si <= out.structures; ++si) {
    Structure s;
    const std::vector<int> n = c.read_integers("16I5", 3, "N11, N22, NCH");
    s.control_card = c.card();
    s.n11 = n[0], s.n22 = n[1], s.nch = n[2];
    const std::vector<double> g = c.read("3I10,F20.2", 4, "MBR, NP, JNT, E");
    const int g_card = c.card();
    s.mbr = static_cast<int>(g[0]), s.np = static_cast<int>(g[1]), s.jnt = static_cast<int>(g[2]), s.e = g[3];
    if (s.jnt < 1 || s.np < 0 || s.mbr < 0 || s.np > s.jnt) c.fail(g_card, "columns 1-30: MBR, NP, JNT do not describe a structure");
    if (s.mbr > 0 && !(s.e > 0)) c.fail(g_card, "columns 31-50: E must be positive");
    const int jc = 2 * s.jnt - s.np;
    if (s.n11 < 1 || s.n22 < 0 || s.n11 + s.n22 != jc)
      c.fail(s.control_card, "N11 + N22 = " + std::to_string(s.n11 + s.n22) + ", but JNT and NP on card " + std::to_string(g_card) +
                                 " give 2 JNT - NP = " + std::to_string(jc) + " coordinates");
    for (int i = 0; i < s.mbr + s.np; ++i) {
      const std::vector<double> v = c.read("2I10,2F20.4", 4, "member card " + std::to_string(i + 1) + " of " + std::to_string(s.mbr + s.np) + " (NJ1, NJ2, AI, SL)");
      s.members.push_back({c.card(), static_cast<int>(v[0]), static_cast<int>(v[1]), v[2], v[3]});
    }
    const int springs = static_cast<int>(std::count_if(s.members.begin(), s.members.end(), [](const MemberCard& mc) { return mc.sl == 0; }));
    if (springs != s.np) c.fail(s.members.empty() ? g_card : s.members.back().card, std::to_string(springs) + " member cards with SL = 0 (springs), but NP = " + std::to_string(s.np));
    if (s.nch > 0) {
      s.nod = c.read_integers("16I5", jc, "the new order of the coordinates (NOD)");
      std::vector<int> sorted = s.nod;
      std::sort(sorted.begin(), sorted.end());
      for (int i = 0; i < jc; ++i)
        if (sorted[static_cast<std::size_t>(i)] != i + 1) c.fail(c.card(), "NOD is not an order of the coordinates 1 to " + std::to_string(jc));
    }
    RunData r;
    int runs = 0;
    for (;;) {
      const std::vector<double> h = c.read("8F10.3", 3, "a run card (H, DT, TEND; H = 0 ends the structure)");
      if (h[0] == 0) break;
      ++runs;
      r.card = c.card();
      r.h = h[0], r.dt = h[1], r.tend = h[2];
      const std::vector<int> l = c.read_integers("16I5", 5, "the control card (LM, LW, LT, LV, LS)");
      if (l[0] > 0) r.wm = c.read("8F10.3", s.n11, "the masses WM (N11 of them)"), r.wm_card = c.card();
      if (l[1] > 0) r.wg = c.read("8F10.3", jc, "the static reactions WG (2 JNT - NP of them)"), r.wg_card = c.card();
      if (l[2] > 0) r.nv = c.read_counted("16I5", "NT and the cushioned coordinates NV"), r.nv_card = c.card();
      if (l[3] > 0) {
        r.v0 = c.read("8F10.3", 1, "the free-fall velocity V0")[0];
        r.v_card = c.card();
        r.yj0 = c.read("16F5.1", jc, "YJ0 (1 at displacements, 0 at rotations)");
      }
      if (l[4] > 0) r.sq = c.read("8F10.3", jc, "the cushioning forces SQ"), r.sq_card = c.card();
      if (si == structure && runs == run) {
        const char* missing = !r.wm ? "masses (LM)" : !r.wg ? "static reactions (LW)" : !r.nv ? "cushioned coordinates (LT)" : !r.v0 ? "velocity (LV)" : !r.sq ? "forces (LS)" : nullptr;
        if (missing) c.fail(r.card + 1, std::string("neither this run nor one before it reads the ") + missing);
        chosen = build(c, s, r, out.notes);
      }
    }
    if (si == structure) out.runs = runs;
  }
  if (!c.at_end()) out.notes.push_back("cards after the last structure (from card " + std::to_string(c.card() + 1) + ") are not read, as by the program");
  if (!chosen)
    throw InputError(file + ": structure " + std::to_string(structure) + " has " + std::to_string(out.runs) + " run(s); --run " + std::to_string(run));
  out.model = std::move(*chosen);
  return out;
}

}  // namespace dropgrid
