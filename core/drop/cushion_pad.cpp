#include "core/drop/cushion_pad.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double CrushForce::operator()(double delta) const {
  if (curve.empty()) return constant + (bottom_slope > 0 && delta > stroke ? bottom_slope * (delta - stroke) : 0.0);
  const double strain = std::max(0.0, delta / thickness);
  std::size_t k = 1;
  while (k + 1 < curve.size() && strain > curve[k].first) ++k;
  const auto [e0, s0] = curve[k - 1];
  const auto [e1, s1] = curve[k];
  return area * (s0 + (s1 - s0) * (strain - e0) / (e1 - e0));
}

double CrushForce::slope(double delta) const {
  if (curve.empty()) return bottom_slope > 0 && delta >= stroke ? bottom_slope : 0.0;
  const double strain = std::max(0.0, delta / thickness);
  std::size_t k = 1;
  while (k + 1 < curve.size() && strain >= curve[k].first) ++k;
  const auto [e0, s0] = curve[k - 1];
  const auto [e1, s1] = curve[k];
  return area / thickness * (s1 - s0) / (e1 - e0);
}

double CrushForce::next_break(double delta) const {
  if (curve.empty()) return bottom_slope > 0 && delta < stroke ? stroke : kInf;
  for (std::size_t k = 1; k + 1 < curve.size(); ++k)
    if (curve[k].first * thickness > delta) return curve[k].first * thickness;
  return kInf;
}

CushionPad::CushionPad(const Model& model, int index) {
  const Cushion& c = model.cushions[static_cast<std::size_t>(index)];
  node_ = c.node;
  node_id_ = model.nodes[static_cast<std::size_t>(c.node)].id;
  law_ = c.law.value_or(model.analysis.cushion_law);
  gap_ = c.gap;
  stroke_ = pad_stroke(model, c);
  if (c.force) {
    envelope_.constant = *c.force;
  } else {
    const CushionMaterial& m = model.cushion_materials[static_cast<std::size_t>(c.material)];
    envelope_.area = *c.area;
    envelope_.thickness = *c.thickness;
    if (!m.curve.empty())
      envelope_.curve = m.curve;
    else
      envelope_.constant = *m.stress * *c.area;
    if (law_ == CushionLaw::elastic_plastic) {
      k_ = ke_ = *m.modulus * *c.area / *c.thickness;
      if (m.curve.empty() && stroke_) {  // plateau, stiffening past the stroke
        envelope_.stroke = *stroke_;
        envelope_.bottom_slope = k_;
      }
    }
  }
}

double CushionPad::crush(double w) const {
  switch (state_) {
    case PadState::free: return (law_ == CushionLaw::elastic_plastic ? c_ : 0.0) + 0.0;
    case PadState::off: return frozen_crush_ + 0.0;  // + 0.0: never print -0
    default: return compression(w) + 0.0;
  }
}

double CushionPad::stored_energy(double delta) const {
  if (law_ == CushionLaw::report) return 0.0;
  const double f = force(delta);
  if (on_elastic_line()) return f > 0 ? 0.5 * f * f / ke_ : 0.0;
  if (on_envelope()) return 0.5 * f * f / std::max(k_, envelope_.slope(delta));
  return 0.0;
}

double CushionPad::force(double delta) const {
  if (on_envelope()) return envelope_(delta);
  if (on_elastic_line()) return std::max(0.0, ke_ * (delta - c_));
  return 0.0;
}

double CushionPad::tangent(double delta) const {
  if (on_envelope()) return law_ == CushionLaw::report ? 0.0 : envelope_.slope(delta);
  if (on_elastic_line()) return ke_;
  return 0.0;
}

std::pair<double, double> CushionPad::affine(double delta) const {
  if (on_elastic_line()) return {-ke_ * c_, ke_};
  if (on_envelope()) {
    const double slope = law_ == CushionLaw::report ? 0.0 : envelope_.slope(delta);
    return {envelope_(delta) - slope * delta, slope};
  }
  return {0.0, 0.0};
}

bool CushionPad::softening() const {
  for (std::size_t k = 1; k < envelope_.curve.size(); ++k)
    if (envelope_.curve[k].second < envelope_.curve[k - 1].second) return true;
  return false;
}

std::array<PadRoot, CushionPad::kRootsPerPad> CushionPad::watched() const {
  using R = PadRoot;
  const R bottoming = stroke_ && !bottomed_ ? R::bottoming : R::none;
  if (state_ == PadState::free) return {R::contact, R::none, R::none};
  if (law_ == CushionLaw::report) {
    if (on_envelope()) return {R::stop, bottoming, R::none};
    return {R::none, R::none, R::none};  // off: the report's pad is done
  }
  if (on_elastic_line()) return {R::yield, R::separation, stop_time_ ? R::none : R::elastic_stop};
  if (on_envelope()) return {R::unload, bottoming, R::envelope_break};
  return {R::none, R::none, R::none};
}

double CushionPad::root_function(PadRoot r, double delta, double v) const {
  switch (r) {
    case PadRoot::none: return 1.0;
    case PadRoot::contact: return law_ == CushionLaw::report ? delta : delta - c_;
    case PadRoot::stop:
    case PadRoot::unload:
    case PadRoot::elastic_stop: return v;  // the node's velocity rises through 0
    case PadRoot::bottoming: return delta - *stroke_;
    case PadRoot::yield:
      // The elastic line's force rising to the envelope, while the pad is loaded (the node moving
      // down, v < 0): yielding is a loading event. Where the line lies on the envelope (it left a
      // branch at least as steep as k, ke = that slope) the difference is rounding, and without
      // the second term it would put a pad that is unloading straight back onto the envelope,
      // pushing while its node rises. Only the sign of -v matters.
      return std::min(ke_ * (delta - c_) - envelope_(delta), -v);
    case PadRoot::separation: return c_ - delta;  // F reaches 0
    case PadRoot::envelope_break: {
      // Where the envelope turns steeper than the elastic line, the pad follows the line; on a
      // massless node every change of slope is a root.
      const double b = envelope_.next_break(delta);
      return std::isfinite(b) && (track_breaks_ || envelope_.slope(b) > ke_) ? delta - b : 1.0;
    }
  }
  return 1.0;
}

void CushionPad::roots(double w, double v, double* g) const {
  const double delta = compression(w);
  const auto table = watched();
  for (int s = 0; s < kRootsPerPad; ++s) g[s] = root_function(table[static_cast<std::size_t>(s)], delta, v);
}

void CushionPad::settle(double delta) {
  if (on_elastic_line() && envelope_(delta) <= ke_ * (delta - c_) && envelope_.slope(delta) < ke_) state_ = envelope_state();
}

CushionPad::Change CushionPad::start(double w, double v, double a) {
  const double delta = compression(w);
  // Clear of the ground, or touching it and leaving it (at rest: accelerating away from it). A
  // node at rest that accelerates into the pad is in contact: its contact root, exactly 0 at
  // t = 0, would never be seen rising through 0.
  if (delta < 0 || (delta == 0 && (v > 0 || (v == 0 && a >= 0)))) return std::nullopt;
  const PadState from = state_;
  contacted_ = true;
  if (law_ == CushionLaw::report) {
    state_ = v < 0 ? PadState::crushing : PadState::off;  // at rest: not moving down, so it does nothing
    frozen_crush_ = delta;
  } else {
    state_ = PadState::elastic;
    settle(delta);
  }
  return std::make_pair(from, state_);
}

CushionPad::Change CushionPad::on_root(int slot, double t, double w, double v) {
  return apply(watched()[static_cast<std::size_t>(slot)], t, compression(w), v);
}

CushionPad::Change CushionPad::apply(PadRoot r, double t, double delta, double v) {
  const PadState from = state_;
  switch (r) {
    case PadRoot::none: return std::nullopt;
    case PadRoot::contact:
      if (law_ == CushionLaw::report) {
        state_ = v < 0 ? PadState::crushing : PadState::off;  // a graze at v = 0 is over at once
        frozen_crush_ = delta;
      } else {
        state_ = contacted_ ? PadState::unloaded : PadState::elastic;
        settle(delta);
      }
      contacted_ = true;
      break;
    case PadRoot::stop:
      state_ = PadState::off;
      frozen_crush_ = delta;
      if (!stop_time_) stop_time_ = t;
      break;
    case PadRoot::bottoming:
      bottomed_ = true;
      state_ = PadState::bottomed;
      break;
    case PadRoot::yield: state_ = envelope_state(); break;
    case PadRoot::separation: state_ = PadState::free; break;
    case PadRoot::elastic_stop:
      if (!stop_time_) stop_time_ = t;  // the node stopped on the elastic line: no state change
      return std::nullopt;
    case PadRoot::unload: {  // along a new elastic line through the current point
      if (!stop_time_) stop_time_ = t;
      const double f = envelope_(delta);
      ke_ = std::max(k_, envelope_.slope(delta));
      c_ = delta - f / ke_;
      state_ = PadState::unloaded;
      break;
    }
    case PadRoot::envelope_break:
      if (!(envelope_.slope(delta) > ke_)) return std::nullopt;  // a change of slope only (massless node: the caller refactors)
      c_ = delta - envelope_(delta) / ke_;  // steeper than the elastic line: keep to the line
      state_ = PadState::unloaded;
      break;
  }
  if (state_ == from) return std::nullopt;
  return std::make_pair(from, state_);
}

}  // namespace dropgrid
