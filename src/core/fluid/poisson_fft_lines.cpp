// The FFT Poisson solver by lines (see poisson_fft_impl.h): the Thomas sweeps across the transformed
// lines, the projection's fused solve, and the solves that touch only some lines (a rhs supported near
// the bodies, solutions kept as coefficients and read back on windows).
#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "ibmfem/core/parallel/dispatch.h"
#include "poisson_fft_impl.h"

namespace ibmfem {

namespace {
// One line of the Thomas sweeps across wavenumbers m0..m1 (vectorised across m), compiled per
// vector width (parallel/dispatch.h). x: this line, xq: the previous one of the sweep.
IBMFEM_HOT_KERNEL void eliminateLine(double* x, const double* xq, const double* inv, double off, int m0, int m1) {
#pragma omp simd
  for (int m = m0; m < m1; ++m) x[m] = (x[m] - off * xq[m]) * inv[m];
}
/// The same for a line whose rhs is zero (outside the support: not read).
IBMFEM_HOT_KERNEL void eliminateZeroLine(double* x, const double* xq, const double* inv, double off, int m0, int m1) {
#pragma omp simd
  for (int m = m0; m < m1; ++m) x[m] = -off * xq[m] * inv[m];
}
IBMFEM_HOT_KERNEL void substituteLine(double* x, const double* xq, const double* c, int m0, int m1) {
#pragma omp simd
  for (int m = m0; m < m1; ++m) x[m] -= c[m] * xq[m];
}
IBMFEM_HOT_KERNEL void substituteZeroLine(double* x, const double* xq, const double* c, int m0, int m1) {
#pragma omp simd
  for (int m = m0; m < m1; ++m) x[m] = -c[m] * xq[m];
}
}  // namespace

/// The singular mode's column (lambda = 0 with Neumann at both ends of s): a consistent rhs (zero
/// mean), x[0] pinned, and the zero-mean solution returned. x: the column, lines outside s0..s1 zero.
/// The same twisted factorisation as the sweeps (factorTridiagonals), one wavenumber.
void FftPoissonSolver::Impl::solvePinnedColumn(std::vector<double>& x) const {
  auto removeMean = [&] {
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= n_s;
    for (double& v : x) v -= mean;
  };
  removeMean();
  x[0] = 0.0;
  const int m = pinned_mode;
  auto at = [&](int s) { return lineOffset(s) + m; };
  x[0] *= inv_den[at(0)];
  for (int s = 1; s < split; ++s) x[s] = (x[s] - off * x[s - 1]) * inv_den[at(s)];
  if (split < n_s) {
    x[n_s - 1] *= inv_den[at(n_s - 1)];
    for (int s = n_s - 2; s >= split; --s) x[s] = (x[s] - off * x[s + 1]) * inv_den[at(s)];
    const double lo = (x[split - 1] - cp[at(split - 1)] * x[split]) * inv_join[m];
    x[split] -= cp[at(split)] * lo;
    x[split - 1] = lo;
  }
  for (int s = split - 2; s >= 0; --s) x[s] -= cp[at(s)] * x[s + 1];
  for (int s = split + 1; s < n_s; ++s) x[s] -= cp[at(s)] * x[s - 1];
  removeMean();
}

/// Thomas sweeps on xs (laid out like buf), vectorised across wavenumbers, by the threads' shares of
/// the two halves (sweepShare). The rhs lines outside s0..s1 are taken as zero and are not even read
/// (nor need to be set): the sweeps write them without reading.
void FftPoissonSolver::Impl::solveTridiagonals(double* xs, int s0, int s1) {
  // The pinned mode's mean couples all lines: solve that one column on its own, then put it back
  // over what the sweeps below leave in it.
  std::vector<double> column;
  if (pinned_mode >= 0) {
    column.resize(n_s);
    for (int s = 0; s < n_s; ++s) column[s] = s >= s0 && s <= s1 ? xs[lineOffset(s) + pinned_mode] : 0.0;
    solvePinnedColumn(column);
  }
#pragma omp parallel num_threads(threads)
  sweepShare(xs, s0, s1, omp_get_thread_num(), omp_get_num_threads());
  for (std::size_t s = 0; s < column.size(); ++s) xs[lineOffset(static_cast<int>(s)) + pinned_mode] = column[s];
}

/// The whole twisted sweep, called by every thread of a parallel region: each eliminates its share of
/// the wavenumbers over the lines of its half, all join the halves, each substitutes back over its
/// half. The same arithmetic for every thread count.
void FftPoissonSolver::Impl::sweepShare(double* x, int s0, int s1, int id, int nth) {
  const Share sh = share(id, nth);
  int m0, m1;
  part(sh, 0, ld, m0, m1);
  for (int h = 0; h < 2; ++h)
    if (sh.half < 0 || sh.half == h) eliminateHalf(x, h, s0, s1, m0, m1);
#pragma omp barrier
  joinHalves(x, s0, s1, static_cast<int>(static_cast<long>(ld) * id / nth), static_cast<int>(static_cast<long>(ld) * (id + 1) / nth));
#pragma omp barrier
  for (int h = 0; h < 2; ++h)
    if (sh.half < 0 || sh.half == h) substituteHalf(x, h, s0, s1, m0, m1);
}

/// Forward elimination of half h for the wavenumbers m0..m1-1 of x: the first half from line 0 up to
/// split - 1, the second from line n_s - 1 down to split (eq. of factorTridiagonals). Rhs lines
/// outside s0..s1 are zero; before the first line of the support the eliminated values stay zero.
void FftPoissonSolver::Impl::eliminateHalf(double* x, int h, int s0, int s1, int m0, int m1) const {
  const int dir = h == 0 ? 1 : -1, last = h == 0 ? split - 1 : split;
  const int start = h == 0 ? std::max(0, s0) : std::min(n_s - 1, s1);
  if ((last - start) * dir < 0) return;  // the support does not reach this half
  const std::vector<double>& tail = tail_inv[h];
  byCoefficients(h, start, m0, m1, inv_den, tail, [&](const double* inv, int a, int b) {
    double* xr = x + lineOffset(start);
    for (int m = a; m < b; ++m) xr[m] *= inv[m];
  });
  for (int s = start + dir; (last - s) * dir >= 0; s += dir) {
    double *xr = x + lineOffset(s), *xq = x + lineOffset(s - dir);
    const bool live = s >= s0 && s <= s1;
    byCoefficients(h, s, m0, m1, inv_den, tail, [&](const double* inv, int a, int b) {
      if (live) eliminateLine(xr, xq, inv, off, a, b);
      else eliminateZeroLine(xr, xq, inv, off, a, b);
    });
  }
}

/// The two lines where the halves meet, for m0..m1-1: x[split-1] = y - c z and x[split] = z - a x[split-1]
/// solved together (y, z: the halves' eliminated values there), into join_lo and join_hi.
void FftPoissonSolver::Impl::joinHalves(const double* x, int s0, int s1, int m0, int m1) {
  const std::size_t lo = lineOffset(split - 1);
  const bool live_lo = s0 <= split - 1;
  if (split == n_s) {  // one half: its last line is solved already
    for (int m = m0; m < m1; ++m) join_lo[m] = live_lo ? x[lo + m] : 0.0;
    return;
  }
  const std::size_t hi = lineOffset(split);
  const bool live_hi = s1 >= split;
  for (int m = m0; m < m1; ++m) {
    const double y = live_lo ? x[lo + m] : 0.0, z = live_hi ? x[hi + m] : 0.0;
    join_lo[m] = (y - cp[lo + m] * z) * inv_join[m];
    join_hi[m] = z - cp[hi + m] * join_lo[m];
  }
}

/// Back substitution over half h for m0..m1-1, outwards from the joined lines; lines whose eliminated
/// value was never written (before the support) take the form without it.
void FftPoissonSolver::Impl::substituteHalf(double* x, int h, int s0, int s1, int m0, int m1) const {
  if (h == 1 && split == n_s) return;
  const int dir = h == 0 ? -1 : 1, first = h == 0 ? split - 1 : split, end = h == 0 ? -1 : n_s;
  std::copy((h == 0 ? join_lo : join_hi).begin() + m0, (h == 0 ? join_lo : join_hi).begin() + m1, x + lineOffset(first) + m0);
  for (int s = first + dir; s != end; s += dir) {
    double *xr = x + lineOffset(s), *xq = x + lineOffset(s - dir);
    const bool live = h == 0 ? s >= s0 : s <= s1;  // its eliminated value was written
    byCoefficients(h, s, m0, m1, cp, tail_cp[h], [&](const double* c, int a, int b) {
      if (live) substituteLine(xr, xq, c, a, b);
      else substituteZeroLine(xr, xq, c, a, b);
    });
  }
}

/// The block plans, made on buf, may run on `p` if p is aligned like buf.
bool FftPoissonSolver::Impl::alignedLikeBuf(const double* p) const {
  return fftw_alignment_of(const_cast<double*>(p)) == fftw_alignment_of(const_cast<double*>(buf.data()));
}

/// Lines s0..s1 (clamped) of the support; false when there are none.
bool FftPoissonSolver::Impl::supportLines(const CellRange& sup, int& s0, int& s1) const {
  s0 = std::max(0, axis_t == 0 ? sup.j0 : sup.i0);
  s1 = std::min(n_s - 1, axis_t == 0 ? sup.j1 : sup.i1);
  return s0 <= s1;
}

/// Gathers the rhs lines s0..s1 into x (laid out like buf); the other lines are not touched.
void FftPoissonSolver::Impl::copyLines(const std::vector<double>& rhs, int s0, int s1, double* x) const {
  if (axis_t == 0) {
    for (int j = s0; j <= s1; ++j)
      std::copy(rhs.begin() + static_cast<std::ptrdiff_t>(j) * nx, rhs.begin() + static_cast<std::ptrdiff_t>(j + 1) * nx, x + lineOffset(j));
  } else {
    for (int i = s0; i <= s1; ++i)
      for (int j = 0; j < ny; ++j) x[lineOffset(i) + j] = rhs[static_cast<std::size_t>(j) * nx + i];
  }
}

/// Lines s0..s1 of x (laid out like buf) as a block of cells.
CellBlock FftPoissonSolver::Impl::linesBlock(int s0, int s1, double* x) const {
  double* first = x + lineOffset(s0);
  if (axis_t == 0) return CellBlock{CellRange{0, nx - 1, s0, s1}, first, 1, ld};
  return CellBlock{CellRange{s0, s1, 0, ny - 1}, first, ld, 1};
}

/// Makhoul's scratch lines for every thread of the next parallel region.
void FftPoissonSolver::Impl::ensureScratch() {
  if (makhoul && scratch.size() < static_cast<std::size_t>(threads))
    scratch.resize(threads, std::vector<double>(static_cast<std::size_t>(kBlock) * ldm, 0.0));
}

std::vector<std::pair<int, int>> FftPoissonSolver::Impl::blocksOf(std::vector<std::pair<int, int>> runs) {
  // A plan made on buf runs only on lines aligned like buf's first: with an odd number of doubles per
  // line (a real-to-real axis of odd length), runs start on an even line. The extra line is valid data
  // (a zero rhs line, or coefficients), and the sweeps still skip it.
  if (!makhoul && ld % 2 == 1)
    for (auto& r : runs) r.first -= r.first % 2;
  std::sort(runs.begin(), runs.end());
  std::vector<std::pair<int, int>> merged;
  for (const auto& r : runs) {
    if (!merged.empty() && r.first <= merged.back().second + 1) merged.back().second = std::max(merged.back().second, r.second);
    else merged.push_back(r);
  }
  std::vector<std::pair<int, int>> blocks;
  for (const auto& r : merged)
    for (int s0 = r.first; s0 <= r.second; s0 += kBlock) {
      blocks.emplace_back(s0, std::min(r.second, s0 + kBlock - 1));
      planBlocks(blocks.back().second - s0 + 1, FFTW_ESTIMATE);  // a new length: by estimate (no stall)
    }
  return blocks;
}

/// Transforms the blocks (first, last line; sorted) of x, laid out and aligned like buf, in place along
/// t, each first filled by fill(s0, s1) if given. By the threads of the half where each block starts
/// (Share), with the 1-thread block plans, as the projection's fused solve: the same bits for any
/// thread count, and a DCT-II axis by Makhoul's algorithm.
void FftPoissonSolver::Impl::transformBlocks(double* x, const std::vector<std::pair<int, int>>& blocks, bool forward,
                                             const std::function<void(int, int)>& fill) {
  ensureScratch();
#pragma omp parallel num_threads(threads)
  {
    const int nth = omp_get_num_threads(), id = omp_get_thread_num();
    const Share sh = share(id, nth);
    int lo, hi, k0, k1;
    halfLines(sh.half, lo, hi);
    auto starts_before = [](const std::pair<int, int>& b, int s) { return b.first < s; };
    const auto first = std::lower_bound(blocks.begin(), blocks.end(), lo, starts_before);
    const auto last = std::lower_bound(blocks.begin(), blocks.end(), hi, starts_before);
    part(sh, static_cast<int>(first - blocks.begin()), static_cast<int>(last - blocks.begin()), k0, k1);
    double* scr = makhoul ? scratch[id].data() : nullptr;
    for (int k = k0; k < k1; ++k) {
      if (fill) fill(blocks[k].first, blocks[k].second);
      transformBlock(x, blocks[k].first, blocks[k].second, forward, scr);
    }
  }
}

/// The rhs lines s0..s1 into x (laid out like buf), transformed. The other lines are not touched.
void FftPoissonSolver::Impl::forwardLines(const std::vector<double>& rhs, int s0, int s1, double* x) {
  transformBlocks(x, blocksOf({{s0, s1}}), true, [&](int b0, int b1) { copyLines(rhs, b0, b1, x); });
}

/// buf (the solution transformed along t) transformed back and scattered into p.
void FftPoissonSolver::Impl::backwardAll(std::vector<double>& p) {
  transformBlocks(buf.data(), blocksOf({{0, n_s - 1}}), false, nullptr);
  scatter(p);
}

void FftPoissonSolver::Impl::solveCoefficients(const std::vector<double>& rhs, const CellRange& sup, std::vector<double>& c) {
  if (rhs.size() != cells()) throw std::invalid_argument("poisson: rhs has the wrong size");
  c.resize(buf.size());
  int s0, s1;
  if (!supportLines(sup, s0, s1)) s0 = 0, s1 = n_s - 1;
  if (transform_both) {
    wholeForward(rhs);
    solveTransformed();
    std::copy(buf.begin(), buf.end(), c.begin());
    return;
  }
  // Gather, transform and solve in c itself (if the block plans may run on it): no copy of the whole
  // array and not even a zero fill (the sweeps write the lines outside the support without reading them).
  double* x = alignedLikeBuf(c.data()) ? c.data() : buf.data();
  forwardLines(rhs, s0, s1, x);
  solveTridiagonals(x, s0, s1);
  if (x != c.data()) std::copy(buf.begin(), buf.end(), c.begin());
}

void FftPoissonSolver::Impl::evaluate(const std::vector<double>& c, const std::vector<CellRange>& windows, std::vector<double>& p) {
  if (c.size() != buf.size()) throw std::invalid_argument("poisson: coefficients have the wrong size");
  p.resize(cells());
  if (transform_both) {
    std::copy(c.begin(), c.end(), buf.begin());
    fftw_execute(bwd_t);
  } else {
    std::vector<std::pair<int, int>> runs;  // the lines that cross a window
    for (const CellRange& w : windows) {
      int s0, s1;
      if (supportLines(w, s0, s1)) runs.emplace_back(s0, s1);
    }
    transformBlocks(buf.data(), blocksOf(runs), false, [&](int b0, int b1) {
      std::copy(c.begin() + static_cast<std::ptrdiff_t>(lineOffset(b0)), c.begin() + static_cast<std::ptrdiff_t>(lineOffset(b1 + 1)),
                buf.begin() + static_cast<std::ptrdiff_t>(lineOffset(b0)));
    });
  }
  const double inv = 1.0 / norm;
  for (const CellRange& w : windows) {
    const int i0 = std::max(0, w.i0), i1 = std::min(nx - 1, w.i1), j0 = std::max(0, w.j0), j1 = std::min(ny - 1, w.j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) p[static_cast<std::size_t>(j) * nx + i] = buf[axis_t == 0 ? lineOffset(j) + i : lineOffset(i) + j] * inv;
  }
}

// The transformed lines run along axis_t; line s is the row (axis_t = 0) or column (axis_t = 1) s.
// Only lines that cross the support carry a nonzero rhs, so only they are gathered and transformed
// forward, and the sweeps do not read the other lines.
void FftPoissonSolver::Impl::solve(const std::vector<double>& rhs, std::vector<double>& p, const CellRange& sup) {
  if (rhs.size() != cells()) throw std::invalid_argument("poisson: rhs has the wrong size");
  int s0, s1;
  if (transform_both || !supportLines(sup, s0, s1)) {
    solve(rhs, p);  // no saving to be had
    return;
  }
  forwardLines(rhs, s0, s1, buf.data());
  solveTridiagonals(buf.data(), s0, s1);
  backwardAll(p);
}

void FftPoissonSolver::Impl::solve(PoissonEnds& ends) {
  const double inv = 1.0 / norm;
  if (transform_both) {  // no tridiagonal phase to fuse with: whole-array transforms
    ends.rhs(linesBlock(0, n_s - 1, buf.data()));
    fftw_execute(fwd_t);
    solveTransformed();
    fftw_execute(bwd_t);
    for (double& x : buf) x *= inv;
    ends.solution(linesBlock(0, n_s - 1, buf.data()));
    return;
  }
  // Three phases in one parallel region, each thread on the blocks of lines of its share of the
  // sweep's halves (Share): 1: each block is made and transformed while in cache; 2: the
  // twisted tridiagonal sweeps, each half over its own lines; 3: each block is transformed back and
  // taken while in cache. So a thread's lines stay on its core from the rhs to the pressure. The same
  // arithmetic for every thread count: 1-thread plans of one block, every wavenumber's sweep in the
  // same order.
  double* x = buf.data();
  auto lines = [&](int b, int& s0, int& s1) {
    s0 = b * kBlock;
    s1 = std::min(n_s, s0 + kBlock) - 1;
    return x + lineOffset(s0);
  };
  ensureScratch();
#pragma omp parallel num_threads(threads)
  {
    const int nth = omp_get_num_threads(), id = omp_get_thread_num();
    double* scr = makhoul ? scratch[id].data() : nullptr;
    const Share sh = share(id, nth);
    int lo, hi, b0, b1;  // the half's lines lo..hi-1 are the blocks lo/kBlock .. (its split is a multiple of kBlock)
    halfLines(sh.half, lo, hi);
    part(sh, lo / kBlock, (hi + kBlock - 1) / kBlock, b0, b1);
    for (int b = b0; b < b1; ++b) {
      int s0, s1;
      lines(b, s0, s1);
      ends.rhs(linesBlock(s0, s1, x));
      transformBlock(x, s0, s1, true, scr);
    }
#pragma omp barrier
    if (pinned_mode >= 0) {
#pragma omp single
      {
        pinned.resize(n_s);
        for (int s = 0; s < n_s; ++s) pinned[s] = x[lineOffset(s) + pinned_mode];
        solvePinnedColumn(pinned);
      }
    }
    sweepShare(x, 0, n_s - 1, id, nth);
#pragma omp barrier
    if (pinned_mode >= 0) {
#pragma omp single
      for (int s = 0; s < n_s; ++s) x[lineOffset(s) + pinned_mode] = pinned[s];
    }
    for (int b = b0; b < b1; ++b) {
      int s0, s1;
      double* first = lines(b, s0, s1);
      transformBlock(x, s0, s1, false, scr);
      for (std::size_t v = 0, n = lineOffset(s1 - s0 + 1); v < n; ++v) first[v] *= inv;
      ends.solution(linesBlock(s0, s1, x));
    }
  }
}

void FftPoissonSolver::Impl::transformBlock(double* x, int s0, int s1, bool forward, double* scr) const {
  const int count = s1 - s0 + 1;
  if (makhoul) {
    dctBlock(x + lineOffset(s0), count, forward, scr);
    return;
  }
  runLines(blockPlan(count, forward), forward, x + lineOffset(s0));
}

}  // namespace ibmfem
