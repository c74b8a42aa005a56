// Fluid step benchmark on the thesis's FSI scene (§4.1): 400 x 300 cells over 10 x 7.5, dt = 0.003,
// uniform inflow, convective outflow, periodic top/bottom. Prints ns per cell-step (median of runs),
// the real-time factor and phase shares for each thread mode (1, 2, auto = the thread tuner), each
// beside the machine's load average, a STREAM triad measured in the same period with the same threads
// and the threads' throughput on in-cache work (a shared machine's bandwidth and cores vary: a figure
// means little without them), then
// the Poisson solver comparison and peak memory.
//
// usage: bench_fluid [STEPS] [--threads LIST] [--grid NXxNY] [--triad] [--no-poisson]
//   STEPS     steps per timed run (default 200; 5 runs, median)
//   LIST      comma-separated thread modes: 1, 2, ..., auto (default 1,2,auto)
//   NXxNY     cells over the same 10 x 7.5 domain (default 400x300, the thesis grid); dt scaled with dx
//   --triad   only the triad (1 and 2 threads) and the load, for scripts/bench.sh
// Lines starting with "BENCH " are key=value records that scripts/bench.sh collects.
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ibmfem/core/fluid/fluid.h"
#include "ibmfem/core/parallel/aligned.h"

using namespace ibmfem;
using Clock = std::chrono::steady_clock;

namespace {

// The fluid step's memory traffic, counted pass by pass: 8 B for each double a pass reads or writes
// per cell (stencil neighbours and a block of lines just made come from cache). The triad time for this
// many bytes is the step's bandwidth ceiling for its own pass structure. The health checks
// (FluidSolver::diagnose, 24 B) and the immersed boundary run outside this benchmark's step.
struct Pass {
  std::string what;
  double bytes;
};
// The sweeps' Thomas coefficients (1/den and c, 16 B) are read only where a wavenumber's recursion has
// not yet reached its fixed point; elsewhere they come from one line in cache (poisson_fft_impl.h).
// `share`: that part of the (line, wavenumber) pairs, FftPoissonSolver::coefficientShare.
std::vector<Pass> countedPasses(double share) {
  return {
      {"predict: H and the AB2 update in one pass (u, v, H_old read; H, u, v written)", 64},
      {"Poisson rhs and forward transform, per block of lines (u, v read; the line written)", 24},
      {"tridiagonal sweeps, forward and back (the line read and written twice)", 32},
      {"Thomas coefficients 1/den and c where not yet converged (" + std::to_string(share).substr(0, 5) + " of 16 B)", 16 * share},
      {"backward transform and pressure, per block of lines (line read; p written)", 16},
      {"velocity correction (p read; u, v read and written)", 40},
  };
}
// The step before the fused passes, counted the same way: computeH 32, AB2 update 64, divergence 24,
// gather (transpose) 16, FFT 16, sweeps 48, inverse FFT 16, scatter 16, copy into p 16, correction 40.
constexpr double kBytesBefore = 288.0;
constexpr int kPassesBefore = 10;

double g_counted_bytes = 0.0;  // per cell-step, for the bench's grid (set in main)

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// CPU time of the process, all threads [s]: with one thread it leaves out the time the step was
/// descheduled, so it varies less than wall time on a shared machine (cache and memory contention
/// still show).
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// The 1-minute load average (Linux), or -1 where there is none.
double loadAverage() {
  std::ifstream f("/proc/loadavg");
  double l = -1.0;
  f >> l;
  return f ? l : -1.0;
}

/// STREAM triad a = b + q c over 3 x 32 MB (beyond any cache), best of 5, in GB/s (24 B per element
/// counted, as STREAM does).
double triadGBps(int threads) {
  static const long n = 1L << 22;
  static std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < n; ++i) { a[i] = 0.0; b[i] = 1.0; c[i] = 2.0; }  // first touch by the threads that use them
  double best = 1e300;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = Clock::now();
    const double q = 3.0;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + q * c[i];
    best = std::min(best, seconds(t0));
  }
  if (a[n / 2] != 7.0) std::fprintf(stderr, "triad: wrong result\n");
  return 24.0 * n / best * 1e-9;
}

/// Throughput of `threads` threads on work that stays in each core's L1 (a 16 KB array per thread,
/// 4000 sweeps of an independent multiply-add), relative to one thread: threads x t(1) / t(threads),
/// best of 3. About 2 for two whole cores; near 1.3 when the host runs the two vCPUs as hyperthreads of
/// one core (seen on the development VM, the same hour as 1.8 at other times), which caps any
/// compute-bound step's gain whatever the code does.
double inCacheScaling(int threads) {
  auto run = [](int nth) {
    double best = 1e300;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = Clock::now();
#pragma omp parallel num_threads(nth)
      {
        std::vector<double> x(2048, 1.0);
        for (int rep = 0; rep < 4000; ++rep) {
#pragma omp simd
          for (std::size_t i = 0; i < x.size(); ++i) x[i] = x[i] * 0.999999 + 1e-6;
        }
        if (x[7] < 0.0) std::fprintf(stderr, "in-cache probe: wrong result\n");
      }
      best = std::min(best, seconds(t0));
    }
    return best;
  };
  return threads * run(1) / run(threads);
}

/// The host-state probe (twelfth session): two threads updating a 400 x 300 array split into halves of
/// every row, against split into halves of the rows; the time ratio rows / halves of rows. On the 2-vCPU
/// development VM it read 0.75 while two threads ran the fluid step at 3.4 ns/cell-step (1.8x one), and
/// 0.24-0.27 in the host placement where they ran it at 5.3-5.5 (1.1x one) (the step's data crosses
/// between the cores where its decompositions change, README "Twelfth session"). 1.0 with one thread.
double rowSharing(int threads) {
  if (threads < 2) return 1.0;
  const int nx = 400, ny = 300, sx = 408;
  AlignedVector a(static_cast<std::size_t>(sx) * ny, 1.0), b(a.size(), 0.5);
  auto run = [&](bool halves_of_rows) {
    double best = 1e300;
    for (int r = 0; r < 50; ++r) {
      const auto t0 = Clock::now();
#pragma omp parallel num_threads(threads)
      {
        const int nth = omp_get_num_threads(), id = omp_get_thread_num();
        const int j0 = halves_of_rows ? ny * id / nth : 0, j1 = halves_of_rows ? ny * (id + 1) / nth : ny;
        const int i0 = halves_of_rows ? 0 : nx * id / nth, i1 = halves_of_rows ? nx : nx * (id + 1) / nth;
        for (int j = j0; j < j1; ++j) {
          double* ar = a.data() + static_cast<std::size_t>(j) * sx;
          const double* br = b.data() + static_cast<std::size_t>(j) * sx;
#pragma omp simd
          for (int i = i0; i < i1; ++i) ar[i] += br[i] * 1e-9;
        }
      }
      best = std::min(best, seconds(t0));
    }
    return best;
  };
  run(true);  // warm
  return run(true) / run(false);
}

FluidParams thesisParams(const std::string& mode) {
  FluidParams p;
  p.rho = 1.0;
  p.nu = 0.002;  // Re = 500 with U0 = 1, chord 1
  p.threads_auto = mode == "auto";
  p.threads = p.threads_auto ? std::min(64, availableProcessors()) : std::max(1, std::atoi(mode.c_str()));
  p.bc.side[kLeft].type = BcType::Inflow;
  p.bc.side[kLeft].speed = 1.0;
  p.bc.side[kRight].type = BcType::ConvectiveOutflow;
  p.bc.side[kBottom].type = BcType::Periodic;
  p.bc.side[kTop].type = BcType::Periodic;
  return p;
}

void step(FluidSolver& f, double dt) {
  const auto timed = f.timeStep();  // the thread tuner's choice for auto (as Simulation::step does)
  f.predict(dt);
  f.project(dt);
}

/// One thread mode: median seconds per step over `runs` runs of `steps` steps, and the phase shares.
void benchMode(const Grid& g, const std::string& mode, int steps, int runs, double dt) {
  const double load0 = loadAverage();
  const int triad_threads = mode == "auto" ? std::min(64, availableProcessors()) : std::max(1, std::atoi(mode.c_str()));
  const double triad0 = triadGBps(triad_threads);
  const double scaling = triad_threads > 1 ? inCacheScaling(triad_threads) : 1.0;
  const double sharing = rowSharing(triad_threads);
  FluidSolver f(g, thesisParams(mode));
  for (int j = -1; j <= g.ny + 1; ++j)
    for (int i = -1; i <= g.nx + 1; ++i) {  // a sheared, vortical start so the advection has work to do
      const Vec2 x = g.position(i, j, Location::FaceX);
      f.velocity()[0](i, j) = 1.0 + 0.1 * std::sin(x.y());
      f.velocity()[1](i, j) = 0.1 * std::sin(x.x());
    }
  f.applyBoundaryConditions();
  for (int s = 0; s < 20; ++s) step(f, dt);  // warm-up (and the tuner's first trial)
  std::vector<double> per_step, cpu_per_step;
  const FluidSolver::PhaseTimes t0 = f.phaseTimes();
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    const double cpu0 = cpuSeconds();
    for (int s = 0; s < steps; ++s) step(f, dt);
    per_step.push_back(seconds(start) / steps);
    cpu_per_step.push_back((cpuSeconds() - cpu0) / steps);
  }
  const FluidSolver::PhaseTimes t1 = f.phaseTimes();
  // auto: the triad at the count the tuner kept (the one the step ran with), measured after the run.
  const double triad = f.threadTuner() ? triadGBps(f.activeThreads()) : std::min(triad0, triadGBps(triad_threads));
  const double load1 = loadAverage();
  const double pr = t1.predict - t0.predict, po = t1.poisson - t0.poisson, bo = t1.boundary - t0.boundary;
  const double tot = pr + po + bo, m = median(per_step), ns = m / g.cells() * 1e9;
  const double ceiling_ns = g_counted_bytes / triad;  // bytes / (GB/s) = ns
  std::string tuned;
  if (const ThreadTuner* t = f.threadTuner())
    tuned = " [tuner: " + std::to_string(t->stepsAt(1)) + " steps at 1, " + std::to_string(t->stepsAt(triad_threads)) +
            " at " + std::to_string(triad_threads) + ", kept " + std::to_string(t->kept()) + "]";
  std::printf("threads %s: %.2f ns/cell-step, %.3f ms/step, real-time factor %.3f | advection+diffusion %.0f%%, "
              "Poisson (incl. divergence) %.0f%%, boundaries+correction %.0f%% | triad %.1f GB/s (%d threads): "
              "%.0f B/cell-step at that rate = %.2f ns, %.2f of the ceiling | in-cache throughput of %d threads "
              "%.2fx one | row sharing %.2f | load %.2f -> %.2f%s\n",
              mode.c_str(), ns, m * 1e3, dt / m, 100 * pr / tot, 100 * po / tot, 100 * bo / tot, triad,
              f.threadTuner() ? f.activeThreads() : triad_threads,
              g_counted_bytes, ceiling_ns, ceiling_ns / ns, triad_threads, scaling, sharing, load0, load1, tuned.c_str());
  const double timed_steps = static_cast<double>(runs) * steps;
  std::printf("BENCH fluid threads=%s ns_cell_step=%.3f ms_step=%.4f rtf=%.3f predict_ms=%.4f poisson_ms=%.4f "
              "cpu_ms_step=%.4f triad_gbs=%.2f ceiling_share=%.3f core_scaling=%.2f row_sharing=%.2f load0=%.2f load1=%.2f\n",
              mode.c_str(), ns, m * 1e3, dt / m, pr / timed_steps * 1e3, po / timed_steps * 1e3, median(cpu_per_step) * 1e3,
              triad, ceiling_ns / ns, scaling, sharing, load0, load1);
}

void benchPoisson(const Grid& g) {
  for (PoissonMethod method : {PoissonMethod::Fft, PoissonMethod::Cholmod}) {
    const auto t_setup = Clock::now();
    auto solver = makePoissonSolver(method, g.nx, g.ny, g.dx, g.dy, thesisParams("1").bc.poisson(), 1);
    const double setup = seconds(t_setup);
    std::vector<double> rhs(g.cells()), p;
    for (long k = 0; k < g.cells(); ++k) rhs[k] = std::sin(0.001 * k) - std::sin(0.001 * (g.cells() - 1 - k));
    std::vector<double> times;
    for (int r = 0; r < 21; ++r) {
      const auto s = Clock::now();
      solver->solve(rhs, p);
      times.push_back(seconds(s));
    }
    std::printf("Poisson %-18s 1 thread: %.3f ms per solve (median of 21), set-up %.3f s | load %.2f\n",
                solver->name().c_str(), median(times) * 1e3, setup, loadAverage());
  }
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 200;
  std::vector<std::string> modes = {"1", "2", "auto"};
  bool triad_only = false, poisson = true;
  int nx = 400, ny = 300;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) modes = split(argv[++i]);
    else if (a == "--triad") triad_only = true;
    else if (a == "--no-poisson") poisson = false;
    else if (a == "--grid" && i + 1 < argc && std::sscanf(argv[i + 1], "%dx%d", &nx, &ny) == 2 && nx > 1 && ny > 1) ++i;
    else if (std::atoi(a.c_str()) > 0) steps = std::atoi(a.c_str());
    else { std::fprintf(stderr, "usage: bench_fluid [STEPS] [--threads 1,2,auto] [--grid NXxNY] [--triad] [--no-poisson]\n"); return 2; }
  }
  if (triad_only) {
    const double load = loadAverage(), t1 = triadGBps(1), t2 = triadGBps(2);
    std::printf("BENCH triad gbs1=%.2f gbs2=%.2f load=%.2f\n", t1, t2, load);
    return 0;
  }
  const int runs = 5;
  const double dt = 0.003 * 400.0 / nx;  // the thesis's CFL
  const Grid g(nx, ny, 10.0, 7.5);
  std::printf("fluid step benchmark: %d x %d cells, dt = %g, %d steps x %d runs (median), after a warm-up; %d processors\n",
              nx, ny, dt, steps, runs, availableProcessors());
  const FftPoissonSolver fft(g.nx, g.ny, g.dx, g.dy, thesisParams("1").bc.poisson(), 1);
  const std::vector<Pass> passes = countedPasses(fft.coefficientShare());
  for (const Pass& p : passes) g_counted_bytes += p.bytes;
  const int sweeps_and_coefficients = 1;  // counted as one pass
  const std::size_t n_passes = passes.size() - sweeps_and_coefficients;
  std::printf("counted memory traffic: %.0f B/cell-step in %zu passes (before the fused passes: %.0f B in %d)\n",
              g_counted_bytes, n_passes, kBytesBefore, kPassesBefore);
  for (const Pass& p : passes) std::printf("  %5.1f B  %s\n", p.bytes, p.what.c_str());
  std::printf("BENCH bytes counted=%.0f before=%.0f passes=%zu passes_before=%d\n", g_counted_bytes, kBytesBefore,
              n_passes, kPassesBefore);
  for (const std::string& mode : modes) benchMode(g, mode, steps, runs, dt);
  if (poisson) benchPoisson(g);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak memory (max RSS): %.1f MB\n", ru.ru_maxrss / 1024.0);
  return 0;
}
