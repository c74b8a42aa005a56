#include "ibmfem/core/solid/constraints.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "ibmfem/core/solid/loads.h"

namespace ibmfem {
namespace solid {

void Constraints::fixNode(int node) {
  if (node < 0) throw std::invalid_argument("Constraints.fixNode: negative node index");
  auto it = std::lower_bound(fixed_nodes_.begin(), fixed_nodes_.end(), node);
  if (it == fixed_nodes_.end() || *it != node) fixed_nodes_.insert(it, node);
}

int Constraints::fixNearest(const Mesh& mesh, const Vec2& p, double max_distance) {
  const int n = nearestNode(mesh, p);
  const double d = (mesh.nodes[n] - p).norm();
  if (d > max_distance)
    throw std::invalid_argument("Constraints.fixNearest: nearest node " + std::to_string(n) + " is " +
                                std::to_string(d) + " m from the requested point (limit " +
                                std::to_string(max_distance) + " m); embed the point in the mesh");
  fixNode(n);
  return n;
}

int Constraints::fixBox(const Mesh& mesh, const Vec2& lo, const Vec2& hi) {
  int count = 0;
  for (int i = 0; i < mesh.numNodes(); ++i) {
    const Vec2& p = mesh.nodes[i];
    if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y()) fixNode(i), ++count;
  }
  return count;
}

int Constraints::fixSegment(const Mesh& mesh, const Vec2& a, const Vec2& b, double tolerance) {
  int count = 0;
  for (const Edge& e : edgesOnSegment(mesh, a, b, tolerance)) fixNode(e[0]), fixNode(e[1]), count += 1;
  if (count == 0) throw std::invalid_argument("Constraints.fixSegment: no boundary edge on the segment");
  return count + 1;
}

DofMap::DofMap(int num_nodes, const Constraints& constraints) : reduced_of_(2 * num_nodes, 0) {
  for (int n : constraints.fixedNodes()) {
    if (n >= num_nodes) throw std::invalid_argument("DofMap: fixed node " + std::to_string(n) + " not in mesh");
    reduced_of_[2 * n] = reduced_of_[2 * n + 1] = -1;
  }
  for (int i = 0; i < 2 * num_nodes; ++i)
    if (reduced_of_[i] == 0) reduced_of_[i] = static_cast<int>(free_.size()), free_.push_back(i);
}

Eigen::VectorXd DofMap::restrict(const Eigen::VectorXd& full) const {
  Eigen::VectorXd r(numFree());
  for (int k = 0; k < numFree(); ++k) r[k] = full[free_[k]];
  return r;
}

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& reduced) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(numFull());
  for (int k = 0; k < numFree(); ++k) f[free_[k]] = reduced[k];
  return f;
}

Eigen::SparseMatrix<double> DofMap::restrict(const Eigen::SparseMatrix<double>& A) const {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(A.nonZeros());
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      const int r = reduced_of_[it.row()], c = reduced_of_[it.col()];
      if (r >= 0 && c >= 0) trip.emplace_back(r, c, it.value());
    }
  Eigen::SparseMatrix<double> R(numFree(), numFree());
  R.setFromTriplets(trip.begin(), trip.end());
  return R;
}

}  // namespace solid
}  // namespace ibmfem
