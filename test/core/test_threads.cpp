// solver.threads: auto. The thread tuner's decisions on synthetic step times (quiet machine: more
// threads kept; oversubscribed: a losing trial stops at its first step and the trials cost at most the
// overhead share; load arriving later: back to one thread), and a simulation whose tuner switches
// between 1 and 2 threads gives rows and fields bit-identical to one thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>

#include "ibmfem/core/io/scene.h"
#include "ibmfem/core/io/yaml_reader.h"
#include "ibmfem/core/parallel/thread_tuner.h"
#include "ibmfem/core/simulation.h"

using namespace ibmfem;

namespace {

/// A tuner that sees no load average (every trial runs), as on a quiet machine.
ThreadTuner quietTuner(const ThreadTunerParams& p = ThreadTunerParams{}) {
  ThreadTuner t(p);
  t.setLoadProbe([] { return -1.0; });
  return t;
}

/// Runs `steps` steps through the tuner; step_time(threads, step) is the duration of a step.
/// Returns the total time spent.
double drive(ThreadTuner& t, long steps, const std::function<double(int, long)>& step_time) {
  double total = 0.0;
  for (long k = 0; k < steps; ++k) {
    const double s = step_time(t.threads(), k);
    total += s;
    t.record(s);
  }
  return total;
}


/// `steps` steps of the scene, every row kept.
std::unique_ptr<Simulation> runRows(const Scene& sc, int steps, std::vector<std::vector<double>>& rows) {
  auto sim = std::make_unique<Simulation>(sc);
  for (int k = 0; k < steps; ++k) {
    sim->step();
    rows.push_back(sim->currentRow().values);
  }
  return sim;
}

/// Every row and the final velocity and pressure of two runs, bit for bit.
void expectSameBits(const std::vector<std::vector<double>>& rows1, const std::vector<std::vector<double>>& rows2,
                    const Simulation& one, const Simulation& two) {
  ASSERT_EQ(rows1.size(), rows2.size());
  for (std::size_t r = 0; r < rows1.size(); ++r) {
    ASSERT_EQ(rows1[r].size(), rows2[r].size());
    EXPECT_EQ(0, std::memcmp(rows1[r].data(), rows2[r].data(), rows1[r].size() * sizeof(double))) << "row " << r;
  }
  for (int a = 0; a < 2; ++a) {
    const Field& u1 = one.fluid().velocity()[a];
    const Field& u2 = two.fluid().velocity()[a];
    EXPECT_EQ(0, std::memcmp(u1.data(), u2.data(), u1.size() * sizeof(double))) << "velocity " << a;
  }
  EXPECT_EQ(0, std::memcmp(one.fluid().pressure().data(), two.fluid().pressure().data(),
                           one.fluid().pressure().size() * sizeof(double)));
}
}  // namespace

TEST(ThreadTuner, QuietMachineKeepsMoreThreads) {
  ThreadTuner t = quietTuner();
  EXPECT_EQ(t.threads(), 1);  // starts safe
  drive(t, 200, [](int n, long) { return n == 2 ? 0.6e-3 : 1.0e-3; });
  EXPECT_EQ(t.kept(), 2);
  EXPECT_GT(t.stepsAt(2), 180);
}

TEST(ThreadTuner, TiesGoToOneThread) {
  ThreadTuner t = quietTuner();
  drive(t, 200, [](int n, long) { return n == 2 ? 0.98e-3 : 1.0e-3; });  // 2 % faster: below the 5 % margin
  EXPECT_EQ(t.kept(), 1);
}

TEST(ThreadTuner, OversubscribedMachineStaysAtOneThreadCheaply) {
  ThreadTunerParams p;
  ThreadTuner t = quietTuner(p);  // the load average does not tell (measured trials only)
  // Two threads 15x slower (the collapse measured with a compiler running beside the run).
  const double total = drive(t, 20000, [](int n, long) { return n == 2 ? 15e-3 : 1e-3; });
  EXPECT_EQ(t.kept(), 1);
  EXPECT_GE(t.trials(), 2);  // it keeps looking
  EXPECT_EQ(t.stepsAt(2), t.trials());  // every trial stopped after its first step
  const double one_thread = 20000 * 1e-3;
  EXPECT_LT(total / one_thread - 1.0, p.overhead + 0.01);  // the trials cost about `overhead` at most
}

TEST(ThreadTuner, LoadArrivingLaterSendsItBackToOneThread) {
  ThreadTuner t = quietTuner();
  auto time = [](int n, long k) {
    const bool loaded = k >= 500;
    if (n == 1) return loaded ? 1.2e-3 : 1.0e-3;
    return loaded ? 8e-3 : 0.6e-3;
  };
  drive(t, 500, time);
  ASSERT_EQ(t.kept(), 2);
  long k = 500;
  for (; k < 700 && t.kept() == 2; ++k) t.record(time(t.threads(), k));
  EXPECT_EQ(t.kept(), 1);
  EXPECT_LT(k, 500 + ThreadTunerParams{}.min_interval + 2 * ThreadTunerParams{}.trial_steps + 1);
}

TEST(ThreadTuner, NoTrialOfMoreThreadsWhileTheLoadFillsTheProcessors) {
  ThreadTunerParams p;
  p.processors = 2;
  ThreadTuner t(p);
  double load = 3.0;  // ourselves (1) and two busy processes
  t.setLoadProbe([&] { return load; });
  drive(t, 1000, [](int n, long) { return n == 2 ? 15e-3 : 1e-3; });
  EXPECT_EQ(t.stepsAt(2), 0);  // not even one slow step
  EXPECT_GT(t.skipped(), 5);
  load = 1.2;  // the others went away: ours and a little
  drive(t, 200, [](int n, long) { return n == 2 ? 0.6e-3 : 1e-3; });
  EXPECT_EQ(t.kept(), 2);
}

// Programs that started just before the run are not in the 1-minute average yet (two busy loops started
// 2 s earlier read 0.1 there), but they are runnable now: no trial of more threads then either.
TEST(ThreadTuner, ProgramsRunnableNowCountBeforeTheAverageSeesThem) {
  ThreadTunerParams p;
  p.processors = 2;
  ThreadTuner t(p);
  double runnable = 3.0;  // ourselves and two busy processes
  t.setLoadProbe([] { return 0.1; }, [&] { return runnable; });
  drive(t, 1000, [](int n, long) { return n == 2 ? 15e-3 : 1e-3; });
  EXPECT_EQ(t.stepsAt(2), 0);
  EXPECT_GT(t.skipped(), 5);
  runnable = 1.0;  // only ours
  drive(t, 200, [](int n, long) { return n == 2 ? 0.6e-3 : 1e-3; });
  EXPECT_EQ(t.kept(), 2);
}

// Our own two threads stay in the 1-minute load average for a while after we drop to one: that must
// not read as another program's load (else one noisy trial would keep a quiet machine at 1 thread).
TEST(ThreadTuner, OwnThreadsInTheLoadAverageAreNotOtherLoad) {
  ThreadTunerParams p;
  p.processors = 2;
  ThreadTuner t(p);
  double load = 1.0;
  t.setLoadProbe([&] { return load; });
  drive(t, 300, [](int n, long) { return n == 2 ? 0.6e-3 : 1e-3; });
  ASSERT_EQ(t.kept(), 2);
  load = 2.0;  // ours
  long k = 0;
  for (; k < 1000 && t.kept() == 2; ++k) t.record(t.threads() == 1 ? 0.4e-3 : 0.6e-3);  // a noisy period favours 1
  ASSERT_EQ(t.kept(), 1);
  for (k = 0; k < 1000 && t.kept() == 1; ++k) t.record(t.threads() == 2 ? 0.6e-3 : 1e-3);
  EXPECT_EQ(t.kept(), 2);
  EXPECT_EQ(t.skipped(), 0);
}

TEST(ThreadTuner, RejectsBadParameters) {
  ThreadTunerParams p;
  p.trial_steps = 0;
  EXPECT_THROW(ThreadTuner{p}, std::invalid_argument);
  p = ThreadTunerParams{};
  p.abort_ratio = 1.0;
  EXPECT_THROW(ThreadTuner{p}, std::invalid_argument);
}

TEST(ThreadsAuto, SceneDefaultIsAutoAndNumbersStayFixed) {
  const std::string base = "domain: {size: [1.0, 1.0]}\ngrid: {cells: [8, 8]}\ntime: {dt: 0.01, end: 1.0}\nfluid: {rho: 1.0, nu: 0.01}\n"
      "boundary: {left: {type: no_slip_wall}, right: {type: no_slip_wall}, bottom: {type: no_slip_wall}, top: {type: no_slip_wall}}\n";
  EXPECT_TRUE(parseScene(base).fluid.threads_auto);
  EXPECT_TRUE(parseScene(base + "solver: {threads: auto}\n").fluid.threads_auto);
  const Scene fixed = parseScene(base + "solver: {threads: 3}\n");
  EXPECT_FALSE(fixed.fluid.threads_auto);
  EXPECT_EQ(fixed.fluid.threads, 3);
  EXPECT_THROW(parseScene(base + "solver: {threads: many}\n"), SceneError);
  EXPECT_NE(parseScene(base).toYaml().find("threads: auto"), std::string::npos);
}

// The elastic airfoil (immersed boundary, FEM solid, FFT Poisson) with a tuner forced to switch
// between 1 and 2 threads every few steps: every row and the final fields equal a 1-thread run's bit
// for bit (both counts run the same element-wise loops and max-reductions, and every transform runs by
// blocks with 1-thread FFTW plans, poisson_fft_impl.h).
TEST(ThreadsAuto, SwitchingThreadsGivesTheSameRowsAsOneThread) {
  const Scene s = loadScene(std::string(IBMFEM_SCENES) + "/airfoil_coarse_elastic.yaml");
  auto run = [&](bool automatic, std::vector<std::vector<double>>& rows) {
    Scene sc = s;
    sc.fluid.threads_auto = automatic;
    sc.fluid.threads = automatic ? 2 : 1;
    sc.fluid.tuner.trial_steps = 1;
    sc.fluid.tuner.min_interval = 1;
    sc.fluid.tuner.max_interval = 2;
    sc.fluid.tuner.margin = 0.0;
    sc.fluid.tuner.abort_ratio = 1e9;  // never stop a trial early: both counts run many steps
    sc.fluid.tuner.free_slack = 1e9;   // nor skip one for the load
    return runRows(sc, 40, rows);
  };
  std::vector<std::vector<double>> rows1, rows_auto;
  const auto one = run(false, rows1);
  const auto tuned = run(true, rows_auto);
  EXPECT_EQ(one->fluid().threadTuner(), nullptr);
  ASSERT_NE(tuned->fluid().threadTuner(), nullptr);
  EXPECT_GT(tuned->fluid().threadTuner()->stepsAt(1), 10);
  EXPECT_GT(tuned->fluid().threadTuner()->stepsAt(2), 10);
  expectSameBits(rows1, rows_auto, *one, *tuned);
}

// The shipped default scene (400 x 300, the windowed correction's supported solves and windows on
// runs of lines whose lengths FFTW's threaded plans used to split differently, the nonlinear solid):
// 2 threads give every row of 120 steps and the final fields of 1 thread, bit for bit (before, the rows
// parted after 50-60 steps).
TEST(Threads, TheDefaultSceneAtTwoThreadsIsOneThreadsBitForBit) {
  // Planned by estimate, so that both runs plan alike (measured plans may differ from run to run).
  setenv("IBMFEM_FFTW_PLANNER", "estimate", 1);
  const Scene s = loadScene(std::string(IBMFEM_SCENES) + "/default.yaml");
  const int kSteps = 120;
  auto run = [&](int threads, std::vector<std::vector<double>>& rows) {
    Scene sc = s;
    sc.fluid.threads_auto = false;
    sc.fluid.threads = threads;
    return runRows(sc, kSteps, rows);
  };
  std::vector<std::vector<double>> rows1, rows2;
  const auto one = run(1, rows1);
  const auto two = run(2, rows2);
  expectSameBits(rows1, rows2, *one, *two);
  unsetenv("IBMFEM_FFTW_PLANNER");
}
