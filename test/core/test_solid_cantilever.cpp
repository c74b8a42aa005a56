// Thesis §3.2: clamped beam L = 1 m, T = 0.2 m, E = 1e6 Pa, rho_s = 1e3 kg/m^3.
//
// Model choice (also in test/data/solid_references.md): plane strain as in the thesis, with
// nu = 0 so that plane strain and plane stress coincide and the 2D bending modulus is E itself
// (with nu != 0 the beam would bend with E or E/(1-nu^2) depending on the assumption).
//
// Eq. 3.2-3.3 are Euler-Bernoulli results. At T/L = 0.2 shear deformation and rotary inertia
// lower f1 by 2.5% and f2 by 14% (Timoshenko, kappa = 5/6 for nu = 0), more than the 2% tolerance,
// so the stubby thesis beam is compared with the Timoshenko-corrected eq. 3.2 (the correction
// factor is the root of Huang's 1961 clamped-free frequency equation, computed below), and the raw
// eq. 3.2 is checked on a slender beam (T/L = 0.05) where the correction is below 1.2%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ibmfem/core/solid/loads.h"
#include "ibmfem/core/solid/mesh_io.h"
#include "ibmfem/core/solid/solid_body.h"
#include "solid_test_utils.h"

using namespace ibmfem;
using namespace ibmfem::solid;

namespace {
constexpr double kL = 1.0, kT = 0.2, kE = 1.0e6, kRho = 1.0e3, kG = 9.81;

ElasticBodyParams beamParams() {
  ElasticBodyParams p;
  p.material.youngs_modulus = kE;
  p.material.rho = kRho;
  p.material.nu = 0.0;
  p.material.plane = PlaneModel::PlaneStrain;
  return p;
}

// eq. 3.2 with A_n of eq. 3.3.
double eulerBernoulliFrequency(int n, double T, double L) {
  const double a = n == 1 ? 1.194 * 1.194 : 2.988 * 2.988;
  return a * M_PI / (16.0 * std::sqrt(3.0)) * T / (L * L) * std::sqrt(kE / kRho);
}

// omega_Timoshenko / omega_Euler-Bernoulli for mode n (1 or 2) of a clamped-free beam with
// slenderness L/T, nu = 0 (G = E/2), shear coefficient kappa = 5/6. Root of Huang's (1961)
// frequency equation in b = omega L^2 sqrt(rho A / E I), r^2 = I/(A L^2), s^2 = E I/(kappa G A L^2):
// 2 + [b^2 (r^2-s^2)^2 + 2] cosh(b a) cos(b c) - b (r^2+s^2)/sqrt(1 - b^2 r^2 s^2) sinh(b a) sin(b c) = 0.
double timoshenkoRatio(int n, double slenderness) {
  const double r2 = 1.0 / (12.0 * slenderness * slenderness), s2 = r2 * 2.0 / (5.0 / 6.0);
  auto g = [&](double b) {
    const double q = std::sqrt((r2 - s2) * (r2 - s2) + 4.0 / (b * b));
    const double a = std::sqrt(0.5 * (-(r2 + s2) + q)), c = std::sqrt(0.5 * ((r2 + s2) + q));
    return 2.0 + (b * b * (r2 - s2) * (r2 - s2) + 2.0) * std::cosh(b * a) * std::cos(b * c) -
           b * (r2 + s2) / std::sqrt(1.0 - b * b * r2 * s2) * std::sinh(b * a) * std::sin(b * c);
  };
  const double eb = n == 1 ? 1.87510407 * 1.87510407 : 4.69409113 * 4.69409113;
  // Scan down from the Euler-Bernoulli root for the first sign change, then bisect.
  double hi = 1.02 * eb, lo = hi;
  const double step = 0.002 * eb;
  while (g(lo) * g(hi) > 0.0 && lo > 0.5 * eb) hi = lo, lo -= step;
  for (int i = 0; i < 80; ++i) {
    const double m = 0.5 * (lo + hi);
    (g(lo) * g(m) <= 0.0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi) / eb;
}

struct BeamResult {
  int nodes;
  double f1, f2;
};
BeamResult beamFrequencies(double T, int ny, int nx_per_T) {
  const Mesh m = rectangleMesh(kL, T, static_cast<int>(std::lround(nx_per_T * kL / T)), ny, true);
  const ElasticBody body(m, solid_test::clampRoot(m, T), beamParams());
  const ModalResult r = body.modes(2);
  return {m.numNodes(), r.frequency[0], r.frequency[1]};
}
}  // namespace

TEST(SolidCantilever, HuangEquationReducesToEulerBernoulli) {
  EXPECT_NEAR(timoshenkoRatio(1, 1e4), 1.0, 1e-6);
  EXPECT_NEAR(timoshenkoRatio(2, 1e4), 1.0, 1e-6);
  EXPECT_LT(timoshenkoRatio(2, 5.0), timoshenkoRatio(1, 5.0));  // shear matters more for mode 2
}

TEST(SolidCantilever, ThesisBeamFrequenciesConvergeToShearCorrectedTheory) {
  const double c1 = timoshenkoRatio(1, kL / kT), c2 = timoshenkoRatio(2, kL / kT);
  const double f1_eb = eulerBernoulliFrequency(1, kT, kL), f2_eb = eulerBernoulliFrequency(2, kT, kL);
  std::printf("eq. 3.2: f1* = %.5f Hz, f2* = %.5f Hz; Timoshenko factors %.4f, %.4f\n", f1_eb, f2_eb, c1, c2);
  double prev_err1 = 1e9, prev_err2 = 1e9;
  BeamResult r{};
  for (int ny : {2, 4, 8, 12}) {  // crossed 4-triangle cells, square
    r = beamFrequencies(kT, ny, ny);
    const double e1 = r.f1 / (c1 * f1_eb) - 1.0, e2 = r.f2 / (c2 * f2_eb) - 1.0;
    std::printf("N = %4d: f1 = %.5f Hz (%+.2f%% vs corrected, %+.2f%% vs eq. 3.2), "
                "f2 = %.5f Hz (%+.2f%%, %+.2f%%)\n",
                r.nodes, r.f1, 100 * e1, 100 * (r.f1 / f1_eb - 1), r.f2, 100 * e2, 100 * (r.f2 / f2_eb - 1));
    // CST is too stiff, so the frequencies fall monotonically towards the limit.
    EXPECT_LT(std::abs(e1), prev_err1);
    EXPECT_LT(std::abs(e2), prev_err2);
    prev_err1 = std::abs(e1), prev_err2 = std::abs(e2);
  }
  EXPECT_LT(prev_err1, 0.02);
  EXPECT_LT(prev_err2, 0.02);
}

TEST(SolidCantilever, SlenderBeamFrequenciesMatchEq32) {
  const double T = 0.05;  // L/T = 20: shear/rotary corrections 0.16% (f1) and 1.1% (f2)
  const double f1_eb = eulerBernoulliFrequency(1, T, kL), f2_eb = eulerBernoulliFrequency(2, T, kL);
  double prev1 = 1e9, prev2 = 1e9;
  for (int ny : {2, 4, 8}) {
    const BeamResult r = beamFrequencies(T, ny, ny);
    std::printf("slender N = %4d: f1/f1* = %.4f, f2/f2* = %.4f\n", r.nodes, r.f1 / f1_eb, r.f2 / f2_eb);
    EXPECT_LT(std::abs(r.f1 / f1_eb - 1.0), prev1);
    prev1 = std::abs(r.f1 / f1_eb - 1.0), prev2 = std::abs(r.f2 / f2_eb - 1.0);
  }
  EXPECT_LT(prev1, 0.02);
  EXPECT_LT(prev2, 0.02);
}

TEST(SolidCantilever, GravityTipDeflectionEq37) {
  // eq. 3.7 = q L^4 / (8 E I) with q = rho g T, I = T^3/12 (Euler-Bernoulli). Shear adds
  // q L^2/(2 kappa G A), i.e. a factor 1 + (E/(3 kappa G)) (T/L)^2 = 1.032 here, which is where a
  // converged continuum solution must land; the thesis reports < 4% vs eq. 3.7 at N = 482.
  const double z_eb = 3.0 * kRho * kG * std::pow(kL, 4) / (2.0 * kE * kT * kT);
  const double z_timo = z_eb * (1.0 + 2.0 / (3.0 * 5.0 / 6.0) * (kT / kL) * (kT / kL));
  double prev_err = 1e9;
  for (int target : {120, 250, 482, 900}) {
    PolygonMeshOptions o;
    o.refine_boundary = true;
    const Mesh m = meshPolygonWithNodeCount(solid_test::rectangleOutline(kL, kT), target, o);
    ElasticBody body(m, solid_test::clampRoot(m, kT), beamParams());
    const Eigen::VectorXd u = body.solveStatic(bodyForceLoads(body.mesh(), Vec2(0.0, -kRho * kG)));
    // Tip deflection: mean over the tip edge's nodes (the centre line may have no node).
    double z = 0.0;
    int count = 0;
    for (int i = 0; i < m.numNodes(); ++i)
      if (std::abs(m.nodes[i].x() - kL) < 1e-12) z -= u[2 * i + 1], ++count;
    z /= count;
    std::printf("N = %4d: z_g(L) = %.6f m, %+.2f%% vs eq. 3.7, %+.2f%% vs shear-corrected\n",
                m.numNodes(), z, 100 * (z / z_eb - 1), 100 * (z / z_timo - 1));
    EXPECT_LT(std::abs(z / z_timo - 1.0), prev_err);
    prev_err = std::abs(z / z_timo - 1.0);
    if (target == 482) {
      EXPECT_LT(std::abs(z / z_eb - 1.0), 0.04);
    }
  }
  EXPECT_LT(prev_err, 0.03);
}
