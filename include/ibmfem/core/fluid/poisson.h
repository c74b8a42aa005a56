#pragma once
// Pressure Poisson solvers for the projection (eq. 2.12, 2.18) and the second-stage correction
// (eq. 2.21): the cell-centred 5-point Laplacian on a uniform grid,
//
//   (p[i-1] - 2 p[i] + p[i+1]) / dx^2 + (p[j-1] - 2 p[j] + p[j+1]) / dy^2 = rhs
//
// with one boundary kind per side. Neumann sides mean zero normal gradient at the boundary face
// (ghost = first interior cell): that is exactly what the MAC projection needs wherever the
// normal velocity is prescribed, so div(u) after the projection vanishes to round-off. Dirichlet
// sides mean p = 0 on the boundary face (ghost = -first interior cell).
//
// The grid never changes, so both solvers set everything up once (FFTW plans, Thomas coefficients,
// a CHOLMOD factorisation) and reuse it for every solve.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ibmfem/core/fluid/grid.h"

namespace ibmfem {

enum class PoissonBc { Periodic, Neumann, Dirichlet };

/// Boundary kinds in the order left, right, bottom, top. Periodic must come in pairs.
struct PoissonBoundary {
  std::array<PoissonBc, 4> side{PoissonBc::Neumann, PoissonBc::Neumann, PoissonBc::Neumann, PoissonBc::Neumann};
  PoissonBc low(int d) const { return side[2 * d]; }
  PoissonBc high(int d) const { return side[2 * d + 1]; }
  bool periodic(int d) const { return low(d) == PoissonBc::Periodic; }
  /// True when no side is Dirichlet: the solution is fixed only up to a constant (we return zero mean).
  bool singular() const;
  /// Throws std::invalid_argument when a periodic side is not paired with a periodic side.
  void validate() const;
  std::string describe() const;
};


/// Cells of a rectangle and where their values lie in memory: cell (i, j) of `box` at
/// data[(i - box.i0) * di + (j - box.j0) * dj].
struct CellBlock {
  CellRange box;
  double* data = nullptr;
  std::ptrdiff_t di = 1, dj = 1;
  double& at(int i, int j) const { return data[(i - box.i0) * di + (j - box.j0) * dj]; }
};

/// Where a projection's rhs comes from and where its solution goes, one block of cells at a time,
/// so that a solver can fold making the rhs and storing the solution into its own passes over memory
/// (no nx*ny rhs or solution array between them: two passes fewer per step). A solver calls both
/// from several threads at once, on disjoint blocks, and together they cover every cell once.
class PoissonEnds {
 public:
  virtual ~PoissonEnds() = default;
  virtual void rhs(const CellBlock& b) const = 0;  ///< writes the rhs of b's cells
  virtual void solution(const CellBlock& b) = 0;   ///< takes the solution of b's cells
};

/// Interface of a Poisson solver on the nx x ny cells of a grid. rhs and solution are compact
/// arrays of nx*ny values, x fastest (k = j*nx + i).
class PoissonSolver {
 public:
  PoissonSolver(int nx, int ny) : nx_(nx), ny_(ny) {}
  virtual ~PoissonSolver() = default;
  /// solve(rhs, p) with the rhs made and the solution taken by `ends`. This default goes through
  /// whole arrays; the FFT solver fuses both ends into its transforms.
  virtual void solve(PoissonEnds& ends);
  /// Solves lap(p) = rhs. For a singular problem the mean of rhs is removed first (it is round-off
  /// for a consistent projection) and p is returned with zero mean.
  virtual void solve(const std::vector<double>& rhs, std::vector<double>& p) = 0;
  /// The same, for a rhs known to vanish outside the cells i0..i1, j0..j1 (the correction of eq. 2.21
  /// has its source only near the bodies). A solver may use it to skip work; the result is that of
  /// solve(). This default just calls solve().
  virtual void solve(const std::vector<double>& rhs, std::vector<double>& p, const CellRange& support) {
    (void)support;
    solve(rhs, p);
  }
  /// A solution kept in the solver's own basis ("coefficients", opaque to the caller), so that its
  /// values can be read later on a few windows only (the windowed correction of the immersed boundary
  /// needs phi near the bodies every step and on the whole grid only for output). The default basis is
  /// the cell values themselves.
  virtual void solveCoefficients(const std::vector<double>& rhs, const CellRange& support, std::vector<double>& coeffs) {
    solve(rhs, coeffs, support);
  }
  /// The solution with these coefficients, in the cells of `windows` (p is resized to nx*ny; its values
  /// outside the windows are unspecified). Not thread-safe: a solver may use its scratch space.
  virtual void evaluate(const std::vector<double>& coeffs, const std::vector<CellRange>& windows,
                        std::vector<double>& p) const {
    (void)windows;
    p = coeffs;
  }
  virtual std::string name() const = 0;
  /// Threads for the following solves (solver.threads: auto switches per step); results do not depend on it.
  virtual void setThreads(int threads) { (void)threads; }

 protected:
  int nx_, ny_;

 private:
  std::vector<double> ends_rhs_, ends_p_;  // the default solve(ends)'s whole arrays
};

/// Fast direct solver: an FFTW transform along one axis (the real-to-complex DFT for periodic, DCT/DST-II
/// for Neumann/Dirichlet pairs, DCT/DST-IV for mixed pairs) which diagonalises the 1-D Laplacian, then
/// one tridiagonal (Thomas) solve per wavenumber across the other axis. If both axes are periodic the
/// second axis is transformed too (R2HC). Exact to round-off. The projection's solve (PoissonEnds) runs
/// the DCT-II by Makhoul's algorithm on the real-to-complex DFT (poisson_fft_dct.cpp).
class FftPoissonSolver : public PoissonSolver {
 public:
  FftPoissonSolver(int nx, int ny, double dx, double dy, const PoissonBoundary& bc, int threads = 1);
  ~FftPoissonSolver() override;
  FftPoissonSolver(const FftPoissonSolver&) = delete;
  FftPoissonSolver& operator=(const FftPoissonSolver&) = delete;

  void solve(const std::vector<double>& rhs, std::vector<double>& p) override;
  /// In blocks of lines, each made, transformed and later back-transformed and taken while in cache;
  /// the tridiagonal solves eliminate the two halves of the lines towards each other, each half by
  /// the threads that made its blocks. One parallel region, and
  /// the same arithmetic for every thread count (1-thread FFTW plans run by our own threads).
  void solve(PoissonEnds& ends) override;
  /// Transforms only the blocks of lines that meet the support (the others are zero): the forward
  /// transform and the gather shrink to the support's share of the grid; the rest is the full solve.
  /// Every transform of this solver (but a doubly periodic grid's) runs by the fused solve's blocks,
  /// with 1-thread plans run by its own threads: the same bits for any thread count.
  void solve(const std::vector<double>& rhs, std::vector<double>& p, const CellRange& support) override;
  /// Coefficients: the solution transformed along the transformed axis (after the tridiagonal solves,
  /// before the backward transform); evaluate() back-transforms only the blocks that meet the windows.
  void solveCoefficients(const std::vector<double>& rhs, const CellRange& support, std::vector<double>& coeffs) override;
  void evaluate(const std::vector<double>& coeffs, const std::vector<CellRange>& windows,
                std::vector<double>& p) const override;
  std::string name() const override { return "fftw+tridiagonal"; }
  /// FFTW plans are per thread count: the first call with a new count plans for it.
  void setThreads(int threads) override;
  /// The share of (line, wavenumber) pairs whose tridiagonal sweeps read the stored coefficients; the
  /// others' recursions have reached their fixed point and read one line of them (bench_fluid's count).
  double coefficientShare() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// General sparse direct solver: the same operator assembled as a sparse SPD matrix (-lap) and
/// factored once by CHOLMOD (supernodal Cholesky). Slower per solve than the FFT solver, but it takes
/// any grid size and any boundary kinds; the small-domain correction of the immersed boundary factors
/// one per domain size.
class CholmodPoissonSolver : public PoissonSolver {
 public:
  CholmodPoissonSolver(int nx, int ny, double dx, double dy, const PoissonBoundary& bc);
  ~CholmodPoissonSolver() override;
  CholmodPoissonSolver(const CholmodPoissonSolver&) = delete;
  CholmodPoissonSolver& operator=(const CholmodPoissonSolver&) = delete;
  using PoissonSolver::solve;

  void solve(const std::vector<double>& rhs, std::vector<double>& p) override;
  std::string name() const override { return "cholmod"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Which solver the scene asks for.
enum class PoissonMethod { Fft, Cholmod };

std::unique_ptr<PoissonSolver> makePoissonSolver(PoissonMethod method, int nx, int ny, double dx, double dy,
                                                 const PoissonBoundary& bc, int threads);

/// Applies the 5-point Laplacian with the given boundary kinds to a compact array (for tests and
/// residual checks).
void applyLaplacian(int nx, int ny, double dx, double dy, const PoissonBoundary& bc, const std::vector<double>& p,
                    std::vector<double>& out);

}  // namespace ibmfem
