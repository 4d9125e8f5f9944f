#include "core/linalg/sparse_cholesky.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"
#include "core/linalg/blas_threads.hpp"
#include "core/linalg/supernodal_solve.hpp"

namespace dropgrid {

Ordering parse_ordering(const std::string& name) {
  if (name == "auto") return Ordering::automatic;
  if (name == "amd") return Ordering::amd;
  if (name == "metis") return Ordering::metis;
  if (name == "nesdis") return Ordering::nesdis;
  throw UsageError("unknown ordering '" + name + "' (expected auto, amd, metis or nesdis)");
}

const char* ordering_name(Ordering ordering) {
  switch (ordering) {
    case Ordering::automatic: return "auto";
    case Ordering::amd: return "amd";
    case Ordering::metis: return "metis";
    case Ordering::nesdis: return "nesdis";
  }
  return "?";
}

struct SparseCholesky::Impl {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  std::string last_error;
  SupernodalView view;  // of `factor` after a successful supernodal factorization

  explicit Impl(Ordering ordering) {
    cholmod_start(&common);
    common.print = 0;  // CHOLMOD never prints; errors are reported through exceptions
    common.error_handler = nullptr;
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.final_ll = 1;  // keep L L' (not L D L')
    common.quick_return_if_not_posdef = 1;
    switch (ordering) {
      case Ordering::automatic: break;
      case Ordering::amd: set_method(CHOLMOD_AMD); break;
      case Ordering::metis: set_method(CHOLMOD_METIS); break;
      case Ordering::nesdis: set_method(CHOLMOD_NESDIS); break;
    }
  }
  void set_method(int method) {
    common.nmethods = 1;
    common.method[0].ordering = method;
    common.postorder = 1;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }

  // Throws on a fatal CHOLMOD status (negative); warnings are the caller's to interpret.
  void check(const char* what) const {
    if (common.status < 0) {
      const char* reason = common.status == CHOLMOD_OUT_OF_MEMORY ? "out of memory"
                           : common.status == CHOLMOD_TOO_LARGE   ? "problem too large"
                           : common.status == CHOLMOD_INVALID     ? "invalid input"
                                                                  : "internal failure";
      throw SolverError(std::string("CHOLMOD ") + what + " failed: " + reason +
                        " (status " + std::to_string(common.status) + ")");
    }
  }
};

namespace {

// A non-owning CHOLMOD view of an Eigen lower-triangular sparse matrix.
cholmod_sparse view_lower(const SparseMatrix& a) {
  if (!a.isCompressed()) throw UsageError("SparseCholesky: matrix must be compressed");
  if (a.rows() != a.cols()) throw UsageError("SparseCholesky: matrix must be square");
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(a.rows());
  s.ncol = static_cast<size_t>(a.cols());
  s.nzmax = static_cast<size_t>(a.nonZeros());
  s.p = const_cast<int*>(a.outerIndexPtr());
  s.i = const_cast<int*>(a.innerIndexPtr());
  s.nz = nullptr;
  s.x = const_cast<double*>(a.valuePtr());
  s.z = nullptr;
  s.stype = -1;  // lower triangle stored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

}  // namespace

SparseCholesky::SparseCholesky(Ordering ordering) : impl_(std::make_unique<Impl>(ordering)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

bool SparseCholesky::analyzed() const { return dense_ || impl_->factor != nullptr; }

void SparseCholesky::analyze(const SparseMatrix& lower) {
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  factorized_ = false;
  n_ = static_cast<int>(lower.rows());
  dense_ = n_ <= kDenseLimit;
  if (dense_) return;
  cholmod_sparse a = view_lower(lower);
  impl_->factor = cholmod_analyze(&a, &impl_->common);
  impl_->check("analysis");
  if (!impl_->factor) throw SolverError("CHOLMOD analysis failed");
}

FactorResult SparseCholesky::factorize(const SparseMatrix& lower) {
  if (!analyzed()) analyze(lower);
  if (lower.rows() != n_) throw UsageError("SparseCholesky: matrix size differs from the analysed one");
  if (dense_) {
    // Column-by-column Cholesky of the small matrix; the first non-positive pivot is reported
    // like CHOLMOD's failed column.
    dense_l_ = Eigen::MatrixXd(lower).triangularView<Eigen::Lower>();
    Eigen::MatrixXd& l = dense_l_;
    for (int j = 0; j < n_; ++j) {
      double d = l(j, j) - l.row(j).head(j).squaredNorm();
      if (!(d > 0)) {
        factorized_ = false;
        return {FactorStatus::not_positive_definite, j};
      }
      d = std::sqrt(d);
      l(j, j) = d;
      for (int i = j + 1; i < n_; ++i) l(i, j) = (l(i, j) - l.row(i).head(j).dot(l.row(j).head(j))) / d;
    }
    // A⁻¹ = L⁻ᵀ L⁻¹, by substitutions on the identity.
    dense_inverse_ = Eigen::MatrixXd::Identity(n_, n_);
    l.triangularView<Eigen::Lower>().solveInPlace(dense_inverse_);
    l.triangularView<Eigen::Lower>().transpose().solveInPlace(dense_inverse_);
    factorized_ = true;
    return {};
  }
  cholmod_sparse a = view_lower(lower);
  {
    // BLAS on one thread: OpenBLAS's threaded dpotrf and updates round differently from its
    // serial ones, so a factor (and every result after it) changed with the thread count
    // (issue 11: every file of a 60 x 60 drop differed from 1 to 2 threads). The threads did not
    // pay on 2 cores: BM_AnalyzeFactor/300 took 583, 580, 693 ms serial against 548, 590,
    // 586 ms threaded, alternating in one run.
    const BlasThreadScope serial_blas(1);
    cholmod_factorize(&a, impl_->factor, &impl_->common);
  }
  impl_->check("factorization");
  FactorResult result;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < static_cast<size_t>(n_)) {
    factorized_ = false;
    result.status = FactorStatus::not_positive_definite;
    const auto* perm = static_cast<const int*>(impl_->factor->Perm);
    const auto k = static_cast<int>(impl_->factor->minor);
    result.column = perm ? perm[k] : k;
    return result;
  }
  factorized_ = true;
  const cholmod_factor* f = impl_->factor;
  if (!f->is_super) throw SolverError("CHOLMOD returned a simplicial factor where a supernodal one was asked for");
  impl_->view = supernodal_view(n_, static_cast<int>(f->nsuper), static_cast<const int*>(f->super), static_cast<const int*>(f->pi),
                                  static_cast<const int*>(f->px), static_cast<const int*>(f->s), static_cast<const double*>(f->x),
                                  static_cast<const int*>(f->Perm));
  return result;
}

void SparseCholesky::solve(const double* b, double* x, int ncols) {
  if (!factorized_) throw UsageError("SparseCholesky::solve before a successful factorize");
  if (n_ == 0) return;
  if (dense_) {
    // x = A⁻¹ b with the inverse formed at factorization: for a matrix this small a product
    // beats substitutions, whose chains of dependent operations leave the FPU idle.
    const Eigen::Map<const Eigen::MatrixXd> bm(b, n_, ncols);
    Eigen::Map<Eigen::MatrixXd> xm(x, n_, ncols);
    if (x == b) {
      dense_work_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(ncols));  // keeps its capacity
      Eigen::Map<Eigen::MatrixXd> work(dense_work_.data(), n_, ncols);
      work.noalias() = dense_inverse_ * bm;
      xm = work;
    } else {
      xm.noalias() = dense_inverse_ * bm;
    }
    return;
  }
  // The factor is supernodal (common.supernodal; factorize checks): dropgrid's own solves.
  if (x != b) std::memcpy(x, b, sizeof(double) * static_cast<std::size_t>(n_) * static_cast<std::size_t>(ncols));
  supernodal_solve(impl_->view, x, ncols, solve_work_);
}

Vector SparseCholesky::solve(const Vector& b) {
  Vector x(b.size());
  solve(b.data(), x.data(), 1);
  return x;
}

PivotReport SparseCholesky::pivot_report(const SparseMatrix& lower) const {
  PivotReport report;
  if (dense_) {
    if (!factorized_) return report;
    for (int j = 0; j < n_; ++j) {
      const double ajj = lower.coeff(j, j);
      const double ratio = ajj > 0 ? dense_l_(j, j) * dense_l_(j, j) / ajj : 0.0;
      if (report.column < 0 || ratio < report.min_ratio) report = {ratio, j};
    }
    return report;
  }
  const cholmod_factor* f = impl_->factor;
  if (!factorized_ || !f) return report;
  const auto* perm = static_cast<const int*>(f->Perm);
  const auto* lx = static_cast<const double*>(f->x);
  auto diag_of_a = [&](int col) {
    // The diagonal is the first stored entry of a lower-triangular column when present.
    const int p = lower.outerIndexPtr()[col];
    return (p < lower.outerIndexPtr()[col + 1] && lower.innerIndexPtr()[p] == col) ? lower.valuePtr()[p] : 0.0;
  };
  auto consider = [&](int j, double ljj) {
    const int col = perm ? perm[j] : j;
    const double ajj = diag_of_a(col);
    const double ratio = ajj > 0 ? ljj * ljj / ajj : 0.0;
    if (report.column < 0 || ratio < report.min_ratio) report = {ratio, col};
  };
  if (f->is_super) {
    const auto* super = static_cast<const int*>(f->super);
    const auto* pi = static_cast<const int*>(f->pi);
    const auto* px = static_cast<const int*>(f->px);
    for (size_t s = 0; s < f->nsuper; ++s) {
      const int k1 = super[s], k2 = super[s + 1];
      const int nsrow = pi[s + 1] - pi[s];
      for (int j = k1; j < k2; ++j) consider(j, lx[px[s] + (j - k1) + static_cast<std::ptrdiff_t>(j - k1) * nsrow]);
    }
  } else {
    const auto* p = static_cast<const int*>(f->p);
    for (int j = 0; j < n_; ++j) consider(j, lx[p[j]]);
  }
  return report;
}

std::size_t SparseCholesky::factor_nonzeros() const {
  if (dense_) return static_cast<std::size_t>(n_) * (n_ + 1) / 2;
  const cholmod_factor* f = impl_->factor;
  if (!f) return 0;
  return f->is_super ? f->xsize : f->nzmax;
}

double SparseCholesky::factor_flops() const { return impl_->common.fl; }

std::size_t SparseCholesky::factor_bytes() const {
  if (dense_) return static_cast<std::size_t>(n_) * n_ * sizeof(double);
  const cholmod_factor* f = impl_->factor;
  if (!f) return 0;
  if (f->is_super) return f->xsize * sizeof(double) + f->ssize * sizeof(int);
  return f->nzmax * (sizeof(double) + sizeof(int));
}

std::string SparseCholesky::ordering_used() const {
  if (dense_) return "dense";
  const cholmod_factor* f = impl_->factor;
  if (!f) return "none";
  switch (f->ordering) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "amd";
    case CHOLMOD_METIS: return "metis";
    case CHOLMOD_NESDIS: return "nesdis";
    case CHOLMOD_COLAMD: return "colamd";
    case CHOLMOD_POSTORDERED: return "postordered";
    default: return "other";
  }
}

}  // namespace dropgrid
