#pragma once
// Dirichlet constraints (fixed nodes, zero displacement) and the reduction of matrices and vectors
// to the free degrees of freedom. The thesis fixes two centre-line nodes of the airfoil at
// x'/L = 0.3 and 0.4 (§4.1.2); a beam is clamped along its root edge (§3.2).

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "ibmfem/core/solid/mesh.h"

namespace ibmfem {
namespace solid {

class Constraints {
 public:
  /// Fixes both dofs of `node`.
  void fixNode(int node);
  /// Fixes the node nearest to `p` and returns it. Throws if it is farther than `max_distance` [m]
  /// (use PolygonMeshOptions::embedded_points to put a node exactly there).
  int fixNearest(const Mesh& mesh, const Vec2& p, double max_distance = 1e300);
  /// Fixes every node inside the closed box [lo, hi]; returns how many.
  int fixBox(const Mesh& mesh, const Vec2& lo, const Vec2& hi);
  /// Clamps a boundary segment: every boundary node within `tolerance` of segment a-b.
  int fixSegment(const Mesh& mesh, const Vec2& a, const Vec2& b, double tolerance = 1e-9);

  const std::vector<int>& fixedNodes() const { return fixed_nodes_; }
  bool empty() const { return fixed_nodes_.empty(); }

 private:
  std::vector<int> fixed_nodes_;  ///< sorted, unique
};

/// Map between all 2n dofs and the free ones.
class DofMap {
 public:
  DofMap() = default;
  DofMap(int num_nodes, const Constraints& constraints);
  int numFull() const { return static_cast<int>(reduced_of_.size()); }
  int numFree() const { return static_cast<int>(free_.size()); }
  /// Reduced index of full dof i, or -1 if fixed.
  int reducedOf(int i) const { return reduced_of_[i]; }
  const std::vector<int>& freeDofs() const { return free_; }

  Eigen::VectorXd restrict(const Eigen::VectorXd& full) const;
  /// Full vector with zeros at the fixed dofs.
  Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const;
  Eigen::SparseMatrix<double> restrict(const Eigen::SparseMatrix<double>& A) const;

 private:
  std::vector<int> free_, reduced_of_;
};

}  // namespace solid
}  // namespace ibmfem
