#pragma once
// Natural frequencies and mode shapes: the lowest k solutions of (K - omega^2 M) z = 0 (eq. 3.6),
// by Spectra's shift-invert Lanczos on the generalised problem (SymGEigsShiftSolver, ShiftInvert
// mode). The shift is slightly negative so that K - sigma M is positive definite even for an
// unconstrained body (rigid modes come out as omega ~ 0).

#include <iosfwd>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ibmfem {
namespace solid {

struct ModalResult {
  Eigen::VectorXd omega;      ///< angular frequencies [rad/s], ascending
  Eigen::VectorXd frequency;  ///< f_n = omega / (2 pi) [Hz]
  Eigen::MatrixXd shapes;     ///< one M-orthonormal mode per column (dofs of the matrices given)
};

/// Lowest `k` modes of (K, M), both symmetric; K positive semi-definite, M positive definite.
/// Throws std::runtime_error if Spectra does not converge.
ModalResult computeModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                         int k);

/// Prints "mode n: f = ... Hz (omega = ... rad/s)" lines.
void printModes(std::ostream& os, const ModalResult& modes);

}  // namespace solid
}  // namespace ibmfem
