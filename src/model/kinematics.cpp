#include "model/kinematics.h"

#include <Eigen/Dense>

namespace tilth::model {

std::vector<Iso3> link_poses(const Machine& m, const Iso3& root, const std::vector<double>& q) {
  std::vector<Iso3> pose(m.links.size(), Iso3::Identity());
  pose[m.root] = root;
  for (int ji : m.joint_order) {
    const Joint& j = m.joints[ji];
    Iso3 motion = Iso3::Identity();
    double qi = ji < static_cast<int>(q.size()) ? q[ji] : 0.0;
    if (j.is_angular())
      motion.linear() = Eigen::AngleAxisd(qi, j.axis).toRotationMatrix();
    else if (j.type == Joint::Type::kPrismatic)
      motion.translation() = j.axis * qi;
    pose[j.child] = pose[j.parent] * j.origin * motion;
  }
  return pose;
}

namespace {

Eigen::VectorXd loop_residual(const Machine& m, const std::vector<double>& q,
                              const std::vector<std::pair<LinkPoint, LinkPoint>>& loops) {
  std::vector<Iso3> pose = link_poses(m, Iso3::Identity(), q);
  Eigen::VectorXd r(3 * loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto& [a, b] = loops[i];
    r.segment<3>(static_cast<Eigen::Index>(3 * i)) =
        pose[a.link] * a.point - pose[b.link] * b.point;
  }
  return r;
}

}  // namespace

std::vector<double> loop_consistent_velocities(
    const Machine& m, const std::vector<double>& q,
    const std::vector<std::pair<LinkPoint, LinkPoint>>& loops, const std::vector<bool>& known,
    const std::vector<double>& known_qdot) {
  const std::size_t nj = m.joints.size();
  std::vector<double> qdot(nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j)
    if (known[j]) qdot[j] = known_qdot[j];
  if (loops.empty()) return qdot;

  // Why central differences: second-order accurate, and 1e-6 rad keeps round-off small.
  const double h = 1e-6;
  Eigen::MatrixXd J(3 * loops.size(), nj);
  for (std::size_t j = 0; j < nj; ++j) {
    std::vector<double> qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    J.col(static_cast<Eigen::Index>(j)) =
        (loop_residual(m, qp, loops) - loop_residual(m, qm, loops)) / (2 * h);
  }
  std::vector<Eigen::Index> free;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(J.rows());
  for (std::size_t j = 0; j < nj; ++j) {
    if (known[j] || !m.joints[j].moves())
      rhs -= J.col(static_cast<Eigen::Index>(j)) * qdot[j];
    else
      free.push_back(static_cast<Eigen::Index>(j));
  }
  if (free.empty()) return qdot;
  Eigen::MatrixXd Jf(J.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k)
    Jf.col(static_cast<Eigen::Index>(k)) = J.col(free[k]);
  Eigen::VectorXd x = Jf.completeOrthogonalDecomposition().solve(rhs);
  for (std::size_t k = 0; k < free.size(); ++k) qdot[free[k]] = x[static_cast<Eigen::Index>(k)];
  return qdot;
}

}  // namespace tilth::model
