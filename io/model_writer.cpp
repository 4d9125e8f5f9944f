#include "io/model_writer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "core/number_text.hpp"
#include "io/atomic_file.hpp"

namespace dropgrid {
namespace {

std::string num(double v) { return exact_number(v); }

// A YAML plain or double-quoted scalar for free text.
std::string text(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// A member's release, joint and offset keys (", release: ..."), empty for a plain member.
std::string member_ends(const MemberEnds& e) {
  std::string release, joint, offset;
  for (const auto& [name, end] : {std::pair{"a", &e.a}, std::pair{"b", &e.b}}) {
    std::string released, springs;
    for (const auto& [kind, k] : {std::pair{"bending", end->bending}, std::pair{"torsion", end->torsion}}) {
      if (!k) continue;
      if (*k == 0) released += std::string(released.empty() ? "" : ", ") + kind;
      else springs += std::string(springs.empty() ? "" : ", ") + kind + ": " + num(*k);
    }
    if (!released.empty()) release += std::string(release.empty() ? "" : ", ") + name + ": [" + released + "]";
    if (!springs.empty()) joint += std::string(joint.empty() ? "" : ", ") + name + ": {" + springs + "}";
    if (end->offset > 0) offset += std::string(offset.empty() ? "" : ", ") + name + ": " + num(end->offset);
  }
  std::string out;
  if (!release.empty()) out += ", release: {" + release + "}";
  if (!joint.empty()) out += ", joint: {" + joint + "}";
  if (!offset.empty()) out += ", offset: {" + offset + "}";
  return out;
}

}  // namespace

std::string model_yaml(const Model& m, const std::string& comment) {
  std::ostringstream y;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line)) y << (line.empty() ? "#" : "# " + line) << "\n";
  }
  auto id = [&](int node) { return m.nodes[static_cast<std::size_t>(node)].id; };
  if (!m.name.empty()) y << "name: " << text(m.name) << "\n";
  y << "units: " << unit_system_name(m.units) << "\n";
  if (m.gravity != standard_gravity(m.units)) y << "gravity: " << num(m.gravity) << "\n";

  if (!m.materials.empty()) {
    y << "\nmaterials:\n";
    for (const Material& mat : m.materials) {
      y << "  " << mat.name << ": {E: " << num(mat.E);
      for (const auto& [key, v] : {std::pair{"G", mat.G}, std::pair{"density", mat.density}, std::pair{"yield", mat.yield}})
        if (v) y << ", " << key << ": " << num(*v);
      y << "}\n";
    }
  }
  if (!m.sections.empty()) {
    y << "\nsections:\n";
    for (const Section& s : m.sections) {
      // A shape's section is written as the values it gave (the same member, read back).
      if (s.material >= 0) {
        y << "  " << s.name << ": {material: " << m.materials[static_cast<std::size_t>(s.material)].name << ", I: " << num(*s.I);
        if (s.J) y << ", J: " << num(*s.J);
      } else {
        y << "  " << s.name << ": {EI: " << num(s.EI);
        if (s.GJ > 0) y << ", GJ: " << num(s.GJ);
      }
      for (const auto& [key, v] : {std::pair{"A", s.A}, std::pair{"S", s.S}, std::pair{"St", s.St}})
        if (v) y << ", " << key << ": " << num(*v);
      y << "}\n";
    }
  }
  y << "\nnodes:\n";
  for (const Node& n : m.nodes) y << "  " << n.id << ": [" << num(n.x) << ", " << num(n.y) << "]\n";
  if (!m.members.empty()) {
    y << "\nmembers:\n";
    for (const Member& e : m.members)
      y << "  - {nodes: [" << id(e.a) << ", " << id(e.b) << "], section: " << m.sections[static_cast<std::size_t>(e.section)].name
        << member_ends(m.ends_of(e)) << "}\n";
  }
  if (!m.springs.empty()) {
    y << "\nsprings:\n";
    for (const Spring& s : m.springs) y << "  - {nodes: [" << id(s.a) << ", " << id(s.b) << "], k: " << num(s.k) << "}\n";
  }
  if (!m.dampers.empty()) {
    y << "\ndampers:\n";
    for (const Damper& d : m.dampers) y << "  - {nodes: [" << id(d.a) << ", " << id(d.b) << "], c: " << num(d.c) << "}\n";
  }
  if (!m.masses.empty()) {
    y << "\nmasses:\n";
    for (const MassEntry& e : m.masses) {
      y << "  - {node: " << id(e.node);
      if (e.m > 0) {
        if (e.given_as_weight && m.gravity > 0)
          y << ", weight: " << num(e.m * m.gravity);
        else
          y << ", mass: " << num(e.m);
      }
      if (e.Ix > 0) y << ", Ix: " << num(e.Ix);
      if (e.Iy > 0) y << ", Iy: " << num(e.Iy);
      y << "}\n";
    }
  }
  if (!m.loads.empty()) {
    y << "\nloads:\n";
    for (const Load& l : m.loads) y << "  - {node: " << id(l.node) << ", force: " << num(l.force) << "}\n";
  }
  if (!m.cushion_materials.empty()) {
    y << "\ncushion_materials:\n";
    for (const CushionMaterial& c : m.cushion_materials) {
      y << "  " << c.name << ": {";
      std::string sep;
      if (c.stress) y << sep << "stress: " << num(*c.stress), sep = ", ";
      if (c.modulus) y << sep << "modulus: " << num(*c.modulus), sep = ", ";
      if (c.densification_strain) y << sep << "densification_strain: " << num(*c.densification_strain), sep = ", ";
      if (c.layer) y << sep << "layer: " << num(*c.layer), sep = ", ";
      if (!c.curve.empty()) {
        y << sep << "curve: [";
        for (std::size_t i = 0; i < c.curve.size(); ++i)
          y << (i ? ", " : "") << "[" << num(c.curve[i].first) << ", " << num(c.curve[i].second) << "]";
        y << "]";
      }
      y << "}\n";
    }
  }
  if (!m.cushions.empty()) {
    y << "\ncushions:\n";
    for (const Cushion& c : m.cushions) {
      y << "  - {node: " << id(c.node);
      if (c.force) y << ", force: " << num(*c.force);
      if (c.material >= 0) y << ", material: " << m.cushion_materials[static_cast<std::size_t>(c.material)].name;
      if (c.area) y << ", area: " << num(*c.area);
      if (c.thickness) y << ", thickness: " << num(*c.thickness);
      if (c.stroke) y << ", stroke: " << num(*c.stroke);
      if (c.gap != 0) y << ", gap: " << num(c.gap);
      if (c.law) y << ", law: " << cushion_law_name(*c.law);
      y << "}\n";
    }
  }
  if (m.drop.given) {
    y << "\ndrop:\n";
    if (m.drop.height)
      y << "  height: " << num(*m.drop.height) << "\n";
    else
      y << "  velocity: " << num(m.drop.velocity) << "\n";
    if (m.drop.attitude_given) {
      y << "  attitude: {rx: " << num(m.drop.attitude_rx) << ", ry: " << num(m.drop.attitude_ry) << "}\n";
      y << "  rates: {rx: " << num(m.drop.rate_rx) << ", ry: " << num(m.drop.rate_ry) << "}\n";
    }
  }
  if (m.damping.ratio) {
    y << "\ndamping: {ratio: " << num(*m.damping.ratio) << ", f1: " << num(*m.damping.f1) << ", f2: " << num(*m.damping.f2) << "}\n";
  } else if (m.damping.alpha != 0 || m.damping.beta != 0) {
    y << "\ndamping: {alpha: " << num(m.damping.alpha) << ", beta: " << num(m.damping.beta) << "}\n";
  }
  if (m.analysis.given) {
    const Analysis& a = m.analysis;
    y << "\nanalysis:\n  t_end: " << num(a.t_end) << "\n  output_interval: " << num(a.output_interval)
      << "\n  integrator: " << integrator_name(a.integrator) << "\n  rtol: " << num(a.rtol) << "\n  atol: " << num(a.atol) << "\n";
    if (a.h) y << "  h: " << num(*a.h) << "\n";
    y << "  cushion_law: " << cushion_law_name(a.cushion_law) << "\n";
    if (a.max_steps > 0) y << "  max_steps: " << a.max_steps << "\n";
    if (a.event_window > 0) y << "  event_window: " << num(a.event_window) << "\n";
    if (a.newton_solver != NewtonSolver::automatic) y << "  newton_solver: " << newton_solver_name(a.newton_solver) << "\n";
  }
  if (!m.output_nodes.empty() || !m.output_members.empty() || m.output_rotations) y << "\noutput:\n";
  if (m.output_rotations) y << "  rotations: true\n";
  if (!m.output_nodes.empty()) {
    y << "  nodes: [";
    for (std::size_t i = 0; i < m.output_nodes.size(); ++i) y << (i ? ", " : "") << id(m.output_nodes[i]);
    y << "]\n";
  }
  if (!m.output_members.empty()) {
    y << "  members: [";
    for (std::size_t i = 0; i < m.output_members.size(); ++i) {
      const Member& e = m.members[static_cast<std::size_t>(m.output_members[i])];
      y << (i ? ", " : "") << "[" << id(e.a) << ", " << id(e.b) << "]";
    }
    y << "]\n";
  }
  return y.str();
}

void write_model_file(const std::string& path, const Model& model, const std::string& comment) {
  write_file_atomically(path, model_yaml(model, comment));
}

}  // namespace dropgrid
