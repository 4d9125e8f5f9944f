#include "io/model_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <memory>

#include "core/error.hpp"
#include "core/model/member_properties.hpp"
#include "core/model/model_warnings.hpp"
#include "core/model/section_shape.hpp"
#include "core/model/validate.hpp"
#include "io/input_error.hpp"
#include "io/key_path.hpp"
#include "io/printable.hpp"
#include "io/sha256.hpp"
#include "io/text_file.hpp"
#include "io/yaml_document.hpp"
#include "io/yaml_field.hpp"

namespace dropgrid {
namespace {

class Reader {
 public:
  explicit Reader(Model& model) : m_(model) {}

  void read(const YamlField& root) {
    if (root.is_null() || (root.is_map() && root.size() == 0)) root.fail("the model is empty");
    root.check_keys({"name", "units", "gravity", "materials", "sections", "nodes", "members", "springs", "dampers",
                     "masses", "loads", "cushion_materials", "cushions", "drop", "damping", "analysis", "output"},
                    {"units", "nodes"});
    if (auto f = root.get("name")) m_.name = f->text();
    m_.units = root.at("units").choice({"ips", "si"}) == "ips" ? UnitSystem::ips : UnitSystem::si;
    m_.gravity = standard_gravity(m_.units);
    std::optional<YamlField> gravity = root.get("gravity");
    if (gravity) m_.gravity = gravity->nonnegative();

    if (auto f = root.get("materials")) read_materials(*f);
    if (auto f = root.get("sections")) read_sections(*f);
    read_nodes(root.at("nodes"));
    if (auto f = root.get("members")) read_members(*f);
    if (auto f = root.get("springs")) read_links(*f, "k", [&](int a, int b, double v) { m_.springs.push_back({a, b, v}); });
    if (auto f = root.get("dampers")) read_links(*f, "c", [&](int a, int b, double v) { m_.dampers.push_back({a, b, v}); });
    if (auto f = root.get("masses")) read_masses(*f, gravity);
    if (auto f = root.get("loads")) read_loads(*f);
    if (auto f = root.get("analysis")) read_analysis(*f);
    if (auto f = root.get("cushion_materials")) read_cushion_materials(*f);
    if (auto f = root.get("cushions")) read_cushions(*f);
    if (auto f = root.get("drop")) read_drop(*f);
    if (auto f = root.get("damping")) read_damping(*f);
    read_output(root.get("output"));
  }

 private:
  // A node reference: an existing node id, returned as its index.
  int node_ref(const YamlField& f) const {
    const int id = f.positive_integer();
    const int index = m_.node_index(id);
    if (index < 0) f.fail("node " + std::to_string(id) + " does not exist");
    return index;
  }

  std::pair<int, int> node_pair(const YamlField& f) const {
    f.require_sequence();
    if (f.size() != 2) f.fail("expected two node ids, got " + std::to_string(f.size()));
    const auto items = f.items();
    const int a = node_ref(items[0]);
    const int b = node_ref(items[1]);
    if (a == b) f.fail("both ends are node " + std::to_string(m_.nodes[a].id));
    return {a, b};
  }

  void read_materials(const YamlField& f) {
    for (auto& [name, value] : f.entries()) {
      value.check_keys({"E", "G", "density", "yield"}, {"E"});
      Material mat;
      mat.name = name.text();
      mat.E = value.at("E").positive();
      mat.G = value.optional_positive("G");
      mat.density = value.optional_positive("density");
      mat.yield = value.optional_positive("yield");
      material_index_[mat.name] = static_cast<int>(m_.materials.size());
      m_.materials.push_back(mat);
    }
  }

  // A section's properties from its shape (model-format.md, "Frames as they are built"): each
  // shape's dimensions, all required, none of the others'.
  static SectionProperties shape_properties(const YamlField& value, const std::string& shape) {
    static const std::map<std::string, std::vector<std::string>> dimensions = {
        {"rectangle", {"height", "width"}},
        {"tube", {"height", "width", "wall"}},
        {"pipe", {"diameter", "wall"}},
        {"channel", {"depth", "width", "web", "flange"}},
        {"ibeam", {"depth", "width", "web", "flange"}}};
    const std::vector<std::string>& own = dimensions.at(shape);
    for (const char* k : {"height", "width", "wall", "diameter", "depth", "web", "flange"})
      if (value.has(k) && std::find(own.begin(), own.end(), k) == own.end())
        value.at(k).fail(std::string(k) + " is not a dimension of shape " + shape);
    auto dim = [&](const char* k) { return value.at(k).positive(); };
    if (shape == "rectangle") return rectangle_section(dim("height"), dim("width"));
    if (shape == "pipe") {
      const double d = dim("diameter"), t = dim("wall");
      if (2 * t > d) value.at("wall").fail("the wall is thicker than half the diameter " + value.at("diameter").text());
      return pipe_section(d, t);
    }
    if (shape == "tube") {
      const double h = dim("height"), b = dim("width"), t = dim("wall");
      if (2 * t >= std::min(h, b))
        value.at("wall").fail("the wall must be thinner than half the " + std::string(h <= b ? "height " : "width ") +
                              value.at(h <= b ? "height" : "width").text());
      return tube_section(h, b, t);
    }
    const double d = dim("depth"), b = dim("width"), tw = dim("web"), tf = dim("flange");
    if (tw >= b) value.at("web").fail("the web must be thinner than the flange width " + value.at("width").text());
    if (2 * tf >= d) value.at("flange").fail("the flanges must be thinner than half the depth " + value.at("depth").text());
    return shape == "channel" ? channel_section(d, b, tw, tf) : ibeam_section(d, b, tw, tf);
  }

  void read_sections(const YamlField& f) {
    for (auto& [name, value] : f.entries()) {
      value.check_keys({"material", "I", "J", "EI", "GJ", "A", "S", "St", "shape", "height", "width", "wall", "diameter", "depth", "web",
                        "flange"});
      Section s;
      s.name = name.text();
      const bool by_material = value.has("material") || value.has("I") || value.has("J") || value.has("shape");
      const bool by_rigidity = value.has("EI") || value.has("GJ");
      if (by_material && by_rigidity) value.fail("give either material, I and J (or a shape) or the rigidities EI and GJ, not both");
      std::optional<SectionProperties> shaped;
      if (auto shape = value.get("shape")) {
        s.shape = shape->choice({"rectangle", "tube", "pipe", "channel", "ibeam"});
        shaped = shape_properties(value, s.shape);
        ShapeDimensions& d = s.dims;
        for (const auto& [key, slot] : {std::pair{"height", &d.height}, std::pair{"width", &d.width}, std::pair{"wall", &d.wall},
                                        std::pair{"diameter", &d.diameter}, std::pair{"depth", &d.depth}, std::pair{"web", &d.web},
                                        std::pair{"flange", &d.flange}})
          if (value.has(key)) *slot = value.at(key).number();
        s.shape_rigidities = !value.has("I") && !value.has("J");
        s.A = shaped->A, s.S = shaped->S, s.St = shaped->St;
      } else {
        for (const char* k : {"height", "width", "wall", "diameter", "depth", "web", "flange"})
          if (auto x = value.get(k)) x->fail(std::string(k) + " is a dimension of a shape: give the section a shape");
      }
      for (const auto& [key, slot] : {std::pair{"A", &s.A}, std::pair{"S", &s.S}, std::pair{"St", &s.St}})
        if (auto v = value.optional_positive(key)) *slot = v;
      if (by_rigidity) {
        s.EI = value.at("EI").positive();
        s.GJ = value.optional_nonnegative("GJ").value_or(0.0);
      } else {
        const YamlField mat_field = value.at("material");
        const std::string mat_name = mat_field.text();
        const auto it = material_index_.find(mat_name);
        if (it == material_index_.end()) mat_field.fail("material '" + mat_name + "' is not defined under materials");
        s.material = it->second;
        const Material& mat = m_.materials[static_cast<std::size_t>(it->second)];
        s.I = shaped && !value.has("I") ? shaped->I : value.at("I").positive();
        s.EI = mat.E * *s.I;
        const double J = value.has("J") ? value.at("J").nonnegative() : shaped ? shaped->J : 0.0;
        if (J > 0) {
          if (!mat.G) (value.has("J") ? value.at("J") : value.at("shape")).fail("torsion J > 0 needs the shear modulus G of material '" + mat_name + "'");
          s.J = J;
          s.GJ = *mat.G * J;
        }
      }
      section_index_[s.name] = static_cast<int>(m_.sections.size());
      m_.sections.push_back(s);
    }
  }

  void read_nodes(const YamlField& f) {
    if (f.is_null() || (f.is_map() && f.size() == 0)) f.fail("the model has no nodes");
    for (auto& [id_field, value] : f.entries()) {
      Node n;
      n.id = id_field.positive_integer(/*quoted_ok=*/true);
      value.require_sequence();
      if (value.size() != 2) value.fail("expected [x, y], got " + std::to_string(value.size()) + " values");
      const auto xy = value.items();
      n.x = xy[0].number();
      n.y = xy[1].number();
      m_.nodes.push_back(n);
    }
    m_.index_nodes();
  }

  void read_members(const YamlField& f) {
    for (const YamlField& item : f.items()) {
      item.check_keys({"nodes", "section", "release", "joint", "offset"}, {"nodes", "section"});
      Member mem;
      std::tie(mem.a, mem.b) = node_pair(item.at("nodes"));
      const YamlField sec = item.at("section");
      const auto it = section_index_.find(sec.text());
      if (it == section_index_.end()) sec.fail("section '" + sec.text() + "' is not defined under sections");
      mem.section = it->second;
      const Node& a = m_.nodes[mem.a];
      const Node& b = m_.nodes[mem.b];
      if (std::hypot(b.x - a.x, b.y - a.y) == 0)
        item.at("nodes").fail("member has zero length (nodes " + std::to_string(a.id) + " and " + std::to_string(b.id) +
                              " are at the same point)");
      if (item.has("release") || item.has("joint") || item.has("offset"))
        read_member_ends(item, m_.edit_ends(mem), std::hypot(b.x - a.x, b.y - a.y));
      m_.members.push_back(mem);
    }
  }

  // release: {a: [bending, torsion], b: [...]}, joint: {a: {bending: k, torsion: k}, b: ...},
  // offset: {a: length, b: length}.
  static void read_member_ends(const YamlField& item, MemberEnds& mem, double length) {
    auto end_of = [&](const YamlField& key) -> MemberEndSpec& { return key.text() == "a" ? mem.a : mem.b; };
    if (auto release = item.get("release")) {
      release->check_keys({"a", "b"});
      for (auto& [end, kinds] : release->entries()) {
        kinds.require_sequence();
        for (const YamlField& kind : kinds.items()) {
          MemberEndSpec& e = end_of(end);
          std::optional<double>& slot = kind.choice({"bending", "torsion"}) == "bending" ? e.bending : e.torsion;
          if (slot) kind.fail(kind.text() + " is released twice");
          slot = 0.0;
        }
      }
    }
    if (auto joint = item.get("joint")) {
      joint->check_keys({"a", "b"});
      for (auto& [end, springs] : joint->entries()) {
        springs.check_keys({"bending", "torsion"});
        MemberEndSpec& e = end_of(end);
        for (const char* kind : {"bending", "torsion"}) {
          auto k = springs.get(kind);
          if (!k) continue;
          std::optional<double>& slot = std::string(kind) == "bending" ? e.bending : e.torsion;
          if (slot) k->fail(std::string(kind) + " at end " + end.text() + " is both released and jointed: give one");
          slot = k->nonnegative();
        }
      }
    }
    if (auto offset = item.get("offset")) {
      offset->check_keys({"a", "b"});
      mem.a.offset = offset->optional_nonnegative("a").value_or(0.0);
      mem.b.offset = offset->optional_nonnegative("b").value_or(0.0);
      if (!(mem.a.offset + mem.b.offset < length))
        offset->fail("the rigid end zones are as long as the member or longer (its length is " + std::to_string(length) + ")");
    }
  }

  template <typename Add>
  void read_links(const YamlField& f, const char* value_key, Add add) {
    for (const YamlField& item : f.items()) {
      item.check_keys({"nodes", value_key}, {"nodes", value_key});
      const auto [a, b] = node_pair(item.at("nodes"));
      add(a, b, item.at(value_key).positive());
    }
  }

  void read_masses(const YamlField& f, const std::optional<YamlField>& gravity) {
    for (const YamlField& item : f.items()) {
      item.check_keys({"node", "weight", "mass", "Ix", "Iy"}, {"node"});
      MassEntry e;
      e.node = node_ref(item.at("node"));
      if (item.has("weight") && item.has("mass")) item.fail("give weight or mass, not both");
      if (!item.has("weight") && !item.has("mass") && !item.has("Ix") && !item.has("Iy"))
        item.fail("a mass entry needs weight, mass, Ix or Iy");
      if (auto w = item.get("weight")) {
        const double weight = w->positive();
        if (m_.gravity == 0)
          (gravity ? *gravity : *w).fail("gravity is 0, so masses must be given as mass, not weight");
        e.m = weight / m_.gravity;
        e.given_as_weight = true;
      }
      if (auto m = item.get("mass")) e.m = m->positive();
      e.Ix = item.optional_positive("Ix").value_or(0.0);
      e.Iy = item.optional_positive("Iy").value_or(0.0);
      m_.masses.push_back(e);
    }
  }

  void read_loads(const YamlField& f) {
    for (const YamlField& item : f.items()) {
      item.check_keys({"node", "force"}, {"node", "force"});
      m_.loads.push_back({node_ref(item.at("node")), item.at("force").number()});
    }
  }

  void read_cushion_materials(const YamlField& f) {
    for (auto& [name, value] : f.entries()) {
      value.check_keys({"stress", "modulus", "densification_strain", "curve", "layer"});
      CushionMaterial c;
      c.name = name.text();
      c.stress = value.optional_positive("stress");
      c.modulus = value.optional_positive("modulus");
      c.layer = value.optional_positive("layer");
      if (auto d = value.get("densification_strain")) {
        const double e = d->positive();
        if (e > 1) d->fail("a strain of at most 1 is expected, got " + d->text());
        c.densification_strain = e;
      }
      if (auto curve = value.get("curve")) read_curve(*curve, c);
      if (!c.stress && c.curve.empty()) value.fail("a cushion material needs a plateau stress or a curve");
      cushion_material_index_[c.name] = static_cast<int>(m_.cushion_materials.size());
      m_.cushion_materials.push_back(std::move(c));
    }
  }

  static void read_curve(const YamlField& f, CushionMaterial& c) {
    const auto points = f.items();
    if (points.size() < 2) f.fail("a curve needs at least two [strain, stress] points");
    for (const YamlField& p : points) {
      p.require_sequence();
      if (p.size() != 2) p.fail("expected [strain, stress]");
      const auto v = p.items();
      const double strain = v[0].nonnegative();
      const double stress = v[1].nonnegative();
      if (c.curve.empty() && strain != 0) v[0].fail("the curve must start at strain 0");
      if (!c.curve.empty() && !(strain > c.curve.back().first))
        v[0].fail("strains must be strictly increasing (" + v[0].text() + " follows " + std::to_string(c.curve.back().first) + ")");
      c.curve.emplace_back(strain, stress);
    }
  }

  static CushionLaw law_of(const YamlField& f) {
    return f.choice({"report", "elastic_plastic"}) == "report" ? CushionLaw::report : CushionLaw::elastic_plastic;
  }

  void read_cushions(const YamlField& f) {
    std::set<int> cushioned;
    for (const YamlField& item : f.items()) {
      item.check_keys({"node", "force", "area", "thickness", "material", "stroke", "gap", "law"}, {"node"});
      Cushion c;
      const YamlField node = item.at("node");
      c.node = node_ref(node);
      if (!cushioned.insert(c.node).second) node.fail("node " + std::to_string(m_.nodes[c.node].id) + " already has a pad (one pad per node)");
      if (item.has("force") && item.has("material")) item.fail("give force or material, not both");
      if (auto force = item.get("force")) {
        c.force = force->positive();
        for (const char* k : {"area", "thickness"})
          if (auto x = item.get(k)) x->fail(std::string(k) + " applies to a pad of a cushion material, not to a force pad");
      } else if (auto mat = item.get("material")) {
        const auto it = cushion_material_index_.find(mat->text());
        if (it == cushion_material_index_.end()) mat->fail("cushion material '" + mat->text() + "' is not defined under cushion_materials");
        c.material = it->second;
        c.area = item.at("area").positive();
        c.thickness = item.at("thickness").positive();
      } else {
        item.fail("a pad needs a crush force or a material");
      }
      c.stroke = item.optional_positive("stroke");
      c.gap = item.optional_nonnegative("gap").value_or(0.0);
      if (auto law = item.get("law")) c.law = law_of(*law);

      const CushionLaw law = c.law.value_or(m_.analysis.cushion_law);
      if (c.material >= 0) {
        const CushionMaterial& mat = m_.cushion_materials[c.material];
        if (law == CushionLaw::elastic_plastic && !mat.modulus)
          item.at("material").fail("law elastic_plastic needs the modulus of cushion material '" + mat.name + "'");
      } else if (law == CushionLaw::elastic_plastic) {
        item.fail("a force pad cannot use law elastic_plastic (it needs a material with a modulus)");
      }
      m_.cushions.push_back(c);
    }
  }

  void read_drop(const YamlField& f) {
    f.check_keys({"height", "velocity", "attitude", "rates"});
    Drop& d = m_.drop;
    // Attitude and rates (model-format.md, "Drop attitude"): degrees, and degrees per second.
    if (auto a = f.get("attitude")) {
      a->check_keys({"rx", "ry"});
      for (const auto& [key, slot] : {std::pair{"rx", &d.attitude_rx}, std::pair{"ry", &d.attitude_ry}})
        if (auto v = a->get(key)) {
          *slot = v->number();
          if (!(std::abs(*slot) < 90)) v->fail("an attitude is a tilt below 90 degrees, got " + v->text());
        }
      d.attitude_given = true;
    }
    if (auto r = f.get("rates")) {
      r->check_keys({"rx", "ry"});
      if (auto v = r->get("rx")) d.rate_rx = v->number();
      if (auto v = r->get("ry")) d.rate_ry = v->number();
      d.attitude_given = true;
    }
    if (f.has("height") == f.has("velocity")) f.fail("give either height or velocity");
    m_.drop.given = true;
    if (auto h = f.get("height")) {
      m_.drop.height = h->nonnegative();
      if (*m_.drop.height > 0 && m_.gravity == 0) h->fail("a drop height needs gravity > 0");
      m_.drop.velocity = -std::sqrt(2 * m_.gravity * *m_.drop.height);
    } else {
      m_.drop.velocity = f.at("velocity").number();
    }
  }

  void read_damping(const YamlField& f) {
    f.check_keys({"alpha", "beta", "ratio", "f1", "f2"});
    const bool rayleigh = f.has("alpha") || f.has("beta");
    const bool modal = f.has("ratio") || f.has("f1") || f.has("f2");
    if (rayleigh && modal) f.fail("give alpha and beta, or ratio, f1 and f2, not both");
    Damping& d = m_.damping;
    if (modal) {
      const YamlField ratio = f.at("ratio");
      d.ratio = ratio.nonnegative();
      if (*d.ratio >= 1) ratio.fail("a damping ratio below 1 is expected, got " + ratio.text());
      d.f1 = f.at("f1").positive();
      const YamlField f2 = f.at("f2");
      d.f2 = f2.positive();
      if (!(*d.f2 > *d.f1)) f2.fail("f2 must be greater than f1");
      // zeta(w) = alpha/(2w) + beta w/2 equal to ratio at w1 and w2.
      const double w1 = 2 * std::numbers::pi * *d.f1, w2 = 2 * std::numbers::pi * *d.f2;
      d.alpha = 2 * *d.ratio * w1 * w2 / (w1 + w2);
      d.beta = 2 * *d.ratio / (w1 + w2);
    } else {
      d.alpha = f.optional_nonnegative("alpha").value_or(0.0);
      d.beta = f.optional_nonnegative("beta").value_or(0.0);
    }
  }

  void read_analysis(const YamlField& f) {
    f.check_keys({"t_end", "output_interval", "integrator", "rtol", "atol", "h", "cushion_law", "max_steps", "newton_solver", "event_window"},
                 {"t_end", "output_interval"});
    Analysis& a = m_.analysis;
    a.given = true;
    a.t_end = f.at("t_end").positive();
    const YamlField interval = f.at("output_interval");
    a.output_interval = interval.positive();
    if (a.output_interval > a.t_end) interval.fail("output_interval is longer than t_end");
    if (auto i = f.get("integrator")) {
      a.integrator = *integrator_named(i->choice({"auto", "bdf", "adams", "erk", "rk4", "exact"}));
    }
    if (auto r = f.get("rtol")) a.rtol = r->positive();
    if (auto r = f.get("atol")) a.atol = r->positive();
    a.h = f.optional_positive("h");
    if (a.integrator == Integrator::rk4 && !a.h) f.fail("integrator rk4 needs the step h");
    if (auto law = f.get("cushion_law")) a.cushion_law = law_of(*law);
    if (auto m = f.get("max_steps")) a.max_steps = m->positive_integer();
    a.event_window = f.optional_nonnegative("event_window").value_or(0.0);
    if (auto n = f.get("newton_solver"))
      a.newton_solver = n->choice({"auto", "direct"}) == "auto" ? NewtonSolver::automatic : NewtonSolver::direct;
  }

  void read_output(const std::optional<YamlField>& f) {
    if (f) f->check_keys({"nodes", "members", "rotations"});
    if (f)
      if (auto r = f->get("rotations")) m_.output_rotations = r->choice({"true", "false"}) == "true";
    if (f)
      if (auto members = f->get("members")) {
        std::set<int> seen;
        for (const YamlField& item : members->items()) {
          const auto [a, b] = node_pair(item);
          int found = -1;
          for (std::size_t i = 0; i < m_.members.size() && found < 0; ++i)
            if ((m_.members[i].a == a && m_.members[i].b == b) || (m_.members[i].a == b && m_.members[i].b == a)) found = static_cast<int>(i);
          if (found < 0) item.fail("no member joins nodes " + std::to_string(m_.nodes[a].id) + " and " + std::to_string(m_.nodes[b].id));
          if (!seen.insert(found).second) item.fail("the member is listed twice");
          m_.output_members.push_back(found);
        }
      }
    if (f) {
      if (auto nodes = f->get("nodes")) {
        std::set<int> seen;
        for (const YamlField& item : nodes->items()) {
          const int n = node_ref(item);
          if (!seen.insert(n).second) item.fail("node " + std::to_string(m_.nodes[n].id) + " is listed twice");
          m_.output_nodes.push_back(n);
        }
        return;
      }
    }
    std::vector<char> has_mass(m_.nodes.size(), 0);
    for (const MassEntry& e : m_.masses) has_mass[e.node] = 1;
    for (const Member& mem : m_.members)
      if (member_mass(m_, mem) > 0) has_mass[mem.a] = has_mass[mem.b] = 1;
    for (std::size_t i = 0; i < m_.nodes.size(); ++i)
      if (has_mass[i]) m_.output_nodes.push_back(static_cast<int>(i));
  }

  Model& m_;
  std::map<std::string, int> material_index_;
  std::map<std::string, int> section_index_;
  std::map<std::string, int> cushion_material_index_;
};

}  // namespace

LoadedModel read_model_text(const std::string& text, const std::string& file_name) {
  auto document = std::make_shared<const YamlDocument>(YamlDocument::parse(text, file_name));
  LoadedModel loaded{Model{}, SourceMap(file_name, document), sha256_hex(text)};
  Reader(loaded.model).read(YamlField(*document, file_name));
  try {
    validate(loaded.model);  // the same check as for a model built in code; the reader found most already
  } catch (const ModelError& e) {
    throw loaded.sources.error(e);
  }
  return loaded;
}

LoadedModel read_model_file(const std::string& path) { return read_model_text(read_text_file(path, "model file"), path); }

namespace {

// "a.b" is within "a.b.c" and "a.b[2]", and they within it.
bool related(const std::string& key, const std::string& path) {
  const std::string& shorter = key.size() < path.size() ? key : path;
  const std::string& longer = key.size() < path.size() ? path : key;
  if (longer.compare(0, shorter.size(), shorter) != 0) return false;
  return longer.size() == shorter.size() || longer[shorter.size()] == '.' || longer[shorter.size()] == '[';
}

}  // namespace

LoadedModel read_model_file(const std::string& path, const std::vector<std::string>& settings) {
  if (settings.empty()) return read_model_file(path);
  const std::string text = read_text_file(path, "model file");
  YamlDocument document = YamlDocument::parse(text, path);
  std::vector<std::pair<std::string, std::string>> changes;  // key path, the whole setting
  for (const std::string& setting : settings) {
    const std::size_t eq = setting.find('=');
    if (eq == std::string::npos) throw InputError("--set " + printable(setting) + ": expected KEY=VALUE");
    const std::string key = setting.substr(0, eq);
    std::vector<KeyPathStep> steps;
    try {
      steps = parse_key_path(key);
    } catch (const InputError& e) {
      throw InputError("--set " + printable(setting) + ": " + e.what());
    }
    YamlDocument value;
    try {
      value = YamlDocument::parse(setting.substr(eq + 1), "--set " + setting);
    } catch (const InputError& e) {
      throw InputError("--set " + printable(setting) + ": the value is not YAML: " + e.message());
    }
    try {
      // drop.height and drop.velocity are one quantity (the contract allows one of them): a
      // setting of either replaces the other (a sweep over drop.velocity of a model dropped
      // from a height).
      if (key == "drop.height" || key == "drop.velocity") document = document.without(parse_key_path(key == "drop.height" ? "drop.velocity" : "drop.height"));
      document = document.with_value(steps, value);
    } catch (const InputError& e) {
      throw InputError(path + ": --set " + printable(setting) + ": " + e.what());
    }
    changes.emplace_back(key, setting);
  }
  auto shared = std::make_shared<const YamlDocument>(std::move(document));
  LoadedModel loaded{Model{}, SourceMap(path, shared), sha256_hex(text)};
  try {
    Reader(loaded.model).read(YamlField(*shared, path));
    try {
      validate(loaded.model);
    } catch (const ModelError& e) {
      throw loaded.sources.error(e);
    }
  } catch (const InputError& e) {
    for (const auto& [key, setting] : changes)
      if (!e.key().empty() && related(e.key(), key))
        throw InputError(std::string(e.what()) + " (with --set " + printable(setting) + ")", e.file(), e.line(), e.column(), e.key(),
                         e.message());
    throw;
  }
  return loaded;
}

std::vector<std::string> located_warnings(const LoadedModel& loaded) {
  std::vector<std::string> out;
  for (const ModelWarning& w : model_warnings(loaded.model)) out.push_back(loaded.sources.format(w.key, w.message));
  return out;
}

}  // namespace dropgrid
