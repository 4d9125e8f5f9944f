// Input decks of the 1970 program (io/deck1970_reader, io/fortran_cards): FORTRAN IV's reading
// of fixed columns, and the M37 deck written from the report's data, which must give the model
// of examples/m37/m37.yaml (built independently, from the report's text) and its drop.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/model/assembly.hpp"
#include "core/model/dof_map.hpp"
#include "core/model/element_list.hpp"
#include "core/structure/structural_system.hpp"
#include "io/deck1970_reader.hpp"
#include "io/fortran_cards.hpp"
#include "io/input_error.hpp"
#include "io/model_reader.hpp"
#include "io/text_file.hpp"

namespace dropgrid {
namespace {

const std::string kSource = DROPGRID_SOURCE_DIR;

TEST(FortranCards, BlanksAreZerosAndPointsOverrideTheFormat) {
  // FORTRAN IV on the CDC 6600 (blanks are zeros): "   12" is 12, "12   " is 12000, a blank
  // field 0; F10.3 without a point takes the last three digits as decimals; a written point
  // overrides that; an exponent may follow (E+02, or a bare sign).
  FortranCards c(std::string("   12") + "12   " + "  12 " + "     " + "\n    123456   0.00001   1.5E+02    1.5-02      -0.6\n", "t.deck");
  const std::vector<int> i = c.read_integers("16I5", 4, "integers");
  EXPECT_EQ(i[0], 12);
  EXPECT_EQ(i[1], 12000);
  EXPECT_EQ(i[2], 120);
  EXPECT_EQ(i[3], 0);
  const std::vector<double> f = c.read("8F10.3", 5, "reals");
  EXPECT_DOUBLE_EQ(f[0], 123.456);
  EXPECT_DOUBLE_EQ(f[1], 1e-5);
  EXPECT_DOUBLE_EQ(f[2], 150.0);
  EXPECT_DOUBLE_EQ(f[3], 0.015);
  EXPECT_DOUBLE_EQ(f[4], -0.6);
  EXPECT_TRUE(c.at_end());
}

TEST(FortranCards, AListLongerThanTheFormatGoesOnToTheNextCard) {
  // 2I5: two fields a card; the rest of a card beyond them is not read.
  FortranCards c("    1    2    5\n    3\n    3    7\n    8    9\n", "t.deck");
  const std::vector<int> i = c.read_integers("2I5", 3, "three");
  EXPECT_EQ(i, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(c.read_counted("2I5", "counted"), (std::vector<int>{7, 8, 9}));  // READ (NT, (NV(I), I=1,NT))
}

TEST(FortranCards, ErrorsNameTheCardAndTheColumns) {
  const std::string member = std::string(9, ' ') + "1" + std::string(9, ' ') + "2" + std::string(14, ' ') + "0.3x93" + std::string(16, ' ') + "10.0";
  FortranCards c("    1\n" + member + "\n", "bad.deck");
  c.read_integers("16I5", 1, "NS");
  try {
    c.read("2I10,2F20.4", 4, "a member card");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.deck: card 2: columns 21-40: '              0.3x93' is not a number (F20.4)");
  }
  try {
    c.read("8F10.3", 1, "the masses WM");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.deck: card 3: the deck ends where the masses WM (8F10.3) were expected");
  }
}

// Deck joint -> node id of examples/m37/m37.yaml (the deck numbers its joints left to right, as
// the program's beams run from the lower joint to the higher; docs/deck1970.md).
const std::map<int, int> kJointToM37 = {{1, 5}, {2, 1}, {3, 7}, {4, 3}, {5, 2}, {6, 4}, {7, 6}, {8, 13}, {9, 14}};

struct Assembled {
  DofMap dofs;
  SparseMatrix k, m;
};

Assembled assemble(const Model& model) {
  const ElementList e = build_elements(model);
  Assembled a{DofMap::build(e, static_cast<int>(model.nodes.size())), {}, {}};
  a.k = symmetric_from_lower(assemble_lower(e, a.dofs, Contribution::stiffness));
  a.m = symmetric_from_lower(assemble_lower(e, a.dofs, Contribution::mass));
  return a;
}

TEST(Deck1970, TheM37DeckIsTheM37Model) {
  const DeckImport d = import_deck1970(read_text_file(kSource + "/examples/m37/m37_1970.deck", "deck"), "m37_1970.deck");
  const Model& deck = d.model;
  const Model m37 = read_model_file(kSource + "/examples/m37/m37.yaml").model;
  EXPECT_EQ(d.structures, 1);
  EXPECT_EQ(d.runs, 1);
  ASSERT_EQ(deck.nodes.size(), m37.nodes.size());
  // The same line: every joint 10 in to the right of its m37.yaml node (joint 1, M5, at 0).
  for (const auto& [joint, id] : kJointToM37)
    EXPECT_DOUBLE_EQ(deck.nodes[static_cast<std::size_t>(deck.node_index(joint))].x - 10, m37.nodes[static_cast<std::size_t>(m37.node_index(id))].x)
        << "joint " << joint;

  // Stiffness and mass entry by entry through the joint map. K: the same E, I and lengths, to
  // round-off. M: the deck's masses are W / 386.04 punched to 7 digits (docs/deck1970.md).
  const Assembled a = assemble(deck), b = assemble(m37);
  ASSERT_EQ(a.dofs.n_active(), b.dofs.n_active());
  ASSERT_EQ(a.dofs.n_massed(), b.dofs.n_massed());
  auto eq_in_m37 = [&](int eq) {
    const NodeDof nd = a.dofs.dof(eq);
    const int id = kJointToM37.at(deck.nodes[static_cast<std::size_t>(nd.node)].id);
    return b.dofs.index(m37.node_index(id), nd.dof);
  };
  double k_scale = 0, m_scale = 0;
  for (int c = 0; c < b.k.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(b.k, c); it; ++it) k_scale = std::max(k_scale, std::abs(it.value()));
  for (int c = 0; c < b.m.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(b.m, c); it; ++it) m_scale = std::max(m_scale, std::abs(it.value()));
  for (int i = 0; i < a.dofs.n_active(); ++i)
    for (int j = 0; j < a.dofs.n_active(); ++j) {
      const int bi = eq_in_m37(i), bj = eq_in_m37(j);
      ASSERT_GE(bi, 0);
      EXPECT_NEAR(a.k.coeff(i, j), b.k.coeff(bi, bj), 1e-13 * k_scale) << i << ", " << j;
      EXPECT_NEAR(a.m.coeff(i, j), b.m.coeff(bi, bj), 1e-7 * std::abs(b.m.coeff(bi, bj)) + 1e-15 * m_scale) << i << ", " << j;
    }
  // The same pads (the report's forces) on the same nodes, no loads, the same drop.
  ASSERT_EQ(deck.cushions.size(), m37.cushions.size());
  for (std::size_t p = 0; p < deck.cushions.size(); ++p) {
    const int id = kJointToM37.at(deck.nodes[static_cast<std::size_t>(deck.cushions[p].node)].id);
    bool found = false;
    for (const Cushion& c : m37.cushions)
      if (m37.nodes[static_cast<std::size_t>(c.node)].id == id) {
        found = true;
        EXPECT_DOUBLE_EQ(*c.force, *deck.cushions[p].force) << "pad on " << id;
      }
    EXPECT_TRUE(found) << "joint " << deck.nodes[static_cast<std::size_t>(deck.cushions[p].node)].id;
  }
  EXPECT_TRUE(deck.loads.empty());
  EXPECT_NEAR(deck.drop.velocity, m37.drop.velocity, 1e-6 * std::abs(m37.drop.velocity));  // V0 punched to 4 decimals
  EXPECT_DOUBLE_EQ(deck.gravity, m37.gravity);
  EXPECT_EQ(deck.analysis.integrator, Integrator::rk4);
  EXPECT_DOUBLE_EQ(*deck.analysis.h, 1e-5);
}

TEST(Deck1970, TheM37DeckDropsAsTheM37Model) {
  // Both with `exact` (their own integrators differ: the deck's is rk4 with its H): peaks and
  // stop times within 1e-6, what the deck's 7-digit masses and 4-decimal V0 (1e-7) allow.
  Model deck = import_deck1970(read_text_file(kSource + "/examples/m37/m37_1970.deck", "deck"), "m37_1970.deck").model;
  Model m37 = read_model_file(kSource + "/examples/m37/m37.yaml").model;
  auto drop = [](Model& m) {
    m.analysis.integrator = Integrator::exact;
    m.output_nodes.clear();
    for (std::size_t i = 0; i < m.nodes.size(); ++i) m.output_nodes.push_back(static_cast<int>(i));
    StructuralSystem s(m);
    DropProblem p(s);
    return simulate(p, DropObserver{});
  };
  const DropResult a = drop(deck), b = drop(m37);
  ASSERT_TRUE(a.complete && b.complete);
  std::map<int, const NodePeaks*> by_id;
  for (const NodePeaks& n : b.nodes) by_id[n.node_id] = &n;
  for (const NodePeaks& n : a.nodes) {
    const NodePeaks& o = *by_id.at(kJointToM37.at(n.node_id));
    EXPECT_NEAR(n.peak_accel_g, o.peak_accel_g, 1e-6 * std::abs(o.peak_accel_g)) << "joint " << n.node_id;
    EXPECT_NEAR(n.min_w, o.min_w, 1e-6 * std::abs(o.min_w)) << "joint " << n.node_id;
  }
  ASSERT_EQ(a.pads.size(), b.pads.size());
  for (const PadSummary& p : a.pads)
    for (const PadSummary& q : b.pads)
      if (q.node_id == kJointToM37.at(p.node_id)) {
        ASSERT_TRUE(p.stop_time && q.stop_time);
        EXPECT_NEAR(*p.stop_time, *q.stop_time, 1e-6 * *q.stop_time) << "pad on joint " << p.node_id;
      }
}

TEST(Deck1970, ABrokenDeckNamesItsCard) {
  const std::string deck = read_text_file(kSource + "/examples/m37/m37_1970.deck", "deck");
  // Cut after the control card (card 14): the masses are missing.
  std::string cut;
  std::size_t pos = 0;
  for (int card = 0; card < 14; ++card) pos = deck.find('\n', pos) + 1;
  cut = deck.substr(0, pos);
  try {
    import_deck1970(cut, "cut.deck");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "cut.deck: card 15: the deck ends where the masses WM (N11 of them) (8F10.3) were expected");
  }
  // N11 punched one column to the left ("   8 " in columns 1-5 reads 80): the count is wrong.
  std::string shifted = deck;
  shifted.replace(deck.find('\n') + 1, 15, "   8     8    1");
  try {
    import_deck1970(shifted, "shifted.deck");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shifted.deck: card 2: N11 + N22 = 88, but JNT and NP on card 3 give 2 JNT - NP = 16"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dropgrid
