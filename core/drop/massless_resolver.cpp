// The resolver of the pads on massless nodes (DropProblem, see drop_problem.hpp): at t = 0 and
// after every root, the pieces of all their laws that the static problem of the massless DOFs
// lies on, and the states those pieces commit. How the contract is read for them:
// docs/model-format-extensions.md ("dropgrid run").
#include <algorithm>
#include <cmath>
#include <string>

#include "core/drop/drop_problem.hpp"  // the class whose resolver this is
#include "core/error.hpp"

namespace dropgrid {

void DropProblem::factor_pieces() {
  if (massless_pads_.empty()) return;
  bool changed = false, stiff = false;
  for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
    const double s = piece_[static_cast<std::size_t>(massless_pads_[j])].second;
    if (s != factored_s_[j]) changed = true;
    if (s != 0) stiff = true;
  }
  if (stiff != pads_stiffen_) ++massless_factor_version_;
  pads_stiffen_ = stiff;
  // Without pad stiffness K22' is K22 itself: its factor serves (massless_factor()).
  if (!stiff || (!changed && k22p_factor_.factorized())) return;
  SparseMatrix k = cs_->blocks().k22_lower;
  for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    factored_s_[j] = piece_[p].second;
    k.coeffRef(pad_eq_[p] - n1_, pad_eq_[p] - n1_) += piece_[p].second;
  }
  if (!k22p_factor_.analyzed()) k22p_factor_.analyze(k);
  ++massless_factor_version_;
  if (!k22p_factor_.factorize(k).ok()) {
    pads_stiffen_ = false;  // leave a usable factor (K22's) behind for the final report
    throw SolverError("the massless DOFs with their pads are not positive definite");
  }
}

double DropProblem::massless_compression(std::size_t j, const Vector& q2) const {
  const auto p = static_cast<std::size_t>(massless_pads_[j]);
  return pads_[p].compression(q2(pad_eq_[p] - n1_));
}

void DropProblem::pieces_at(const Vector& q2, const std::vector<double>& delta0, std::vector<int>& ids) {
  for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    const LawPiece piece = pads_[p].jump_piece(delta0[j], massless_compression(j, q2));
    piece_[p] = {piece.a, piece.s};
    ids[j] = piece.id;
  }
}

bool DropProblem::on_pieces(const Vector& q2, const std::vector<double>& delta0, const std::vector<int>& ids) const {
  // Where the solution lies on the border of two pieces (to contact_tol_), both give the same
  // force there: the one it was solved with is kept.
  for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    const double delta = massless_compression(j, q2);
    const LawPiece piece = pads_[p].jump_piece(delta0[j], delta);
    if (piece.id == ids[j]) continue;
    const auto [a, s] = piece_[p];
    if (std::abs(a + s * delta - (piece.a + piece.s * delta)) > std::max(s, piece.s) * contact_tol_) return false;
  }
  return true;
}

void DropProblem::solve_pieces(const double* q, const Vector& start, const std::vector<double>& delta0) {
  // Semi-smooth Newton on K22 q2 = f2(q2) - K21 q with each pad's piecewise-linear law: take the
  // pieces at the current trial, solve with them, stop when the solution lies on the same pieces.
  std::vector<std::vector<int>> seen;
  std::vector<int> ids(massless_pads_.size());
  pieces_at(start, delta0, ids);
  for (;;) {
    seen.push_back(ids);
    factor_pieces();
    total_force(q, f_);
    massless(q, nullptr, f_, false);
    if (on_pieces(q2_, delta0, ids)) return;  // q2_ was solved with the pieces in piece_
    pieces_at(q2_, delta0, ids);
    if (std::find(seen.begin(), seen.end(), ids) != seen.end()) break;  // a cycle: restricted steps
  }
  // Newton can cycle where it steps over a piece (from no force past a short elastic line onto
  // the envelope and back). Restricted steps cannot: from a point x on its pieces, the solution
  // x' of those pieces is approached only up to the first border any pad meets on the way, where
  // that pad takes the next piece. The problem is linear on the way, so its residual falls by
  // the fraction of the step taken: it never comes back, and the pieces are finite.
  Vector x = start;
  pieces_at(x, delta0, ids);
  const std::size_t max_steps = 64 * massless_pads_.size() + 64;
  for (std::size_t step = 0; step < max_steps; ++step) {
    factor_pieces();
    total_force(q, f_);
    massless(q, nullptr, f_, false);
    if (on_pieces(q2_, delta0, ids)) return;
    const Vector d = q2_ - x;
    // The first border on x + alpha d, alpha in (0, 1], by bisection on each pad's piece id.
    double alpha = 1;
    for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
      const auto p = static_cast<std::size_t>(massless_pads_[j]);
      const int e2 = pad_eq_[p] - n1_;
      auto id_at = [&](double a) { return pads_[p].jump_piece(delta0[j], pads_[p].compression(x(e2) + a * d(e2))).id; };
      if (id_at(alpha) == ids[j]) continue;
      double lo = 0, hi = alpha;
      for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) ((id_at(0.5 * (lo + hi)) == ids[j]) ? lo : hi) = 0.5 * (lo + hi);
      alpha = hi;
    }
    x += alpha * d;
    pieces_at(x, delta0, ids);
  }
  std::string names;
  for (int p : massless_pads_) names += (names.empty() ? "" : ", ") + std::to_string(pads_[static_cast<std::size_t>(p)].node_id());
  throw SolverError("the pads on massless nodes " + names + " find no consistent state together; give these nodes mass");
}

void DropProblem::orient_pieces(const double* q, const double* v, const std::vector<double>& delta0) {
  // A pad whose static solution lies on a border of its law (at its contact point, where the
  // elastic line meets the envelope) goes on with the piece ahead of its node's motion; the
  // motion depends on the pieces (v2 = -K22'^-1 K21 v), so they are chosen until they agree.
  // Both pieces give the same force at the border, so q2 stays.
  const double probe = 10 * contact_tol_;
  for (std::size_t round = 0; round <= 2 * massless_pads_.size() + 2; ++round) {
    total_force(q, f_);
    massless(q, v, f_, true);
    bool changed = false;
    for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
      const auto p = static_cast<std::size_t>(massless_pads_[j]);
      const double delta = massless_compression(j, q2_), rate = -v2_(pad_eq_[p] - n1_);
      const CushionPad& pad = pads_[p];
      if (rate == 0 || pad.jump_piece(delta0[j], delta - probe).id == pad.jump_piece(delta0[j], delta + probe).id) continue;
      const LawPiece ahead = pad.jump_piece(delta0[j], delta + (rate > 0 ? probe : -probe));
      if (ahead.a == piece_[p].first && ahead.s == piece_[p].second) continue;
      piece_[p] = {ahead.a, ahead.s};
      changed = true;
    }
    if (!changed) return;
    factor_pieces();
  }
}

void DropProblem::book_round_work(const std::vector<char>& stepped, const std::vector<double>& integral,
                                  const std::vector<double>& trapezoid) {
  // One round of a jump goes from the equilibrium of the laws before it to that of the jump laws.
  // On the quasi-static path between them (the step of the laws that changed, ramped) every pad
  // whose law did not step follows its jump law, a function of its compression alone: its work
  // is that law's integral, whatever the path. The pads whose law stepped take the rest of the
  // round's work, which the contract's ½(F- + F+) dw summed over the pads gives exactly (the
  // strain energy is quadratic and both ends are equilibria), shared in proportion to their
  // own ½(F- + F+) dw. Where every pad stays on one piece this is ½(F- + F+) dw for each.
  double total = 0, others = 0, steppers = 0;
  int count = 0;
  for (std::size_t j = 0; j < stepped.size(); ++j) {
    total += trapezoid[j];
    if (stepped[j]) {
      steppers += trapezoid[j];
      ++count;
    } else {
      others += integral[j];
    }
  }
  for (std::size_t j = 0; j < stepped.size(); ++j) {
    double w = trapezoid[j];  // no law stepped: nothing to ramp, the contract's formula
    if (count > 0) w = !stepped[j] ? integral[j] : steppers != 0 ? trapezoid[j] / steppers * (total - others) : (total - others) / count;
    jump_work_[static_cast<std::size_t>(massless_pads_[j])] += w;
  }
}

void DropProblem::resolve_massless(double t, const double* q, const double* v, const Vector& q2_from, const Vector* a2,
                                   const std::vector<double>* f_from, std::vector<PadEvent>& events) {
  jump_work_.assign(pads_.size(), 0.0);
  if (massless_pads_.empty()) return;
  const std::size_t n = massless_pads_.size();
  std::vector<double> delta0(n), f_start(n), integral(n), trapezoid(n);
  std::vector<char> stepped(n);
  for (std::size_t j = 0; j < n; ++j) {
    delta0[j] = massless_compression(j, q2_from);
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    f_start[j] = f_from ? (*f_from)[p] : pads_[p].force(delta0[j]);
  }
  Vector start = q2_from;
  // Each round commits only forward changes of a state machine (contact, crushing, unloading,
  // separation, stop), so the rounds end; the bound guards against a law that would not.
  const std::size_t max_rounds = 4 * massless_pads_.size() + 4;
  for (std::size_t round = 0;; ++round) {
    if (round == max_rounds)
      throw SolverError("the pads on massless nodes find no consistent state at t = " + std::to_string(t));
    solve_pieces(q, start, delta0);
    orient_pieces(q, v, delta0);
    bool law_changed = false;
    // One report pad comes into contact a round. Its crush force steps onto the static problem
    // and moves every massless node; each other one is judged again on the next round with its
    // own pad still free and that force on (as a load that lifts a node makes its pad wait,
    // case_152). Judged together, two pads whose forces lift each other's nodes would both act,
    // though each node, with its own pad free, is off the ground (seed 3771). Which goes first
    // is the model's order.
    bool report_contact = false;
    for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
      const auto p = static_cast<std::size_t>(massless_pads_[j]);
      CushionPad& pad = pads_[p];
      const int e2 = pad_eq_[p] - n1_;
      const double delta = massless_compression(j, q2_), vn = v2_(e2);
      // This round's jump, before its commit: the pad's jump law, where it starts, and its work.
      const LawPiece at_start = pad.jump_piece(delta0[j], delta0[j]);
      const double law_start = at_start.a + at_start.s * delta0[j];
      stepped[j] = std::abs(law_start - f_start[j]) > 1e-12 * std::max({std::abs(law_start), std::abs(f_start[j]), 1e-300});
      const double f_end = piece_[p].first + piece_[p].second * delta;
      trapezoid[j] = 0.5 * (f_start[j] + f_end) * (delta - delta0[j]);
      integral[j] = pad.jump_work(delta0[j], delta);
      f_start[j] = f_end;  // the next round starts from this equilibrium
      CushionPad::Change change;
      if (pad.state() == PadState::free && pad.law() == CushionLaw::report) {
        // A node on its pad (or pushed into it by the jump) that moves into it: contact. At rest
        // the acceleration decides, as for a massed node.
        const bool into = vn < 0 || (vn == 0 && a2 && (*a2)(e2) < 0);
        if (!report_contact && (delta > contact_tol_ || (delta >= -contact_tol_ && into))) {
          change = pad.contact(t, delta, vn);
          report_contact = change.has_value();
        }
      } else {
        const double moving = vn != 0 || !a2 ? vn : (*a2)(e2);
        change = pad.settle_after_jump(t, delta0[j], delta, moving, contact_tol_);
      }
      if (change) {
        events.push_back({t, pad.node_id(), change->first, change->second});
        law_changed = true;
      }
      delta0[j] = delta;
    }
    book_round_work(stepped, integral, trapezoid);
    if (!law_changed) break;
    start = q2_;  // the next round's jump begins where this one ended
  }
  // The pieces the integration goes on with: each committed state's own piece where it stands.
  // They give the forces of the last round's pieces there, so q2 stays (to rounding); what it
  // moves is booked as one more round, between two equilibria.
  for (std::size_t j = 0; j < massless_pads_.size(); ++j) {
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    piece_[p] = pads_[p].affine();
  }
  factor_pieces();
  total_force(q, f_);
  massless(q, v, f_, true);
  for (std::size_t j = 0; j < n; ++j) {
    const auto p = static_cast<std::size_t>(massless_pads_[j]);
    const double delta = massless_compression(j, q2_);
    jump_work_[p] += 0.5 * (f_start[j] + piece_[p].first + piece_[p].second * delta) * (delta - delta0[j]);
  }
}

}  // namespace dropgrid
