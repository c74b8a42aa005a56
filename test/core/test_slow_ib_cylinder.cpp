// Slow validation (CI only): flow past a circular cylinder, x in [-10, 20] D, y in [-20, 20] D (the
// peers' domain widened to 2.5 % blockage), free-slip sides, 20 cells per D, against the literature bands
// of test/data/ib_references.yaml.
//   Re 40, t = 50 (steady): Cd, the recirculation length L/D, and the surface-integrated drag against the
//   momentum balance over boxes around the body (which does not use the surface retrieval).
//   Re 100, t = 70, kick start, window [40, 70]: mean Cd, Cl amplitude, St.
// Finer runs and the convergence study: docs/validation.md (scripts/run_validation.sh).
#include <gtest/gtest.h>

#include <chrono>

#include "ib_test_utils.h"

using namespace ibmfem;

namespace {
Scene cylinder(const std::string& name) {
  Scene s = loadScene(std::string(IBMFEM_SCENES) + "/" + name + ".yaml");
  s.fluid.threads = 1;  // predictable on a shared 2-core machine (2 OpenMP threads suffer badly from other load)
  return s;
}
}  // namespace

TEST(SlowIbCylinder, Re40SteadyDragAndRecirculationLength) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(cylinder("cylinder_re40"));
  ASSERT_EQ(sim.fluid().grid().nx, 600);  // 20 cells per D
  ASSERT_EQ(sim.fluid().grid().ny, 800);  // +-20 D
  const test::ForceHistory h = test::runRecording(sim, 50.0, 0.5);
  const test::SignalStats cd = test::signalStats(h.t, h.cd, 40.0, 50.0);
  const double l_over_d = test::recirculationLength(sim, Vec2(0, 0), 1.0);
  std::printf("  Re 40, 20 cells/D: Cd %.4f (drift over [40, 50]: %.1e), L/D %.3f, %.0f s wall\n", cd.mean,
              cd.amplitude, l_over_d,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  EXPECT_LT(cd.amplitude, 1e-3);  // steady
  EXPECT_TRUE(test::referenceBand("cylinder_re40", "l_over_d").contains(l_over_d)) << l_over_d;
  EXPECT_TRUE(test::referenceBand("cylinder_re40", "cd").contains(cd.mean)) << cd.mean;
  // The loads read at the surface (pressure at the nearest fluid cell, wall shear from the normal probe)
  // against the drag the flow field itself carries: steady momentum balance over boxes of 3 and 6 D.
  for (double a : {1.5, 3.0}) {
    const double cd_cv = 2.0 * test::controlVolumeForceX(sim, Vec2(0, 0), a);  // 1/2 rho U^2 D = 1/2
    std::printf("  momentum balance over |x|, |y| <= %.1f D: Cd %.4f (surface / balance - 1: %+.2f %%)\n", a, cd_cv,
                100 * (cd.mean / cd_cv - 1));
    EXPECT_NEAR(cd.mean / cd_cv, 1.0, 0.02) << a;
  }
}

TEST(SlowIbCylinder, Re100SheddingDragLiftAndStrouhal) {
  const auto start = std::chrono::steady_clock::now();
  Scene s = cylinder("cylinder_re100_wide");
  ASSERT_TRUE(s.initial.has_kick);
  Simulation sim(s);
  const test::ForceHistory h = test::runRecording(sim, 70.0, 0.05);
  const test::SignalStats cd = test::signalStats(h.t, h.cd, 40.0, 70.0);
  const test::SignalStats cl = test::signalStats(h.t, h.cl, 40.0, 70.0);
  std::printf("  Re 100, 20 cells/D, window [40, 70]: Cd %.4f, Cl amplitude %.4f, St %.4f, %.0f s wall\n", cd.mean,
              cl.amplitude, cl.frequency, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  EXPECT_TRUE(test::referenceBand("cylinder_re100", "cd_mean").contains(cd.mean)) << cd.mean;
  EXPECT_TRUE(test::referenceBand("cylinder_re100", "cl_amp").contains(cl.amplitude)) << cl.amplitude;
  EXPECT_TRUE(test::referenceBand("cylinder_re100", "st").contains(cl.frequency)) << cl.frequency;
  EXPECT_NEAR(cd.frequency, 2 * cl.frequency, 0.01);  // drag oscillates at twice the shedding frequency
}
