// Wilson-theta (App. C) and Newmark: stability, numerical damping, Rayleigh damping rate, order.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "ibmfem/core/solid/loads.h"
#include "ibmfem/core/solid/solid_body.h"
#include "ibmfem/core/solid/time_integration.h"
#include "solid_test_utils.h"

using namespace ibmfem;
using namespace ibmfem::solid;

namespace {
Eigen::SparseMatrix<double> scalar(double v) {
  Eigen::SparseMatrix<double> A(1, 1);
  A.insert(0, 0) = v;
  return A;
}

IntegratorParams wilson(double theta) {
  IntegratorParams p;
  p.scheme = Scheme::WilsonTheta;
  p.theta = theta;
  p.allow_unstable = true;
  return p;
}
IntegratorParams newmark() {
  IntegratorParams p;
  p.scheme = Scheme::Newmark;
  return p;
}

// Spectral radius of the one-step amplification matrix of z'' + omega^2 z = 0 acting on
// (z, z', z''), built column by column from the integrator itself.
double spectralRadius(const IntegratorParams& p, double omega_dt) {
  LinearIntegrator integ(scalar(omega_dt * omega_dt), scalar(1.0), p);
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    DynamicState s;
    s.z = Eigen::VectorXd::Constant(1, j == 0), s.zdot = Eigen::VectorXd::Constant(1, j == 1);
    s.zddot = Eigen::VectorXd::Constant(1, j == 2), s.f = Eigen::VectorXd::Zero(1);
    integ.step(s, 1.0, Eigen::VectorXd::Zero(1));
    A.col(j) << s.z[0], s.zdot[0], s.zddot[0];
  }
  return Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues().cwiseAbs().maxCoeff();
}

// Thesis beam, coarse (53 nodes), clamped root; nu = 0.
ElasticBody coarseBeam(const IntegratorParams& ip, const RayleighDamping& d = {}) {
  ElasticBodyParams p;
  p.material.youngs_modulus = 1e6, p.material.rho = 1e3, p.material.nu = 0.0;
  p.integrator = ip;
  p.damping = d;
  const Mesh m = rectangleMesh(1.0, 0.2, 10, 2, true);
  return ElasticBody(m, solid_test::clampRoot(m, 0.2), p);
}

double totalEnergy(const ElasticBody& b) { return b.kineticEnergy() + b.strainEnergy(); }
}  // namespace

TEST(SolidTimeIntegration, WilsonSpectralRadiusStabilityLimit) {
  for (double w : {0.1, 1.0, 10.0, 1e2, 1e4}) {
    EXPECT_LE(spectralRadius(wilson(1.4), w), 1.0 + 1e-12) << "omega dt = " << w;
    EXPECT_LE(spectralRadius(newmark(), w), 1.0 + 1e-12) << "omega dt = " << w;
  }
  EXPECT_GT(spectralRadius(wilson(1.2), 1e2), 1.05);
  // Smallest theta that is stable at omega dt -> infinity: (1 + sqrt 3)/2 = 1.366 ("1.37", App. C).
  double lo = 1.2, hi = 1.5;
  for (int i = 0; i < 40; ++i) {
    const double m = 0.5 * (lo + hi);
    (spectralRadius(wilson(m), 1e5) > 1.0 + 1e-9 ? lo : hi) = m;
  }
  std::printf("Wilson-theta stability limit: theta = %.4f\n", hi);
  EXPECT_NEAR(hi, 0.5 * (1.0 + std::sqrt(3.0)), 2e-3);
}

TEST(SolidTimeIntegration, FemStableAtLargeStepForTheta14AndUnstableFor12) {
  // dt = 0.05 s: omega_1 dt = 0.32 but omega_max dt is O(100) on this mesh.
  const double dt = 0.05;
  double growth[2] = {0, 0};
  int k = 0;
  for (double theta : {1.4, 1.2}) {
    ElasticBody b = coarseBeam(wilson(theta));
    const ModalResult modes = b.modes(1);
    const Eigen::VectorXd g = bodyForceLoads(b.mesh(), Vec2(0, -1e3 * 9.81));
    const Eigen::VectorXd z0 = b.solveStatic(g);
    b.setInitialConditions(z0, Eigen::VectorXd::Zero(z0.size()));  // released from rest
    const double a0 = z0.cwiseAbs().maxCoeff();
    double amax = a0;
    try {
      for (int n = 0; n < 1500 && amax < 1e3 * a0; ++n) {
        b.advance(dt);
        amax = std::max(amax, b.displacement().cwiseAbs().maxCoeff());
      }
    } catch (const std::runtime_error& e) {  // NaN or inverted element: it blew up
      amax = std::numeric_limits<double>::infinity();
    }
    growth[k++] = amax / a0;
    std::printf("theta = %.1f: omega_1 dt = %.2f, max |z| / |z0| = %g\n", theta, modes.omega[0] * dt, amax / a0);
  }
  EXPECT_LT(growth[0], 1.05);
  EXPECT_GT(growth[1], 1e3);
}

TEST(SolidTimeIntegration, UndampedEnergyNewmarkConservedWilsonDampedAsPredicted) {
  const int steps_per_period = 40, periods = 5;
  for (Scheme scheme : {Scheme::Newmark, Scheme::WilsonTheta}) {
    const IntegratorParams ip = scheme == Scheme::Newmark ? newmark() : wilson(1.4);
    ElasticBody b = coarseBeam(ip);
    const ModalResult modes = b.modes(1);
    const double w = modes.omega[0], dt = 2.0 * M_PI / w / steps_per_period;
    b.setInitialConditions(1e-3 * modes.shapes.col(0), Eigen::VectorXd::Zero(b.mesh().numDofs()));
    const double e0 = totalEnergy(b);
    // The same scheme on the single mode (modal decoupling: a pure mode stays a pure mode).
    LinearIntegrator sdof(scalar(w * w), scalar(1.0), ip);
    DynamicState s{Eigen::VectorXd::Constant(1, 1e-3), Eigen::VectorXd::Zero(1),
                   Eigen::VectorXd::Constant(1, -w * w * 1e-3), Eigen::VectorXd::Zero(1), 0.0};
    for (int n = 0; n < steps_per_period * periods; ++n) {
      b.advance(dt);
      sdof.step(s, dt, Eigen::VectorXd::Zero(1));
    }
    const double ratio = totalEnergy(b) / e0;
    const double ratio_sdof = (s.zdot[0] * s.zdot[0] + w * w * s.z[0] * s.z[0]) / (w * w * 1e-6);
    std::printf("%s, T/dt = %d: energy after %d periods = %.6f of initial (single-mode scheme: %.6f)\n",
                scheme == Scheme::Newmark ? "Newmark" : "Wilson-theta 1.4", steps_per_period, periods,
                ratio, ratio_sdof);
    EXPECT_NEAR(ratio, ratio_sdof, 1e-6);
    if (scheme == Scheme::Newmark) {
      EXPECT_NEAR(ratio, 1.0, 1e-9);  // average acceleration conserves energy exactly
    } else {
      EXPECT_LT(ratio, 1.0);  // Wilson's numerical damping ...
      EXPECT_GT(ratio, 0.9);  // ... small at T/dt = 40 (< 2% energy per period)
    }
  }
}

TEST(SolidTimeIntegration, RayleighDampingDecaysAtPredictedRate) {
  const double zeta = 0.02;
  for (Scheme scheme : {Scheme::Newmark, Scheme::WilsonTheta}) {
    ElasticBody probe = coarseBeam(newmark());
    const ModalResult modes = probe.modes(2);
    const RayleighDamping d = RayleighDamping::fromDampingRatio(zeta, modes.omega[0], modes.omega[1]);
    EXPECT_NEAR(d.dampingRatio(modes.omega[0]), zeta, 1e-14);  // eq. 2.31
    EXPECT_NEAR(d.dampingRatio(modes.omega[1]), zeta, 1e-14);
    ElasticBody b = coarseBeam(scheme == Scheme::Newmark ? newmark() : wilson(1.4), d);
    const double w = modes.omega[0], period = 2 * M_PI / w, dt = period / 400;
    b.setInitialConditions(1e-3 * modes.shapes.col(0), Eigen::VectorXd::Zero(b.mesh().numDofs()));
    const int tip = nearestNode(b.mesh(), Vec2(1.0, 0.2));
    std::vector<double> y;
    for (int n = 0; n < 400 * 8; ++n) b.advance(dt), y.push_back(b.displacement()[2 * tip + 1]);
    // Peaks of the tip displacement (parabolic interpolation), then log decrement over all cycles.
    std::vector<double> peaks;
    for (size_t i = 1; i + 1 < y.size(); ++i)
      if (y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > 0) {
        const double a = 0.5 * (y[i - 1] - 2 * y[i] + y[i + 1]), bb = 0.5 * (y[i + 1] - y[i - 1]);
        peaks.push_back(y[i] - bb * bb / (4 * a));
      }
    ASSERT_GE(peaks.size(), 6u);
    const double delta = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1);
    const double zeta_measured = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
    std::printf("%s: Rayleigh zeta = %.4f, measured from decay %.5f (%+.2f%%)\n",
                scheme == Scheme::Newmark ? "Newmark" : "Wilson-theta", zeta, zeta_measured,
                100 * (zeta_measured / zeta - 1));
    EXPECT_NEAR(zeta_measured, zeta, 0.05 * zeta);
  }
}

TEST(SolidTimeIntegration, SecondOrderConvergenceOnASingleMode) {
  for (Scheme scheme : {Scheme::Newmark, Scheme::WilsonTheta}) {
    const IntegratorParams ip = scheme == Scheme::Newmark ? newmark() : wilson(1.4);
    std::vector<double> err;
    for (int n : {50, 100, 200, 400}) {
      ElasticBody b = coarseBeam(ip);
      const ModalResult modes = b.modes(1);
      const Eigen::VectorXd phi = modes.shapes.col(0);
      // End at 1.25 periods (a zero crossing): at a peak the O(dt^2) phase error only shows as
      // O(dt^4) (cos(2 pi + d) - 1 ~ d^2), which would fake a higher order.
      const double w = modes.omega[0], t_end = 1.25 * 2 * M_PI / w, dt = t_end / n;
      b.setInitialConditions(phi, Eigen::VectorXd::Zero(phi.size()));
      for (int k = 0; k < n; ++k) b.advance(dt);
      // Exact: z(t) = cos(omega t) phi.
      err.push_back((b.displacement() - std::cos(w * b.time()) * phi).cwiseAbs().maxCoeff() / phi.cwiseAbs().maxCoeff());
    }
    for (size_t i = 1; i < err.size(); ++i) {
      const double order = std::log2(err[i - 1] / err[i]);
      std::printf("%s: error %.3e -> %.3e, observed order %.3f\n",
                  scheme == Scheme::Newmark ? "Newmark" : "Wilson-theta", err[i - 1], err[i], order);
      EXPECT_NEAR(order, 2.0, 0.1);
    }
  }
}

TEST(SolidTimeIntegration, ParameterValidation) {
  IntegratorParams p;
  p.theta = 1.2;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("theta"), std::string::npos);
  }
  p.allow_unstable = true;
  EXPECT_NO_THROW(p.validate());
  RayleighDamping d;
  d.f_k = -1.0;
  EXPECT_THROW(d.validate(), std::invalid_argument);
  EXPECT_THROW(schemeCoefficients(IntegratorParams(), 0.0), std::invalid_argument);
}
