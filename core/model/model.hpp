// Model: the validated, unit-consistent description of one drop problem, as read from a model
// file (see docs/model-format.md). Plain data; node references are internal node
// indices (0-based, in the order of `nodes`), ids are kept for messages and output. Every
// quantity is in the model's own consistent units (`units`), masses already divided by g.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dropgrid {

enum class UnitSystem { ips, si };
enum class CushionLaw { report, elastic_plastic };
/// `automatic` ("auto", the default): chosen per model before the run (core/drop/integrator_choice.hpp).
enum class Integrator { bdf, adams, erk, rk4, exact, automatic };
/// How bdf/adams solve their Newton systems: `automatic` by conjugate gradients without a
/// factorization where the step is small enough for it to pay, else by CHOLMOD; `direct` always
/// by CHOLMOD.
enum class NewtonSolver { automatic, direct };

struct Node {
  int id = 0;
  double x = 0, y = 0;
};

/// A structural material (the members'; cushions have their own).
struct Material {
  std::string name;
  double E = 0;
  std::optional<double> G{};
  std::optional<double> density{};  // mass per volume: the members' own mass
  std::optional<double> yield{};    // yield stress: margins of safety
};

/// A shape's dimensions as given (model-format.md, "Frames as they are built"); 0 where the
/// shape has none.
struct ShapeDimensions {
  double height = 0, width = 0, wall = 0, diameter = 0, depth = 0, web = 0, flange = 0;
};

/// A member cross-section: its bending and torsional rigidities, and where known its material,
/// geometry and stress moduli.
struct Section {
  std::string name;
  double EI = 0;  // force · length²
  double GJ = 0;  // force · length²; 0 = no torsional stiffness
  int material = -1;               // index into Model::materials; -1: rigidities given
  std::optional<double> I{}, J{};  // as given or computed from the shape (with a material)
  std::optional<double> A{}, S{}, St{};  // area, bending modulus I / (depth / 2), torsion modulus (tau = T / St)
  std::string shape{};             // the shape the values came from ("" = given)
  ShapeDimensions dims{};          // the shape's dimensions
  bool shape_rigidities = false;   // EI and GJ are the shape's own (no I or J given over it)
};

/// One end of a member (model-format.md, "Frames as they are built"): the rotational stiffness
/// of its connection to the node (nullopt = rigid, 0 = released) and its rigid end zone.
struct MemberEndSpec {
  std::optional<double> bending, torsion;
  double offset = 0;
};

struct MemberEnds {
  MemberEndSpec a{}, b{};
};

struct Member {
  int a = 0, b = 0;  // node indices
  int section = 0;   // index into Model::sections
  int ends = -1;     // index into Model::member_ends; -1: both ends rigid, no end zones (kept
                     // apart so that the plain members of a large grid stay small)
};

struct Spring {
  int a = 0, b = 0;
  double k = 0;
};

struct Damper {
  int a = 0, b = 0;
  double c = 0;
};

struct MassEntry {
  int node = 0;
  double m = 0, Ix = 0, Iy = 0;
  bool given_as_weight = false;
};

struct Load {
  int node = 0;
  double force = 0;  // positive up
};

struct CushionMaterial {
  std::string name;
  std::optional<double> stress;                // plateau crush stress
  std::optional<double> modulus;               // initial elastic modulus
  std::optional<double> densification_strain;  // strain at which the pad bottoms out
  std::vector<std::pair<double, double>> curve;  // (strain, stress), strains increasing from 0
  std::optional<double> layer{};                 // thickness of one layer: stacks are whole layers (dropgrid design)
};

struct Cushion {
  int node = 0;
  std::optional<double> force;      // constant crush force (report idealisation)
  std::optional<double> area;
  std::optional<double> thickness;
  int material = -1;                // index into Model::cushion_materials, -1 = none
  std::optional<double> stroke;     // crush available before bottoming, as given (pad_stroke() derives the default)
  double gap = 0;                   // clearance to the ground at t = 0
  std::optional<CushionLaw> law;    // overrides Analysis::cushion_law
};

struct Drop {
  bool given = false;
  std::optional<double> height;  // free-fall height
  double velocity = 0;           // vertical velocity of every node at t = 0 (negative = down)
  // Impact attitude (model-format.md, "Drop attitude"): rotations about x and y through the
  // centre of mass in degrees, and their rates in degrees per second; given = the keys exist
  // (a model without them runs exactly as before: core/model/drop_attitude.hpp).
  bool attitude_given = false;
  double attitude_rx = 0, attitude_ry = 0;
  double rate_rx = 0, rate_ry = 0;
};

struct Damping {
  double alpha = 0, beta = 0;     // C = alpha M* + beta K*
  std::optional<double> ratio, f1, f2;  // the form the user gave, if any
};

/// Limits of the settings that can mean a solution (validate() refuses the rest): tolerances above
/// kMaxTolerance give an error as large as the motion itself; more than kMaxHistoryRows rows
/// (t_end / output_interval) is a history of gigabytes; kDefaultMaxSteps stops a run that
/// cannot end in reasonable time (a model far stiffer than intended) unless analysis.max_steps
/// says otherwise.
inline constexpr double kMaxTolerance = 1e-2;
inline constexpr double kMaxHistoryRows = 1e7;
inline constexpr long kDefaultMaxSteps = 1'000'000;

struct Analysis {
  bool given = false;
  double t_end = 0;
  double output_interval = 0;
  Integrator integrator = Integrator::automatic;
  double rtol = 1e-8;
  double atol = 1e-10;
  std::optional<double> h;
  CushionLaw cushion_law = CushionLaw::report;
  long max_steps = kDefaultMaxSteps;  // integrator steps allowed in all (0 = no limit); dropgrid's extension
  NewtonSolver newton_solver = NewtonSolver::automatic;  // dropgrid's extension
  double event_window = 0;  // s; stops this soon after an event join it (dropgrid's extension)
};

struct Model {
  std::string name;
  UnitSystem units = UnitSystem::ips;
  double gravity = 0;

  std::vector<Node> nodes;
  std::vector<Material> materials;
  std::vector<Section> sections;
  std::vector<Member> members;
  std::vector<MemberEnds> member_ends;  // of the members that have releases, joints or offsets
  std::vector<Spring> springs;
  std::vector<Damper> dampers;
  std::vector<MassEntry> masses;
  std::vector<Load> loads;
  std::vector<CushionMaterial> cushion_materials;
  std::vector<Cushion> cushions;
  Drop drop;
  Damping damping;
  Analysis analysis;
  std::vector<int> output_nodes;  // node indices whose results are written
  std::vector<int> output_members;  // member indices whose end forces are written at every row (dropgrid's extension)
  bool output_rotations = false;    // rx_, ry_ of the output nodes at the end of history.csv (dropgrid's extension)

  /// The ends of member m (rigid, no end zones unless given).
  const MemberEnds& ends_of(const Member& m) const;
  /// The ends of member m to change (made where it had none).
  MemberEnds& edit_ends(Member& m);

  /// Internal index of node `id`, or -1.
  int node_index(int id) const;
  /// Rebuilds the id -> index table after `nodes` changed.
  void index_nodes();

 private:
  std::unordered_map<int, int> index_of_id_;
};

/// The crush available to pad `c` before it bottoms: its stroke, or else its thickness times the
/// densification strain of its material (model-format.md, "cushions"); none when neither is given.
std::optional<double> pad_stroke(const Model& model, const Cushion& c);

/// Standard gravity of a unit system (ips: 386.088 in/s², si: 9.80665 m/s²).
double standard_gravity(UnitSystem units);
/// The model's gravity: its own, or else its unit system's standard gravity.
double model_gravity(const Model& model);
const char* unit_system_name(UnitSystem units);
const char* integrator_name(Integrator integrator);
/// The integrator of that name (integrator_name's inverse); nullopt for none.
std::optional<Integrator> integrator_named(std::string_view name);
/// Every integrator's name, for messages: "auto, bdf, adams, erk, rk4 or exact".
inline constexpr const char* kIntegratorNames = "auto, bdf, adams, erk, rk4 or exact";
const char* cushion_law_name(CushionLaw law);
const char* newton_solver_name(NewtonSolver solver);

}  // namespace dropgrid
