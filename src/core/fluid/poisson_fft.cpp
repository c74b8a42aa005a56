// Fast direct Poisson solver: FFTW along one axis + Thomas across the other (see poisson.h): set-up,
// plans and the whole-array solve. The sweeps and the solves by lines are in poisson_fft_lines.cpp.
#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "ibmfem/core/fluid/fftw_wisdom.h"
#include "poisson_fft_impl.h"

namespace ibmfem {

namespace {
void initFftwThreads() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_init_threads(); });
}
}  // namespace

std::mutex& fftwPlannerMutex() {
  static std::mutex m;
  return m;
}

AxisTransform axisTransform(PoissonBc low, PoissonBc high, int n, double h, bool allow_r2c) {
  AxisTransform t;
  const double s = 4.0 / (h * h);
  auto sin2 = [](double a) { return std::sin(a) * std::sin(a); };
  t.ld = n;
  t.norm = 2.0 * n;
  if (low == PoissonBc::Periodic && allow_r2c) {
    // Complex coefficients k = 0 .. n/2 as (re, im) pairs; the imaginary parts of k = 0 and of the
    // Nyquist wavenumber (n even) are zero for real data.
    t.r2c = true;
    t.norm = n;
    t.ld = 2 * (n / 2 + 1);
    t.lambda.resize(t.ld);
    for (int c = 0; c < t.ld; ++c) t.lambda[c] = -s * sin2(M_PI * (c / 2) / n);
    t.dead.assign(t.ld, 0);
    t.dead[1] = 1;
    if (n % 2 == 0) t.dead[t.ld - 1] = 1;
    return t;
  }
  t.lambda.resize(n);
  t.dead.assign(n, 0);
  if (low == PoissonBc::Periodic) {
    // Halfcomplex layout: coefficient m holds wavenumber k = min(m, n - m).
    t.forward = FFTW_R2HC; t.backward = FFTW_HC2R; t.norm = n;
    for (int m = 0; m < n; ++m) t.lambda[m] = -s * sin2(M_PI * std::min(m, n - m) / n);
  } else if (low == PoissonBc::Neumann && high == PoissonBc::Neumann) {
    // DCT-II: even about both boundary faces (j = -1/2 and j = n-1/2).
    t.forward = FFTW_REDFT10; t.backward = FFTW_REDFT01;
    for (int m = 0; m < n; ++m) t.lambda[m] = -s * sin2(M_PI * m / (2.0 * n));
  } else if (low == PoissonBc::Dirichlet && high == PoissonBc::Dirichlet) {
    // DST-II: odd about both boundary faces.
    t.forward = FFTW_RODFT10; t.backward = FFTW_RODFT01;
    for (int m = 0; m < n; ++m) t.lambda[m] = -s * sin2(M_PI * (m + 1) / (2.0 * n));
  } else {
    // DCT-IV (even low, odd high) or DST-IV (odd low, even high).
    const bool neumann_low = low == PoissonBc::Neumann;
    t.forward = neumann_low ? FFTW_REDFT11 : FFTW_RODFT11; t.backward = t.forward;
    for (int m = 0; m < n; ++m) t.lambda[m] = -s * sin2(M_PI * (2 * m + 1) / (4.0 * n));
  }
  return t;
}

FftPoissonSolver::Impl::Impl(int nx_, int ny_, double dx, double dy, const PoissonBoundary& bc_, int threads_)
    : nx(nx_), ny(ny_), bc(bc_), threads(std::max(1, threads_)) {
  bc.validate();
  if (nx < 1 || ny < 1) throw std::invalid_argument("poisson: grid must have at least one cell per direction");
  // Transform the periodic axis if there is one (then no cyclic tridiagonal is ever needed).
  axis_t = bc.periodic(1) ? 1 : (bc.periodic(0) ? 0 : 1);
  axis_s = 1 - axis_t;
  transform_both = bc.periodic(0) && bc.periodic(1);
  n_t = axis_t == 0 ? nx : ny;
  n_s = axis_s == 0 ? nx : ny;
  const double h_t = axis_t == 0 ? dx : dy;
  h_s = axis_s == 0 ? dx : dy;
  tt = axisTransform(bc.low(axis_t), bc.high(axis_t), n_t, h_t, true);
  ts = axisTransform(bc.low(axis_s), bc.high(axis_s), n_s, h_s, false);
  ld = tt.ld;
  norm = tt.norm * (transform_both ? ts.norm : 1.0);
  buf.assign(lineOffset(n_s), 0.0);
  split = n_s;  // one half unless the tridiagonal solves split the lines (factorTridiagonals)
  if (transform_both) makePlans();  // whole-array plans; otherwise every transform runs by blocks
  if (!transform_both) {
    factorTridiagonals();
    makeBlockPlans();
  }
}

FftPoissonSolver::Impl::~Impl() {
  for (auto& set : plans_by_threads) {
    Plans& pl = set.second;
    for (fftw_plan p : {pl.fwd_t, pl.bwd_t, pl.fwd_s, pl.bwd_s})
      if (p) fftw_destroy_plan(p);
  }
  for (auto& kv : block_plans)
    for (fftw_plan p : kv.second)
      if (p) fftw_destroy_plan(p);
}

/// Measuring pays for the long runs on big grids; small grids (tests, small domains) plan by estimate.
/// A measured plan may differ from run to run, and so may the round-off: IBMFEM_FFTW_PLANNER=estimate
/// makes every run of a scene bit-reproducible (regression checks of refactorings).
unsigned FftPoissonSolver::Impl::planFlags() const {
  const char* planner = std::getenv("IBMFEM_FFTW_PLANNER");
  const bool estimate = planner && std::string(planner) == "estimate";
  return !estimate && static_cast<long>(n_t) * n_s >= 50000 ? FFTW_MEASURE : FFTW_ESTIMATE;
}

fftw_plan FftPoissonSolver::Impl::planLines(int count, bool forward, unsigned flags) {
  int n[1] = {n_t};
  double* x = buf.data();
  const fftw_plan p = fftw_wisdom::plan([&](unsigned f) {
    if (!tt.r2c)
      return fftw_plan_many_r2r(1, n, count, x, nullptr, 1, ld, x, nullptr, 1, ld, forward ? &tt.forward : &tt.backward, f);
    auto* z = reinterpret_cast<fftw_complex*>(x);
    return forward ? fftw_plan_many_dft_r2c(1, n, count, x, nullptr, 1, ld, z, nullptr, 1, ld / 2, f)
                   : fftw_plan_many_dft_c2r(1, n, count, z, nullptr, 1, ld / 2, x, nullptr, 1, ld, f);
  }, flags);
  if (!p) throw std::runtime_error("poisson: FFTW could not create a plan");
  return p;
}

void FftPoissonSolver::Impl::runLines(fftw_plan p, bool forward, double* x) const {
  if (!tt.r2c) fftw_execute_r2r(p, x, x);
  else if (forward) fftw_execute_dft_r2c(p, x, reinterpret_cast<fftw_complex*>(x));
  else fftw_execute_dft_c2r(p, reinterpret_cast<fftw_complex*>(x), x);
}

/// Switches to the plans of n threads, planning them on first use (buf is scratch between solves). Only
/// a doubly periodic grid has whole-array plans; the block plans run on one thread each.
void FftPoissonSolver::Impl::setThreads(int n) {
  threads = std::max(1, n);
  if (!transform_both) return;
  auto it = plans_by_threads.find(threads);
  if (it == plans_by_threads.end()) {
    makePlans();
    return;
  }
  plans = &it->second;
  fwd_t = plans->fwd_t; bwd_t = plans->bwd_t; fwd_s = plans->fwd_s; bwd_s = plans->bwd_s;
}

void FftPoissonSolver::Impl::makePlans() {
  initFftwThreads();
  plans = &plans_by_threads[threads];
  std::lock_guard<std::mutex> lock(fftwPlannerMutex());
  fftw_plan_with_nthreads(threads);
  const unsigned flags = planFlags();
  fwd_t = planLines(n_s, true, flags);  // lines of n_t contiguous values, ld apart
  bwd_t = planLines(n_s, false, flags);
  if (transform_both) {
    int m[1] = {n_s};
    auto across = [&](fftw_r2r_kind* kind) {
      return fftw_wisdom::plan([&](unsigned f) {
        return fftw_plan_many_r2r(1, m, ld, buf.data(), nullptr, ld, 1, buf.data(), nullptr, ld, 1, kind, f);
      }, flags);
    };
    fwd_s = across(&ts.forward);
    bwd_s = across(&ts.backward);
    if (!fwd_s || !bwd_s) throw std::runtime_error("poisson: FFTW could not create a plan");
  }
  *plans = Plans{fwd_t, bwd_t, fwd_s, bwd_s};
  fftw_wisdom::save();
}

void FftPoissonSolver::Impl::makeBlockPlans() {
  if (!tt.r2c && tt.forward == FFTW_REDFT10) makeDctPlans();  // the blocks run by Makhoul's algorithm
  for (int count : blockCounts())
    if (count > 0) planBlocks(count, planFlags());
}

void FftPoissonSolver::Impl::planBlocks(int count, unsigned flags) {
  if (block_plans.count(count)) return;
  std::lock_guard<std::mutex> lock(fftwPlannerMutex());
  fftw_plan_with_nthreads(1);
  std::array<fftw_plan, 2> p = makhoul ? planDct(count, flags)
                                       : std::array<fftw_plan, 2>{planLines(count, true, flags), planLines(count, false, flags)};
  block_plans[count] = p;
  fftw_wisdom::save();
}

/// Precomputes the twisted Thomas sweeps for every wavenumber m: the matrix along s is
/// off * (x[s-1] + x[s+1]) + (diag_s + lambda_m) x[s], with the boundary rows modified by the ghost
/// rule (Neumann: ghost = x[0], so -1/h^2; Dirichlet on the face: ghost = -x[0], so -3/h^2). Lines
/// 0..split-1 are eliminated upwards (pivot d_s = b_s - off cp[s-1], cp[s] = c_s / d_s), lines
/// split..n_s-1 downwards (d_s = b_s - off cp[s+1], cp[s] = a_s / d_s); the two meet in a 2 x 2 solve.
void FftPoissonSolver::Impl::factorTridiagonals() {
  off = 1.0 / (h_s * h_s);
  // The halves' boundary at a whole block (the fused solve's blocks then belong to one half each),
  // near the middle; grids of fewer than 48 lines keep one half.
  split = kBlock * static_cast<int>(std::lround(n_s / (2.0 * kBlock)));
  if (split <= 0 || split >= n_s) split = n_s;
  auto end_diag = [&](PoissonBc b) { return b == PoissonBc::Neumann ? -off : -3.0 * off; };
  const bool s_singular = bc.low(axis_s) == PoissonBc::Neumann && bc.high(axis_s) == PoissonBc::Neumann;
  cp.assign(buf.size(), 0.0);
  inv_den.assign(buf.size(), 0.0);
  inv_join.assign(ld, 1.0);
  join_lo.assign(ld, 0.0);
  join_hi.assign(ld, 0.0);
  auto check = [](double den) {
    if (std::abs(den) < 1e-300) throw std::runtime_error("poisson: singular tridiagonal system");
    return den;
  };
  // converged[h][m]: the first distance d from half h's first line from which the coefficients repeat
  // (n_s: never). A row's coefficients depend only on the previous row's and its own a, b, c, so once
  // an interior row repeats its predecessor's pair, every later interior row does.
  std::array<std::vector<int>, 2> converged{std::vector<int>(ld, n_s), std::vector<int>(ld, n_s)};
  auto interior = [&](int s) { return s >= 1 && s <= n_s - 2; };
  auto note = [&](int h, int m, int s, int prev, int d) {  // line s, d lines into half h, after line prev
    const std::size_t r = lineOffset(s) + m, q = lineOffset(prev) + m;
    if (converged[h][m] == n_s && interior(s) && interior(prev) && inv_den[r] == inv_den[q] && cp[r] == cp[q])
      converged[h][m] = d;
  };
  for (int m = 0; m < ld; ++m) {
    if (tt.dead[m]) {  // always zero: any regular sweep keeps it so (1 on the diagonal)
      for (int s = 0; s < n_s; ++s) inv_den[lineOffset(s) + m] = 1.0;
      converged[0][m] = converged[1][m] = 0;
      continue;
    }
    const double lam = tt.lambda[m];
    const bool pin = s_singular && std::abs(lam) < 1e-300;
    if (pin) pinned_mode = m;
    auto row = [&](int s, double& a, double& b, double& c) {  // sub-, main and super-diagonal of row s
      b = -2.0 * off + lam;
      if (n_s == 1) b = lam + (bc.low(axis_s) == PoissonBc::Neumann ? 0.0 : -2.0 * off) +
                        (bc.high(axis_s) == PoissonBc::Neumann ? 0.0 : -2.0 * off);
      else if (s == 0) b = end_diag(bc.low(axis_s)) + lam;
      else if (s == n_s - 1) b = end_diag(bc.high(axis_s)) + lam;
      c = s < n_s - 1 ? off : 0.0;
      a = s > 0 ? off : 0.0;
      if (pin && s == 0) { b = 1.0; c = 0.0; }  // x[0] = 0 fixes the free constant
    };
    double a, b, c, prev = 0.0;
    for (int s = 0; s < split; ++s) {
      row(s, a, b, c);
      const double den = check(b - a * prev);
      inv_den[lineOffset(s) + m] = 1.0 / den;
      prev = cp[lineOffset(s) + m] = c / den;
      if (s > 0) note(0, m, s, s - 1, s);
    }
    prev = 0.0;
    for (int s = n_s - 1; s >= split; --s) {
      row(s, a, b, c);
      const double den = check(b - c * prev);
      inv_den[lineOffset(s) + m] = 1.0 / den;
      prev = cp[lineOffset(s) + m] = a / den;
      if (s < n_s - 1) note(1, m, s, s + 1, n_s - 1 - s);
    }
    if (split < n_s) inv_join[m] = 1.0 / check(1.0 - cp[lineOffset(split - 1) + m] * cp[lineOffset(split) + m]);
  }
  findTails(converged);
}

/// Each half's tail coefficients (those of its most converged wavenumbers) and, per distance from the
/// half's first line, the first m from which all wavenumbers have converged there.
void FftPoissonSolver::Impl::findTails(const std::array<std::vector<int>, 2>& converged) {
  for (int h = 0; h < 2; ++h) {
    const int lines = h == 0 ? split : n_s - split;
    tail_inv[h].assign(ld, 1.0);
    tail_cp[h].assign(ld, 0.0);
    tail_from[h].assign(std::max(lines, 0), ld);
    std::vector<int> later(ld + 1, 0);  // later[m]: the most lines any wavenumber >= m takes to converge
    for (int m = ld - 1; m >= 0; --m) {
      later[m] = std::max(later[m + 1], converged[h][m]);
      if (converged[h][m] >= n_s) continue;
      const int s = h == 0 ? converged[h][m] : n_s - 1 - converged[h][m];
      tail_inv[h][m] = inv_den[lineOffset(s) + m];
      tail_cp[h][m] = cp[lineOffset(s) + m];
    }
    // A single half ends on the boundary row, which is not interior: its last line never takes the tail.
    const int last_interior = h == 0 ? std::min(lines - 1, n_s - 2) : lines - 1;
    for (int d = 0; d < lines && d <= last_interior; ++d) {
      int m = ld;
      while (m > 0 && later[m - 1] <= d) --m;
      tail_from[h][d] = m;
    }
  }
}

double FftPoissonSolver::Impl::coefficientShare() const {
  double full = 0.0;
  for (int h = 0; h < 2; ++h)
    for (int m : tail_from[h]) full += m;
  return n_s > 0 && ld > 0 ? full / (static_cast<double>(n_s) * ld) : 1.0;
}

void FftPoissonSolver::Impl::gather(const std::vector<double>& rhs) {
  if (axis_t == 0) {
    for (int j = 0; j < ny; ++j) std::copy(rhs.begin() + static_cast<std::ptrdiff_t>(j) * nx, rhs.begin() + static_cast<std::ptrdiff_t>(j + 1) * nx, buf.begin() + static_cast<std::ptrdiff_t>(lineOffset(j)));
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) buf[lineOffset(i) + j] = rhs[static_cast<std::size_t>(j) * nx + i];
}

void FftPoissonSolver::Impl::scatter(std::vector<double>& p) const {
  const double inv = 1.0 / norm;
  p.resize(cells());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p[static_cast<std::size_t>(j) * nx + i] = buf[axis_t == 0 ? lineOffset(j) + i : lineOffset(i) + j] * inv;
}

void FftPoissonSolver::Impl::divideEigenvalues() {
  for (int s = 0; s < n_s; ++s)
    for (int t = 0; t < ld; ++t) {
      const double lam = ts.lambda[s] + tt.lambda[t];
      double& x = buf[lineOffset(s) + t];
      x = std::abs(lam) < 1e-300 ? 0.0 : x / lam;  // zero mode: zero mean
    }
}

/// buf transformed along t (both axes periodic: along s too) -> the solution transformed along t.
void FftPoissonSolver::Impl::solveTransformed() {
  if (transform_both) {
    fftw_execute(fwd_s);
    divideEigenvalues();
    fftw_execute(bwd_s);
  } else {
    solveTridiagonals(buf.data(), 0, n_s - 1);
  }
}

void FftPoissonSolver::Impl::solve(const std::vector<double>& rhs, std::vector<double>& p) {
  if (rhs.size() != cells()) throw std::invalid_argument("poisson: rhs has the wrong size");
  if (!transform_both) {  // by blocks of lines, as the fused solve (poisson_fft_lines.cpp)
    solve(rhs, p, CellRange{0, nx - 1, 0, ny - 1});
    return;
  }
  wholeForward(rhs);
  solveTransformed();
  fftw_execute(bwd_t);
  scatter(p);
}

/// The rhs gathered into buf and transformed along t by the whole-array plan (both axes periodic).
void FftPoissonSolver::Impl::wholeForward(const std::vector<double>& rhs) {
  gather(rhs);
  fftw_execute(fwd_t);
}

FftPoissonSolver::FftPoissonSolver(int nx, int ny, double dx, double dy, const PoissonBoundary& bc, int threads)
    : PoissonSolver(nx, ny), impl_(std::make_unique<Impl>(nx, ny, dx, dy, bc, threads)) {}
FftPoissonSolver::~FftPoissonSolver() = default;
void FftPoissonSolver::solve(const std::vector<double>& rhs, std::vector<double>& p) { impl_->solve(rhs, p); }
void FftPoissonSolver::solve(PoissonEnds& ends) { impl_->solve(ends); }
void FftPoissonSolver::setThreads(int threads) { impl_->setThreads(threads); }
double FftPoissonSolver::coefficientShare() const { return impl_->coefficientShare(); }
void FftPoissonSolver::solve(const std::vector<double>& rhs, std::vector<double>& p, const CellRange& support) {
  impl_->solve(rhs, p, support);
}
void FftPoissonSolver::solveCoefficients(const std::vector<double>& rhs, const CellRange& support,
                                         std::vector<double>& coeffs) {
  impl_->solveCoefficients(rhs, support, coeffs);
}
void FftPoissonSolver::evaluate(const std::vector<double>& coeffs, const std::vector<CellRange>& windows,
                                std::vector<double>& p) const {
  impl_->evaluate(coeffs, windows, p);
}

}  // namespace ibmfem
