#include "core/structure/dense_condensation.hpp"

#include "core/structure/condensed_stiffness.hpp"

namespace dropgrid {

Eigen::MatrixXd dense_condensed_stiffness(const PartitionedMatrix& blocks) {
  Eigen::MatrixXd k11 = Eigen::MatrixXd(blocks.k11);
  if (blocks.n2() == 0) return k11;
  const Eigen::MatrixXd k22 = Eigen::MatrixXd(blocks.k22_lower).selfadjointView<Eigen::Lower>();
  Eigen::LLT<Eigen::MatrixXd> llt(k22);
  if (llt.info() != Eigen::Success) throw SingularMasslessBlock(-1, 0.0);
  const Eigen::MatrixXd x = llt.solve(Eigen::MatrixXd(blocks.k21));
  Eigen::MatrixXd kstar = k11 - Eigen::MatrixXd(blocks.k12) * x;
  return 0.5 * (kstar + kstar.transpose());
}

}  // namespace dropgrid
