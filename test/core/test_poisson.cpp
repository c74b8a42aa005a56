// Poisson solvers against manufactured solutions, for every boundary combination they support.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "ibmfem/core/fluid/poisson.h"

using namespace ibmfem;

namespace {

// A 1-D profile that satisfies the boundary pair on [0, L] (zero gradient for Neumann, zero value
// for Dirichlet), with its second derivative.
struct Profile {
  std::function<double(double)> f, f2;
};

Profile profile(PoissonBc lo, PoissonBc hi, double L) {
  const double k = M_PI / L;
  if (lo == PoissonBc::Periodic)
    return {[=](double x) { return std::sin(2 * k * x) + 0.5 * std::cos(4 * k * x); },
            [=](double x) { return -4 * k * k * std::sin(2 * k * x) - 8 * k * k * std::cos(4 * k * x); }};
  if (lo == PoissonBc::Neumann && hi == PoissonBc::Neumann)
    return {[=](double x) { return std::cos(k * x); }, [=](double x) { return -k * k * std::cos(k * x); }};
  if (lo == PoissonBc::Dirichlet && hi == PoissonBc::Dirichlet)
    return {[=](double x) { return std::sin(k * x); }, [=](double x) { return -k * k * std::sin(k * x); }};
  if (lo == PoissonBc::Neumann)  // Neumann low, Dirichlet high
    return {[=](double x) { return std::cos(0.5 * k * x); }, [=](double x) { return -0.25 * k * k * std::cos(0.5 * k * x); }};
  return {[=](double x) { return std::sin(0.5 * k * x); }, [=](double x) { return -0.25 * k * k * std::sin(0.5 * k * x); }};
}

double solveError(PoissonMethod method, const PoissonBoundary& bc, int n) {
  const double lx = 2.0, ly = 1.5;
  const int nx = n, ny = (3 * n) / 4;
  const double dx = lx / nx, dy = ly / ny;
  const Profile px = profile(bc.low(0), bc.high(0), lx), py = profile(bc.low(1), bc.high(1), ly);
  std::vector<double> rhs(nx * ny), exact(nx * ny), p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dy;
      exact[j * nx + i] = px.f(x) * py.f(y);
      rhs[j * nx + i] = px.f2(x) * py.f(y) + px.f(x) * py.f2(y);
    }
  auto solver = makePoissonSolver(method, nx, ny, dx, dy, bc, 2);
  solver->solve(rhs, p);
  if (bc.singular()) {  // compare up to the free constant
    double m = 0;
    for (double e : exact) m += e;
    m /= exact.size();
    for (double& e : exact) e -= m;
  }
  double err = 0, ref = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    err = std::max(err, std::abs(p[k] - exact[k]));
    ref = std::max(ref, std::abs(exact[k]));
  }
  return err / ref;
}

std::vector<PoissonBoundary> allCombinations() {
  const std::vector<std::pair<PoissonBc, PoissonBc>> pairs = {
      {PoissonBc::Periodic, PoissonBc::Periodic}, {PoissonBc::Neumann, PoissonBc::Neumann},
      {PoissonBc::Dirichlet, PoissonBc::Dirichlet}, {PoissonBc::Neumann, PoissonBc::Dirichlet},
      {PoissonBc::Dirichlet, PoissonBc::Neumann}};
  std::vector<PoissonBoundary> out;
  for (auto x : pairs)
    for (auto y : pairs) {
      PoissonBoundary b;
      b.side = {x.first, x.second, y.first, y.second};
      out.push_back(b);
    }
  return out;
}

}  // namespace

// Second order for each of the 25 boundary combinations, both solvers, over three grid halvings.
TEST(Poisson, ManufacturedSolutionSecondOrderAllBoundaryCombinations) {
  for (PoissonMethod method : {PoissonMethod::Fft, PoissonMethod::Cholmod})
    for (const PoissonBoundary& bc : allCombinations()) {
      const double e1 = solveError(method, bc, 16), e2 = solveError(method, bc, 32), e3 = solveError(method, bc, 64);
      const double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
      SCOPED_TRACE(bc.describe() + (method == PoissonMethod::Fft ? " [fft]" : " [cholmod]"));
      EXPECT_GT(o1, 1.9) << "errors " << e1 << " " << e2 << " " << e3;
      EXPECT_GT(o2, 1.9) << "errors " << e1 << " " << e2 << " " << e3;
      EXPECT_LT(e3, 1e-2);  // the periodic profile carries wavenumber 4pi/L
    }
}

// The solvers invert the discrete operator exactly: lap(solve(r)) = r to round-off, for random r.
TEST(Poisson, ExactInverseOfDiscreteOperator) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nx = 40, ny = 30;
  const double dx = 0.025, dy = 0.03;
  for (PoissonMethod method : {PoissonMethod::Fft, PoissonMethod::Cholmod})
    for (const PoissonBoundary& bc : allCombinations()) {
      std::vector<double> r(nx * ny), p, lp;
      double mean = 0;
      for (double& v : r) mean += (v = u(rng));
      mean /= r.size();
      if (bc.singular())
        for (double& v : r) v -= mean;
      auto solver = makePoissonSolver(method, nx, ny, dx, dy, bc, 1);
      solver->solve(r, p);
      applyLaplacian(nx, ny, dx, dy, bc, p, lp);
      double res = 0, scale = 0;
      for (std::size_t k = 0; k < r.size(); ++k) {
        res = std::max(res, std::abs(lp[k] - r[k]));
        scale = std::max(scale, std::abs(r[k]));
      }
      SCOPED_TRACE(bc.describe());
      EXPECT_LT(res / scale, 1e-10);
    }
}

// A rhs that vanishes outside a box (the second-stage correction's): the FFT solver transforms only the
// lines that cross it, and must return what the full solve returns, on every boundary combination
// (both transform directions, and the doubly periodic fallback).
TEST(Poisson, SupportedRhsGivesTheFullSolution) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nx = 40, ny = 30;
  for (const PoissonBoundary& bc : allCombinations())
    for (const CellRange sup : {CellRange{5, 12, 3, 20}, CellRange{0, 39, 29, 29}, CellRange{-3, 2, -1, 50}}) {
      std::vector<double> r(nx * ny, 0.0), full, part;
      double mean = 0;
      int count = 0;
      for (int j = std::max(0, sup.j0); j <= std::min(ny - 1, sup.j1); ++j)
        for (int i = std::max(0, sup.i0); i <= std::min(nx - 1, sup.i1); ++i) {
          mean += (r[j * nx + i] = u(rng));
          ++count;
        }
      if (bc.singular())  // keep it consistent without leaving the support
        for (int j = std::max(0, sup.j0); j <= std::min(ny - 1, sup.j1); ++j)
          for (int i = std::max(0, sup.i0); i <= std::min(nx - 1, sup.i1); ++i) r[j * nx + i] -= mean / count;
      FftPoissonSolver f(nx, ny, 0.025, 0.03, bc, 1);
      f.solve(r, full);
      f.solve(r, part, sup);
      double diff = 0, scale = 0;
      for (int k = 0; k < nx * ny; ++k) {
        diff = std::max(diff, std::abs(part[k] - full[k]));
        scale = std::max(scale, std::abs(full[k]));
      }
      SCOPED_TRACE(bc.describe() + " support i " + std::to_string(sup.i0) + ".." + std::to_string(sup.i1));
      EXPECT_LT(diff, 1e-12 * scale);
    }
}

// The windowed correction's path: coefficients for a supported rhs, values on a few windows only. The
// coefficient array starts out as NaN, so a sweep that read a line it should only write would show.
TEST(Poisson, CoefficientsOnWindowsGiveTheFullSolution) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nx = 40, ny = 30;
  const std::vector<CellRange> windows{{3, 17, 2, 25}, {0, 0, 15, 15}, {36, 45, -2, 4}};
  for (const PoissonBoundary& bc : allCombinations())
    for (const CellRange sup : {CellRange{5, 12, 3, 20}, CellRange{0, 39, 29, 29}, CellRange{20, 39, 0, 29}}) {
      std::vector<double> r(nx * ny, 0.0), full, coeffs(nx * ny, std::nan("")), part;
      double mean = 0;
      int count = 0;
      for (int j = sup.j0; j <= sup.j1; ++j)
        for (int i = sup.i0; i <= sup.i1; ++i) {
          mean += (r[j * nx + i] = u(rng));
          ++count;
        }
      if (bc.singular())
        for (int j = sup.j0; j <= sup.j1; ++j)
          for (int i = sup.i0; i <= sup.i1; ++i) r[j * nx + i] -= mean / count;
      FftPoissonSolver f(nx, ny, 0.025, 0.03, bc, 1);
      CholmodPoissonSolver c(nx, ny, 0.025, 0.03, bc);
      f.solve(r, full);
      SCOPED_TRACE(bc.describe() + " support i " + std::to_string(sup.i0) + ".." + std::to_string(sup.i1));
      for (PoissonSolver* s : {static_cast<PoissonSolver*>(&f), static_cast<PoissonSolver*>(&c)}) {
        s->solveCoefficients(r, sup, coeffs);
        s->evaluate(coeffs, windows, part);
        double diff = 0, scale = 0;
        int checked = 0;
        for (const CellRange& w : windows)
          for (int j = std::max(0, w.j0); j <= std::min(ny - 1, w.j1); ++j)
            for (int i = std::max(0, w.i0); i <= std::min(nx - 1, w.i1); ++i, ++checked) {
              diff = std::max(diff, std::abs(part[j * nx + i] - full[j * nx + i]));
              scale = std::max(scale, std::abs(full[j * nx + i]));
            }
        EXPECT_EQ(checked, 15 * 24 + 1 + 4 * 5);
        EXPECT_LT(diff, 1e-10 * scale) << s->name();
      }
    }
}

TEST(Poisson, FftAndCholmodAgreeAndThreadsGiveSameResult) {
  const int nx = 50, ny = 36;
  PoissonBoundary bc;
  bc.side = {PoissonBc::Neumann, PoissonBc::Neumann, PoissonBc::Periodic, PoissonBc::Periodic};
  std::vector<double> r(nx * ny), a, b, c;
  for (int k = 0; k < nx * ny; ++k) r[k] = std::sin(0.37 * k) * std::cos(0.011 * k * k);
  double mean = 0;
  for (double v : r) mean += v;
  for (double& v : r) v -= mean / r.size();
  FftPoissonSolver f1(nx, ny, 0.1, 0.1, bc, 1), f2(nx, ny, 0.1, 0.1, bc, 2);
  CholmodPoissonSolver ch(nx, ny, 0.1, 0.1, bc);
  f1.solve(r, a);
  f2.solve(r, b);
  ch.solve(r, c);
  for (int k = 0; k < nx * ny; ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-12);
    EXPECT_NEAR(a[k], c[k], 1e-9);
  }
}

TEST(Poisson, PeriodicOnOneSideIsRejected) {
  PoissonBoundary bc;
  bc.side = {PoissonBc::Periodic, PoissonBc::Neumann, PoissonBc::Neumann, PoissonBc::Neumann};
  EXPECT_THROW(FftPoissonSolver(8, 8, 1, 1, bc), std::invalid_argument);
}

namespace {
/// Ends that read the rhs from an array and write the solution into one (x fastest), and count cells.
class ArrayEnds : public PoissonEnds {
 public:
  ArrayEnds(int nx, const std::vector<double>& rhs) : nx_(nx), rhs_(rhs), p_(rhs.size(), std::nan("")), taken_(rhs.size(), 0) {}
  void rhs(const CellBlock& b) const override {
    for (int j = b.box.j0; j <= b.box.j1; ++j)
      for (int i = b.box.i0; i <= b.box.i1; ++i) b.at(i, j) = rhs_[static_cast<std::size_t>(j) * nx_ + i];
  }
  void solution(const CellBlock& b) override {
    for (int j = b.box.j0; j <= b.box.j1; ++j)
      for (int i = b.box.i0; i <= b.box.i1; ++i) {
        p_[static_cast<std::size_t>(j) * nx_ + i] = b.at(i, j);
        ++taken_[static_cast<std::size_t>(j) * nx_ + i];
      }
  }
  const std::vector<double>& p() const { return p_; }
  bool everyCellOnce() const { return std::all_of(taken_.begin(), taken_.end(), [](int n) { return n == 1; }); }

 private:
  int nx_;
  const std::vector<double>& rhs_;
  std::vector<double> p_;
  std::vector<int> taken_;
};
}  // namespace

// The projection's fused solve (rhs and solution handed over in blocks of lines, real-to-complex
// transforms of odd and even length, fewer lines than a block, a last partial block) is the exact
// inverse of the operator, equals the whole-array solve to round-off, takes every cell once, and gives
// the same bits for 1 and 2 threads.
TEST(Poisson, FusedEndsSolveIsExactForEveryBoundaryAndSize) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::pair<int, int>& n : {std::pair<int, int>{41, 31}, {40, 30}, {33, 8}, {9, 70}})
    for (const PoissonBoundary& bc : allCombinations()) {
      const int nx = n.first, ny = n.second;
      const double dx = 0.025, dy = 0.03;
      std::vector<double> r(nx * ny), whole, lp;
      double mean = 0;
      for (double& v : r) mean += (v = u(rng));
      if (bc.singular())
        for (double& v : r) v -= mean / r.size();
      std::vector<std::vector<double>> fused;
      for (int threads : {1, 2}) {
        FftPoissonSolver f(nx, ny, dx, dy, bc, threads);
        ArrayEnds ends(nx, r);
        f.solve(ends);
        EXPECT_TRUE(ends.everyCellOnce());
        fused.push_back(ends.p());
        if (threads == 1) f.solve(r, whole);
      }
      SCOPED_TRACE(bc.describe() + " " + std::to_string(nx) + " x " + std::to_string(ny));
      applyLaplacian(nx, ny, dx, dy, bc, fused[0], lp);
      double res = 0, diff = 0, scale = 0, pscale = 0;
      for (std::size_t k = 0; k < r.size(); ++k) {
        res = std::max(res, std::abs(lp[k] - r[k]));
        scale = std::max(scale, std::abs(r[k]));
        diff = std::max(diff, std::abs(fused[0][k] - whole[k]));
        pscale = std::max(pscale, std::abs(whole[k]));
      }
      EXPECT_LT(res / scale, 1e-10);
      EXPECT_LT(diff, 1e-12 * pscale);
      EXPECT_TRUE(std::equal(fused[0].begin(), fused[0].end(), fused[1].begin())) << "1 and 2 threads differ";
    }
}

// Grids of 48 lines or more split the tridiagonal solves into two halves eliminated towards each other
// (poisson_fft_impl.h). On such grids, for every boundary combination: the whole-array solve inverts
// the operator; a rhs supported in the first half only, the second only, or across the join gives the
// full solution by the supported solve and by coefficients (NaN-filled, so a line read before it was
// written shows); and 1, 2 and 3 threads give the same bits, the fused solve included.
TEST(Poisson, TwoHalvesOfTheSweepsGiveTheFullSolutionForAnySupportAndThreadCount) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  // Even and odd lengths (an odd real-to-real line has an odd number of doubles: runs of lines start
  // on even lines), supports that start on odd lines.
  for (const std::pair<int, int>& n : {std::pair<int, int>{100, 72}, {101, 73}})
  for (const PoissonBoundary& bc : allCombinations())
    for (const CellRange& sup : {CellRange{5, 12, 3, 20}, CellRange{70, n.first - 1, 41, n.second - 1}, CellRange{31, 80, 21, 50}}) {
      const int nx = n.first, ny = n.second;
      const double dx = 0.02, dy = 0.025;
      const std::vector<CellRange> everywhere{{0, nx - 1, 0, ny - 1}};
      std::vector<double> r(nx * ny, 0.0), lp;
      double mean = 0;
      int count = 0;
      for (int j = sup.j0; j <= sup.j1; ++j)
        for (int i = sup.i0; i <= sup.i1; ++i, ++count) mean += (r[j * nx + i] = u(rng));
      if (bc.singular())
        for (int j = sup.j0; j <= sup.j1; ++j)
          for (int i = sup.i0; i <= sup.i1; ++i) r[j * nx + i] -= mean / count;
      SCOPED_TRACE(bc.describe() + " support i " + std::to_string(sup.i0) + ".." + std::to_string(sup.i1));
      std::vector<std::vector<double>> full, part, fused, windowed;
      for (int threads : {1, 2, 3}) {
        FftPoissonSolver f(nx, ny, dx, dy, bc, threads);
        std::vector<double> a, b, c(nx * ny, std::nan("")), d;
        f.solve(r, a);
        f.solve(r, b, sup);
        f.solveCoefficients(r, sup, c);
        f.evaluate(c, everywhere, d);
        ArrayEnds ends(nx, r);
        f.solve(ends);
        full.push_back(a);
        part.push_back(b);
        windowed.push_back(d);
        fused.push_back(ends.p());
      }
      applyLaplacian(nx, ny, dx, dy, bc, full[0], lp);
      double res = 0, scale = 0, pscale = 0, diff = 0;
      for (std::size_t k = 0; k < r.size(); ++k) {
        res = std::max(res, std::abs(lp[k] - r[k]));
        scale = std::max(scale, std::abs(r[k]));
        pscale = std::max(pscale, std::abs(full[0][k]));
        diff = std::max({diff, std::abs(part[0][k] - full[0][k]), std::abs(windowed[0][k] - full[0][k]),
                         std::abs(fused[0][k] - full[0][k])});
      }
      EXPECT_LT(res / scale, 1e-10);
      EXPECT_LT(diff, 1e-12 * pscale);
      for (int t = 1; t < 3; ++t) {
        EXPECT_TRUE(full[t] == full[0]) << t + 1 << " threads: whole-array solve";
        EXPECT_TRUE(part[t] == part[0]) << t + 1 << " threads: supported solve";
        EXPECT_TRUE(windowed[t] == windowed[0]) << t + 1 << " threads: coefficients";
        EXPECT_TRUE(fused[t] == fused[0]) << t + 1 << " threads: fused solve";
      }
    }
}

// The sweeps read the stored Thomas coefficients only until a wavenumber's recursion repeats itself to
// the last bit; past that they read one line per half. On the thesis grid that leaves 15 % of the pairs
// (bench_fluid counts 2.4 of the 16 B/cell-step); the low wavenumbers never converge, so it is never 0.
// The solutions are those of the full arrays to the last bit (the cylinder's and default scene's time
// series were cmp-equal before and after), and exact (the tests above run through the tails).
TEST(Poisson, ConvergedThomasCoefficientsAreReadFromOneLine) {
  PoissonBoundary bc;
  bc.side = {PoissonBc::Neumann, PoissonBc::Dirichlet, PoissonBc::Periodic, PoissonBc::Periodic};
  const double share = FftPoissonSolver(400, 300, 0.025, 0.025, bc, 1).coefficientShare();
  EXPECT_GT(share, 0.02);
  EXPECT_LT(share, 0.25);
  PoissonBoundary walls;  // a DCT-II axis with its singular mode
  const double share_walls = FftPoissonSolver(120, 90, 0.025, 0.025, walls, 1).coefficientShare();
  EXPECT_GT(share_walls, 0.02);
  EXPECT_LT(share_walls, 0.6);
}
