#include "ibmfem/core/solid/modal.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>

namespace ibmfem {
namespace solid {

ModalResult computeModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                         int k) {
  const int n = static_cast<int>(K.rows());
  if (k < 1 || k >= n) throw std::invalid_argument("computeModes: need 1 <= k < number of dofs");
  // Typical eigenvalue scale, to make the shift dimensionless-small.
  const double scale = K.diagonal().sum() / M.diagonal().sum();
  const double sigma = -1e-8 * scale;
  using OpType = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  using BOpType = Spectra::SparseSymMatProd<double>;
  OpType op(K, M);
  BOpType bop(M);
  const int ncv = std::min(n, std::max(2 * k + 1, 20));
  Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> solver(op, bop, k, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("computeModes: Spectra shift-invert did not converge");
  const Eigen::VectorXd lambda = solver.eigenvalues();
  const Eigen::MatrixXd vecs = solver.eigenvectors();
  std::vector<int> order(lambda.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
  ModalResult r;
  r.omega.resize(k);
  r.frequency.resize(k);
  r.shapes.resize(n, k);
  for (int i = 0; i < k; ++i) {
    r.omega[i] = std::sqrt(std::max(lambda[order[i]], 0.0));
    r.frequency[i] = r.omega[i] / (2.0 * M_PI);
    r.shapes.col(i) = vecs.col(order[i]);
  }
  return r;
}

void printModes(std::ostream& os, const ModalResult& modes) {
  for (int i = 0; i < modes.omega.size(); ++i)
    os << "mode " << i + 1 << ": f = " << modes.frequency[i] << " Hz (omega = " << modes.omega[i]
       << " rad/s)\n";
}

}  // namespace solid
}  // namespace ibmfem
