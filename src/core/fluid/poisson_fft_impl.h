#pragma once
// The state of the FFT Poisson solver (FftPoissonSolver, poisson.h), private to the core. Set-up, plans
// and the whole-array solve are in poisson_fft.cpp; the tridiagonal sweeps and the solves by lines (the
// projection's fused ends, a supported rhs, coefficients and windows) in poisson_fft_lines.cpp.
//
// Layout: the transformed axis t is the periodic one if there is one; line s of the other axis holds
// `ld` doubles, buf[s * ld + t]. A periodic t uses FFTW's real-to-complex DFT (its SIMD codelets run
// 2.3x faster than the real-to-real R2HC at n = 300 on the development machine), so a line holds the
// n/2 + 1 complex coefficients as ld = 2 (n/2 + 1) doubles; the real and imaginary part of a wavenumber
// share its eigenvalue, so every double of a line is solved on its own, like a real coefficient.

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "ibmfem/core/fluid/poisson.h"

namespace ibmfem {

/// The transform along one axis that diagonalises the 1-D cell-centred Laplacian with its sides.
struct AxisTransform {
  bool r2c = false;  ///< periodic: real-to-complex DFT; otherwise the r2r kinds below
  fftw_r2r_kind forward = FFTW_R2HC, backward = FFTW_HC2R;
  double norm = 1.0;           ///< backward(forward(x)) = norm * x
  int ld = 0;                  ///< doubles per transformed line
  std::vector<double> lambda;  ///< eigenvalue of the 1-D Laplacian per double of a transformed line
  std::vector<char> dead;      ///< doubles that are always zero (r2c: imaginary parts of k = 0 and n/2)
};
/// `allow_r2c` false gives the real-to-real R2HC for a periodic axis (the second axis of a doubly
/// periodic grid, whose lines are already complex).
AxisTransform axisTransform(PoissonBc low, PoissonBc high, int n, double h, bool allow_r2c);

std::mutex& fftwPlannerMutex();  ///< the FFTW planner is not thread-safe

struct FftPoissonSolver::Impl {
  int nx, ny;
  int axis_t, axis_s;  // transformed axis, tridiagonal axis
  int n_t, n_s;
  int ld;              // doubles per line (tt.ld)
  double h_s;
  PoissonBoundary bc;
  bool transform_both;  // both axes periodic: no tridiagonal solve
  int threads;
  AxisTransform tt, ts;
  double norm;
  std::vector<double> buf;          // buf[s * ld + t]
  // The tridiagonal solves across the lines, a twisted factorisation: the lines 0..split-1 are
  // eliminated upwards and split..n_s-1 downwards, and the two halves meet at lines split-1 and split,
  // so each half reads and writes only its own lines (Share). Per (s, m): inv_den the
  // elimination's 1/pivot, cp its multiplier (of x[s+1] in the first half, of x[s-1] in the second).
  int split = 0;
  std::vector<double> cp, inv_den;
  std::vector<double> inv_join;          // per m: 1 / (1 - cp[split-1] cp[split])
  // Away from its half's first line a wavenumber's recursion reaches a fixed point, after which its
  // coefficients repeat to the last bit: the sweeps then read them from one line per half (tail_inv,
  // tail_cp: in L1) instead of the full arrays. tail_from[h][d]: the first m from which every
  // wavenumber has converged d lines into half h (ld: none).
  std::array<std::vector<double>, 2> tail_inv, tail_cp;
  std::array<std::vector<int>, 2> tail_from;
  std::vector<double> join_lo, join_hi;  // per m: the joined lines' solution, between the sweeps' phases
  double off = 0.0;                 // off-diagonal 1/h_s^2
  int pinned_mode = -1;             // singular mode (lambda = 0 with a singular s-direction)
  // Whole-array plans, for a doubly periodic grid only (every other transform runs by blocks of lines,
  // with the 1-thread block plans below). FFTW fixes the thread count of a plan when planning: one set
  // of plans per count used.
  struct Plans {
    fftw_plan fwd_t = nullptr, bwd_t = nullptr, fwd_s = nullptr, bwd_s = nullptr;
  };
  std::map<int, Plans> plans_by_threads;
  Plans* plans = nullptr;  // those of `threads`
  fftw_plan fwd_t = nullptr, bwd_t = nullptr, fwd_s = nullptr, bwd_s = nullptr;  // copies of plans->...
  // Every transform but a doubly periodic grid's works in blocks of at most kBlock lines (made and
  // transformed while in cache), with 1-thread plans per block length, run by our own threads: the
  // fused solve's full blocks and the last, shorter one planned at start-up, the lengths that runs of
  // lines near the bodies end on by estimate on first use. For a DCT-II axis they are the plans of
  // Makhoul's DFT on scratch lines, otherwise plans on buf's lines. [0]: forward, [1]: backward.
  static constexpr int kBlock = 32;
  std::map<int, std::array<fftw_plan, 2>> block_plans;
  std::vector<double> pinned;  // the singular mode's column in the fused solve
  // A DCT-II axis (Neumann at both ends of t) in the fused solve: Makhoul's algorithm, a real-to-complex
  // DFT of the reordered line with a twiddle after it, since FFTW's own REDFT10 runs 3.6x slower than
  // its r2c at n = 400 on the development machine (poisson_fft_dct.cpp). The coefficients are REDFT10's.
  bool makhoul = false;
  int ldm = 0;                               // doubles per scratch line: 2 (n_t/2 + 1)
  std::vector<double> tw_cos, tw_sin;        // cos, sin(pi k / (2 n_t)), k = 0 .. n_t/2
  std::vector<std::vector<double>> scratch;  // per thread: kBlock scratch lines

  Impl(int nx_, int ny_, double dx, double dy, const PoissonBoundary& bc_, int threads_);
  ~Impl();

  // poisson_fft.cpp: plans, factorisation, whole-array solve
  unsigned planFlags() const;
  fftw_plan planLines(int count, bool forward, unsigned flags);  ///< `count` lines of buf, 1 = stride
  void runLines(fftw_plan p, bool forward, double* x) const;    ///< a planLines plan on lines at x
  void setThreads(int n);
  void makePlans();
  void makeBlockPlans();
  /// The block plans of `count` lines, planned with `flags` if there are none (takes the planner lock;
  /// not inside a parallel region).
  void planBlocks(int count, unsigned flags);
  void factorTridiagonals();
  void gather(const std::vector<double>& rhs);
  void scatter(std::vector<double>& p) const;
  void divideEigenvalues();
  void solveTransformed();
  void solve(const std::vector<double>& rhs, std::vector<double>& p);
  void wholeForward(const std::vector<double>& rhs);

  // poisson_fft_lines.cpp: sweeps and solves by lines
  void solvePinnedColumn(std::vector<double>& x) const;
  void solveTridiagonals(double* xs, int s0, int s1);
  void sweepShare(double* x, int s0, int s1, int id, int nth);  ///< inside a parallel region, by every thread
  void eliminateHalf(double* x, int h, int s0, int s1, int m0, int m1) const;
  void joinHalves(const double* x, int s0, int s1, int m0, int m1);
  void substituteHalf(double* x, int h, int s0, int s1, int m0, int m1) const;
  void findTails(const std::array<std::vector<int>, 2>& converged);
  /// Calls k(coefficients, mlo, mhi) over m0..m1-1 of line s of half h: `full`'s line (indexed by m)
  /// where the coefficients still change, the half's constant `tail` where they have converged.
  template <class Kernel>
  void byCoefficients(int h, int s, int m0, int m1, const std::vector<double>& full, const std::vector<double>& tail,
                      Kernel&& k) const {
    const int ms = std::clamp(tail_from[h][h == 0 ? s : n_s - 1 - s], m0, m1);
    if (m0 < ms) k(full.data() + lineOffset(s), m0, ms);
    if (ms < m1) k(tail.data(), ms, m1);
  }
  /// The share of (line, wavenumber) pairs whose sweeps read the full coefficient arrays (bench_fluid's
  /// byte count).
  double coefficientShare() const;
  /// Who works on which half of the lines: with one thread that thread on both (half -1); with more,
  /// the first nth/2 threads share the first half and the others the second, so that a thread's lines
  /// stay on its core from the rhs through the sweeps to the pressure (data the other core wrote last
  /// cost about twice as much per pass on the 2-vCPU development VM in some host placements). With
  /// one half (split = n_s) all threads share it.
  struct Share {
    int half = -1, rank = 0, size = 1;
  };
  Share share(int id, int nth) const {
    if (nth <= 1) return Share{};
    if (split >= n_s) return Share{0, id, nth};
    const int first = nth / 2;
    return id < first ? Share{0, id, first} : Share{1, id - first, nth - first};
  }
  /// Lines lo .. hi - 1 of half h (-1: all).
  void halfLines(int h, int& lo, int& hi) const {
    lo = h == 1 ? split : 0;
    hi = h == 0 ? split : n_s;
  }
  /// The even part of lo .. hi - 1 that `s` takes: c0 .. c1 - 1.
  static void part(const Share& s, int lo, int hi, int& c0, int& c1) {
    c0 = lo + static_cast<int>(static_cast<long>(hi - lo) * s.rank / s.size);
    c1 = lo + static_cast<int>(static_cast<long>(hi - lo) * (s.rank + 1) / s.size);
  }
  bool alignedLikeBuf(const double* p) const;
  bool supportLines(const CellRange& sup, int& s0, int& s1) const;
  void copyLines(const std::vector<double>& rhs, int s0, int s1, double* x) const;
  /// Runs of lines (first, last) cut into blocks of kBlock lines from each run's first; their lengths planned.
  std::vector<std::pair<int, int>> blocksOf(std::vector<std::pair<int, int>> runs);
  void ensureScratch();
  void transformBlocks(double* x, const std::vector<std::pair<int, int>>& blocks, bool forward,
                       const std::function<void(int, int)>& fill);
  void forwardLines(const std::vector<double>& rhs, int s0, int s1, double* x);
  void backwardAll(std::vector<double>& p);
  CellBlock linesBlock(int s0, int s1, double* x) const;
  void solveCoefficients(const std::vector<double>& rhs, const CellRange& sup, std::vector<double>& c);
  void evaluate(const std::vector<double>& c, const std::vector<CellRange>& windows, std::vector<double>& p);
  void solve(const std::vector<double>& rhs, std::vector<double>& p, const CellRange& sup);
  void solve(PoissonEnds& ends);
  /// Lines s0..s1 of x (a block of the fused solve) transformed along t in place, on scratch `scr`.
  void transformBlock(double* x, int s0, int s1, bool forward, double* scr) const;

  // poisson_fft_dct.cpp
  void makeDctPlans();
  void dctBlock(double* lines, int count, bool forward, double* scr) const;
  std::array<fftw_plan, 2> planDct(int count, unsigned flags);  ///< Makhoul's DFTs of `count` scratch lines

  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny; }
  /// Lines in a full block and in the last, shorter one (0: none): the fused solve's block lengths.
  std::array<int, 2> blockCounts() const { return {std::min(kBlock, n_s), n_s > kBlock ? n_s % kBlock : 0}; }
  fftw_plan blockPlan(int count, bool forward) const { return block_plans.at(count)[forward ? 0 : 1]; }
  std::size_t lineOffset(int s) const { return static_cast<std::size_t>(s) * ld; }
};

}  // namespace ibmfem
