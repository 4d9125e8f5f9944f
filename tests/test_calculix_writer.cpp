// The CalculiX export's drop (io/calculix_writer, `*DYNAMIC` step) read back card by card, without
// ccx (tests/calculix runs ccx itself): the forces, masses and rotary inertia it writes against
// the report's M37 data, and what it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/calculix_writer.hpp"
#include "io/model_reader.hpp"

namespace dropgrid {
namespace {

const std::string kSource = DROPGRID_SOURCE_DIR;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, ',');) out.push_back(field);
  return out;
}

// The data lines of every card whose keyword line starts with `keyword`, each with that line.
std::vector<std::pair<std::string, std::vector<std::string>>> cards(const std::string& inp, const std::string& keyword) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  std::stringstream s(inp);
  bool in = false;
  for (std::string line; std::getline(s, line);) {
    if (line.rfind("*", 0) == 0 && line.rfind("**", 0) != 0) {
      in = line.rfind(keyword, 0) == 0;
      if (in) out.push_back({line, {}});
    } else if (in) {
      out.back().second.push_back(line);
    }
  }
  return out;
}

struct Deck {
  std::map<int, double> mass;   // node -> its MASS
  std::map<int, double> force;  // node -> its CLOAD along z
  std::string inp;
};

Deck read_deck(const std::string& inp) {
  Deck d;
  d.inp = inp;
  std::map<std::string, double> mass_of_set;
  for (const auto& [head, lines] : cards(inp, "*MASS,")) mass_of_set[head.substr(head.find("ELSET=") + 6)] = std::stod(lines.at(0));
  for (const auto& [head, lines] : cards(inp, "*ELEMENT,TYPE=MASS"))
    for (const std::string& l : lines) d.mass[std::stoi(split(l).at(1))] += mass_of_set.at(head.substr(head.find("ELSET=") + 6));
  for (const auto& [head, lines] : cards(inp, "*CLOAD"))
    for (const std::string& l : lines) d.force[std::stoi(split(l).at(0))] += std::stod(split(l).at(2));
  return d;
}

CalculixOptions drop_step() {
  CalculixOptions o;
  o.drop = CalculixDrop{0.02, 2.5e-5, 4};
  return o;
}

TEST(CalculixDrop, M37ForcesMassesAndVelocityAreTheReports) {
  const Model m = read_model_file(kSource + "/examples/m37/m37.yaml").model;
  const Deck d = read_deck(calculix_inp(m, drop_step()).inp);
  // The report's M37: weights 20 + 30 + 0.6 + 0.6 + 10 + 10 (M1..M6) = 71.2 lbf, pad forces
  // 247 + 183.5 + 183.5 + 120 + 120 = 854 lbf, a drop of 18 in at g = 386.04 in/s².
  const double g = 386.04, weight = 71.2, pads = 854.0;
  double mass = 0, force = 0;
  for (const auto& [node, value] : d.mass) mass += value;
  for (const auto& [node, value] : d.force) force += value;
  EXPECT_NEAR(mass, weight / g, 1e-12);
  EXPECT_NEAR(force, pads - weight, 1e-9);
  EXPECT_NE(d.inp.find("Nall,3,-" + std::to_string(std::sqrt(2 * g * 18.0)).substr(0, 9)), std::string::npos) << "the impact velocity";
  EXPECT_NE(d.inp.find("*DYNAMIC,DIRECT,ALPHA=0.\n2.5e-05,0.02\n"), std::string::npos);
  EXPECT_EQ(d.inp.find("*FREQUENCY"), std::string::npos) << "one step: ccx refuses a nonlinear step after a frequency step";
  EXPECT_EQ(d.inp.find("TYPE=B32R,ELSET=A"), std::string::npos) << "no arms in a drop";
  // Each pad pushes up with its force at its own node (ids as the model's).
  EXPECT_DOUBLE_EQ(d.force.at(3), 183.5);
  EXPECT_DOUBLE_EQ(d.force.at(4), 183.5);
}

TEST(CalculixDrop, RotaryInertiaMassesMoveWithTheNodesRotation) {
  // M37's Iy = 2 lbf·in·s² at nodes 1 and 2: the point masses tied by w_p = w_n + d·(-ry)
  // (the 3-term equations) must give sum m d² = Iy and sum m d = 0 about each node, and the
  // node's translational mass stays its own (M1 + M2: 20 lbf, M3: 30 lbf).
  const Model m = read_model_file(kSource + "/examples/m37/m37.yaml").model;
  const Deck d = read_deck(calculix_inp(m, drop_step()).inp);
  std::map<int, double> inertia, moment, translational;
  for (const auto& [head, lines] : cards(d.inp, "*EQUATION")) {
    if (lines.at(0) != "3") continue;
    const std::vector<std::string> f = split(lines.at(1));
    ASSERT_EQ(f.size(), 9u);
    const int p = std::stoi(f[0]), node = std::stoi(f[3]);
    EXPECT_EQ(f[7], "5") << "Iy acts on ry";
    EXPECT_EQ(std::stoi(f[6]), node);
    const double lever = std::stod(f[8]);  // w_p - w_n + lever ry = 0: the mass sits at x_n + lever
    inertia[node] += d.mass.at(p) * lever * lever;
    moment[node] += d.mass.at(p) * lever;
    translational[node] += d.mass.at(p);
  }
  ASSERT_EQ(inertia.size(), 2u);
  for (int node : {1, 2}) {
    EXPECT_NEAR(inertia.at(node), 2.0, 1e-9) << node;
    EXPECT_NEAR(moment.at(node), 0.0, 1e-12) << node;
  }
  EXPECT_NEAR(translational.at(1), 20.0 / 386.04, 1e-12);
  EXPECT_NEAR(translational.at(2), 30.0 / 386.04, 1e-12);
}

void expect_refused(const Model& m, const std::string& key) {
  try {
    calculix_inp(m, drop_step());
    ADD_FAILURE() << "exported, though " << key << " cannot be";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(CalculixDrop, RefusesWhatConstantPadForcesCannotBe) {
  const Model m37 = read_model_file(kSource + "/examples/m37/m37.yaml").model;
  Model gap = m37;
  gap.cushions[1].gap = 0.1;
  expect_refused(gap, "cushions[1].gap");
  Model rates = m37;
  rates.drop.rate_ry = 5;
  expect_refused(rates, "drop.rates");
  Model at_rest = m37;
  at_rest.drop.velocity = 0;
  expect_refused(at_rest, "drop");
  const Model platform = read_model_file(kSource + "/examples/platform/platform.yaml").model;  // elastic_plastic honeycomb
  expect_refused(platform, "analysis.cushion_law");
  Model curve = platform;
  curve.analysis.cushion_law = CushionLaw::report;
  curve.cushion_materials[static_cast<std::size_t>(curve.cushions[0].material)].curve = {{0.0, 0.0}, {0.5, 30.0}};
  expect_refused(curve, "cushions[0]");
  // The frequency export takes them all: its step has no pads.
  EXPECT_NO_THROW(calculix_inp(gap, CalculixOptions{}));
}

}  // namespace
}  // namespace dropgrid
