#include "core/cushion_pad.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace dropgrid {

const char* pad_state_name(PadState s) {
  switch (s) {
    case PadState::free: return "free";
    case PadState::elastic: return "elastic";
    case PadState::crushing: return "crushing";
    case PadState::unloaded: return "unloaded";
    case PadState::bottomed: return "bottomed";
    case PadState::off: return "off";
  }
  return "?";
}

double CrushForce::operator()(double delta) const {
  if (curve.empty()) return constant;
  const double strain = std::max(0.0, delta / thickness);
  // Find the segment; the last one is extended beyond the curve's end.
  std::size_t k = 1;
  while (k + 1 < curve.size() && strain > curve[k].first) ++k;
  const auto [e0, s0] = curve[k - 1];
  const auto [e1, s1] = curve[k];
  return area * (s0 + (s1 - s0) * (strain - e0) / (e1 - e0));
}

CushionPad::CushionPad(const Model& model, int index) {
  const Cushion& c = model.cushions[static_cast<std::size_t>(index)];
  const std::string key = "cushions[" + std::to_string(index) + "]";
  node_ = c.node;
  node_id_ = model.nodes[static_cast<std::size_t>(c.node)].id;
  gap_ = c.gap;
  stroke_ = c.stroke;
  if (c.law.value_or(model.analysis.cushion_law) != CushionLaw::report)
    throw ModelError(key + ".law", "law elastic_plastic is not implemented yet in this version; use report");
  if (c.force) {
    crush_.constant = *c.force;
  } else {
    const CushionMaterial& m = model.cushion_materials[static_cast<std::size_t>(c.material)];
    crush_.area = *c.area;
    crush_.thickness = *c.thickness;
    if (!m.curve.empty())
      crush_.curve = m.curve;
    else
      crush_.constant = *m.stress * *c.area;
  }
}

double CushionPad::crush(double w) const {
  switch (state_) {
    case PadState::free: return 0.0;
    case PadState::off: return frozen_crush_ + 0.0;  // + 0.0: never print -0
    default: return compression(w) + 0.0;
  }
}

double CushionPad::force(double delta) const {
  return (state_ == PadState::crushing || state_ == PadState::bottomed) ? crush_(delta) : 0.0;
}

void CushionPad::roots(double w, double v, double* g) const {
  const double delta = compression(w);
  g[0] = g[1] = 1.0;
  switch (state_) {
    case PadState::free: g[0] = delta; break;  // contact: delta rises through 0
    case PadState::crushing:
    case PadState::bottomed:
      g[0] = v;  // stop: the node's velocity rises through 0
      if (stroke_ && !bottomed_) g[1] = delta - *stroke_;
      break;
    default: break;
  }
}

std::optional<std::pair<PadState, PadState>> CushionPad::start(double w, double v) {
  if (compression(w) < 0) return std::nullopt;  // clear of the ground
  const PadState from = state_;
  state_ = v < 0 ? PadState::crushing : PadState::off;
  frozen_crush_ = compression(w);
  return std::make_pair(from, state_);
}

std::optional<std::pair<PadState, PadState>> CushionPad::on_root(int slot, double w, double v) {
  const PadState from = state_;
  if (slot == 0) {
    if (state_ == PadState::free) {
      state_ = v < 0 ? PadState::crushing : PadState::off;
      frozen_crush_ = compression(w);
    } else if (state_ == PadState::crushing || state_ == PadState::bottomed) {
      state_ = PadState::off;
      frozen_crush_ = compression(w);
    } else {
      return std::nullopt;
    }
  } else {
    if (bottomed_ || !(state_ == PadState::crushing)) return std::nullopt;
    bottomed_ = true;
    state_ = PadState::bottomed;
  }
  return std::make_pair(from, state_);
}

}  // namespace dropgrid
