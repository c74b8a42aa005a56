// Slow validation (CI only): rigid NACA 0012 at Re = 500 in the thesis's FSI domain (§4.1, 400 x 300,
// dt = 0.003, periodic top/bottom), config/scenes/naca0012_re500_{a0,m5_rigid}.yaml.
//   0 deg: no lift (symmetric); drag in a band, and 70-90 % of the momentum-balance drag of the flow.
//   -5 deg: steady down-force (no shedding at this Re and incidence; the thesis's Table 4.3 reports a
//   1.136 Hz Cl oscillation for this case, docs/validation.md explains why we disagree), and the
//   small-domain correction overshoots the windowed (default) one, as for the cylinder.
#include <gtest/gtest.h>

#include "ib_test_utils.h"

using namespace ibmfem;

namespace {
Scene naca(const std::string& name) {
  Scene s = loadScene(std::string(IBMFEM_SCENES) + "/" + name + ".yaml");
  s.fluid.threads = 1;
  return s;
}
}  // namespace

TEST(SlowIbNaca, ZeroIncidenceNoLift) {
  Simulation sim(naca("naca0012_re500_a0"));
  const test::ForceHistory h = test::runRecording(sim, 10.0, 0.03);
  const test::SignalStats cd = test::signalStats(h.t, h.cd, 6.0, 10.0);
  const test::SignalStats cl = test::signalStats(h.t, h.cl, 6.0, 10.0);
  std::printf("  NACA 0012, 0 deg, t = 10: Cd %.4f, Cl %.2e\n", cd.mean, cl.mean);
  EXPECT_TRUE(test::referenceBand("naca0012_re500", "cl_a0").contains(cl.mean)) << cl.mean;
  // At 40 cells per chord (the thesis's FSI grid) the airfoil is under 5 cells thick: the surface loads
  // read 20-30 % less drag than the flow carries (steady momentum balance over a box of 2 c around the
  // section; at 100 cells per chord the two agree to 1 %, docs/validation.md). Both are bounded here.
  const double cd_balance = 2.0 * test::controlVolumeForceX(sim, Vec2(0.5, 0.0), 1.0);
  std::printf("  momentum balance over 2 c x 2 c: Cd %.4f (surface / balance %.3f)\n", cd_balance, cd.mean / cd_balance);
  EXPECT_GT(cd.mean, 0.13);
  EXPECT_LT(cd.mean, 0.17);
  EXPECT_GT(cd.mean / cd_balance, 0.70);
  EXPECT_LT(cd.mean / cd_balance, 0.90);
}

TEST(SlowIbNaca, MinusFiveDegreesSteadyDownForce) {
  double cl_mean[2] = {0, 0};
  int k = 0;
  for (const char* dom : {"windowed", "small"}) {
    Scene s = naca("naca0012_re500_m5_rigid");
    s.ib.domain = std::string(dom) == "small" ? IbParams::Domain::Small : IbParams::Domain::Windowed;
    Simulation sim(s);
    const test::ForceHistory h = test::runRecording(sim, 12.0, 0.03);
    const test::SignalStats cl = test::signalStats(h.t, h.cl, 8.0, 12.0);
    const test::SignalStats cd = test::signalStats(h.t, h.cd, 8.0, 12.0);
    std::printf("  NACA 0012, -5 deg, %s: Cl %.4f (amplitude %.1e), Cd %.4f\n", dom, cl.mean, cl.amplitude, cd.mean);
    EXPECT_LT(cl.amplitude, 2e-3) << dom;  // steady: no shedding
    cl_mean[k++] = cl.mean;
  }
  EXPECT_LT(cl_mean[0], -0.17);  // down-force for nose-down incidence
  EXPECT_GT(cl_mean[0], -0.23);
  EXPECT_LT(cl_mean[1], 1.5 * cl_mean[0]);  // the small domain's confined phi overstates it
}
