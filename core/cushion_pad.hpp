// CushionPad: one crushable pad between a node and the rigid ground, as a small state machine.
//
// The pad's compression is delta = -(w + gap) (positive when squeezed). Law `report`
// (TR 70-55-AD): from contact the pad pushes up with its crush force while the node moves down;
// the first time the node's velocity reaches zero the force vanishes for good. Reaching the
// stroke only marks the pad `bottomed`.
//
// Every state change is a root of a root function that rises through zero, so the integrator's
// root-finding (direction +1) finds it exactly. Each pad owns kRootsPerPad root slots; a slot
// that cannot fire returns 1.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"

namespace dropgrid {

enum class PadState { free, elastic, crushing, unloaded, bottomed, off };
const char* pad_state_name(PadState s);

/// Crush force as a function of compression: a constant, or area x curve(delta / thickness).
struct CrushForce {
  double constant = 0;                           // used when curve is empty
  std::vector<std::pair<double, double>> curve;  // (strain, stress), piecewise linear, last segment extended
  double area = 0, thickness = 0;
  double operator()(double delta) const;
  bool is_constant() const { return curve.empty(); }
};

class CushionPad {
 public:
  static constexpr int kRootsPerPad = 2;

  /// Builds pad `index` of the model (law report only, for now).
  CushionPad(const Model& model, int index);

  int node() const { return node_; }
  int node_id() const { return node_id_; }
  PadState state() const { return state_; }
  bool bottomed() const { return bottomed_; }
  double gap() const { return gap_; }

  double compression(double w) const { return -(w + gap_); }
  /// Current compression for the history: delta in contact, frozen after a stop, 0 before contact.
  double crush(double w) const;
  /// Upward force on the node for compression delta in the current state.
  double force(double delta) const;
  /// Root functions for node displacement w and velocity v.
  void roots(double w, double v, double* g) const;

  /// State at t = 0 from the initial displacement and velocity; returns the change, if any.
  std::optional<std::pair<PadState, PadState>> start(double w, double v);
  /// Applies the change signalled by root slot `slot` at (w, v); returns it.
  std::optional<std::pair<PadState, PadState>> on_root(int slot, double w, double v);

 private:
  int node_, node_id_;
  double gap_;
  std::optional<double> stroke_;
  CrushForce crush_;
  PadState state_ = PadState::free;
  double frozen_crush_ = 0;
  bool bottomed_ = false;
};

}  // namespace dropgrid
