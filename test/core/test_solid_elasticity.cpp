// CST elasticity: patch test, rigid-body null space, symmetry and definiteness, mass, loads.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "ibmfem/core/solid/constraints.h"
#include "ibmfem/core/solid/elasticity.h"
#include "ibmfem/core/solid/loads.h"
#include "ibmfem/core/solid/mesh_io.h"
#include "solid_test_utils.h"

using namespace ibmfem;
using namespace ibmfem::solid;

namespace {
// An irregular mesh (Gmsh, unstructured) so the tests do not rely on a structured pattern.
Mesh irregularMesh() {
  PolygonMeshOptions o;
  o.element_size = 0.15;
  o.refine_boundary = true;
  return meshPolygon({Vec2(0, 0), Vec2(1.2, 0.1), Vec2(1.0, 0.8), Vec2(0.3, 1.0), Vec2(-0.2, 0.5)}, o);
}
Material testMaterial(PlaneModel plane) {
  Material m;
  m.youngs_modulus = 2.0e5;
  m.nu = 0.3;
  m.rho = 7.0e2;
  m.thickness = 0.5;
  m.plane = plane;
  return m;
}
}  // namespace

TEST(SolidElasticity, PatchTestReproducesConstantStrainExactly) {
  // Impose the linear field u = A x + c on the boundary nodes, solve for the interior ones with
  // no load: a consistent element must reproduce the field (and its constant strain) exactly.
  const Mesh m = irregularMesh();
  for (PlaneModel plane : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress}) {
    const SparseMatrix K = assembleStiffness(m, testMaterial(plane));
    Eigen::Matrix2d A;
    A << 1e-3, 4e-4, -2e-4, -5e-4;
    const Vec2 c(0.01, -0.02);
    Eigen::VectorXd u_exact(m.numDofs());
    for (int i = 0; i < m.numNodes(); ++i) u_exact.segment<2>(2 * i) = A * m.nodes[i] + c;
    Constraints bc;
    for (int i : m.outerBoundary()) bc.fixNode(i);
    const DofMap dofs(m.numNodes(), bc);
    ASSERT_GT(dofs.numFree(), 10);
    // K_ff u_f = -K_fb u_b
    const Eigen::VectorXd u_b_only = u_exact - dofs.expand(dofs.restrict(u_exact));
    const Eigen::VectorXd rhs = -dofs.restrict(Eigen::VectorXd(K * u_b_only));
    Eigen::SimplicialLLT<SparseMatrix> llt(dofs.restrict(K));
    const Eigen::VectorXd u = u_b_only + dofs.expand(llt.solve(rhs));
    EXPECT_LT((u - u_exact).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::Matrix3Xd eps = elementStrains(m, u);
    for (int e = 0; e < m.numTriangles(); ++e) {
      EXPECT_NEAR(eps(0, e), A(0, 0), 1e-12);
      EXPECT_NEAR(eps(1, e), A(1, 1), 1e-12);
      EXPECT_NEAR(eps(2, e), A(0, 1) + A(1, 0), 1e-12);
    }
  }
}

TEST(SolidElasticity, RigidBodyModesAreTheNullSpace) {
  const Mesh m = irregularMesh();
  const SparseMatrix K = assembleStiffness(m, testMaterial(PlaneModel::PlaneStrain));
  Eigen::VectorXd tx(m.numDofs()), ty(m.numDofs()), rot(m.numDofs());
  for (int i = 0; i < m.numNodes(); ++i) {
    tx.segment<2>(2 * i) = Vec2(1, 0);
    ty.segment<2>(2 * i) = Vec2(0, 1);
    rot.segment<2>(2 * i) = Vec2(-m.nodes[i].y(), m.nodes[i].x());  // infinitesimal rotation
  }
  const double scale = K.diagonal().maxCoeff();
  for (const Eigen::VectorXd* v : {&tx, &ty, &rot}) EXPECT_LT((K * *v).norm() / (scale * v->norm()), 1e-13);
  // Exactly three zero eigenvalues (dense check on this small mesh).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(K)};
  const Eigen::VectorXd ev = es.eigenvalues();
  EXPECT_LT(std::abs(ev[2]), 1e-10 * ev[ev.size() - 1]);
  EXPECT_GT(ev[3], 1e-6 * ev[ev.size() - 1]);
}

TEST(SolidElasticity, StiffnessSymmetricAndPositiveDefiniteOnceConstrained) {
  const Mesh m = irregularMesh();
  for (PlaneModel plane : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress}) {
    const SparseMatrix K = assembleStiffness(m, testMaterial(plane));
    EXPECT_LT((K - SparseMatrix(K.transpose())).norm(), 1e-12 * K.norm());
    Constraints bc;
    bc.fixNearest(m, Vec2(0, 0));
    bc.fixNearest(m, Vec2(1.2, 0.1));  // two pinned nodes remove all three rigid modes
    const DofMap dofs(m.numNodes(), bc);
    Eigen::SimplicialLLT<SparseMatrix> llt(dofs.restrict(K));
    EXPECT_EQ(llt.info(), Eigen::Success);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(dofs.restrict(K))};
    EXPECT_GT(es.eigenvalues()[0], 0.0);
  }
}

TEST(SolidElasticity, MassSumsToTotalMassConsistentAndLumped) {
  const Mesh m = irregularMesh();
  const Material mat = testMaterial(PlaneModel::PlaneStrain);
  const double total = mat.rho * mat.thickness * totalArea(m);
  for (bool lumped : {false, true}) {
    const SparseMatrix M = assembleMass(m, mat, lumped);
    Eigen::VectorXd ex = Eigen::VectorXd::Zero(m.numDofs());
    for (int i = 0; i < m.numNodes(); ++i) ex[2 * i] = 1.0;
    EXPECT_NEAR(ex.dot(M * ex), total, 1e-12 * total);  // translational mass in x
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(M)};
    EXPECT_GT(es.eigenvalues()[0], 0.0);
  }
}

TEST(SolidElasticity, EdgeAndBodyLoadsIntegrateExactly) {
  const Mesh m = irregularMesh();
  // Uniform traction over the whole closed outline: net force zero; linear traction t = (x, 0) on
  // a closed loop: net force = integral of x ds over the boundary, summed exactly by trapezoids.
  const auto& loop = m.outerBoundary();
  std::vector<Vec2> uniform(loop.size(), Vec2(3.0, -2.0)), linear;
  double perimeter = 0.0, int_x = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 &p = m.nodes[loop[i]], &q = m.nodes[loop[(i + 1) % loop.size()]];
    perimeter += (q - p).norm();
    int_x += (q - p).norm() * 0.5 * (p.x() + q.x());
    linear.push_back(Vec2(p.x(), 0.0));
  }
  const double t = 0.5;
  Eigen::VectorXd F = consistentEdgeLoads(m, uniform, t);
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < m.numNodes(); ++i) sum += F.segment<2>(2 * i);
  EXPECT_NEAR(sum.x(), 3.0 * perimeter * t, 1e-12);
  EXPECT_NEAR(sum.y(), -2.0 * perimeter * t, 1e-12);
  F = consistentEdgeLoads(m, linear, t);
  sum.setZero();
  for (int i = 0; i < m.numNodes(); ++i) sum += F.segment<2>(2 * i);
  EXPECT_NEAR(sum.x(), int_x * t, 1e-12);
  // Body force: total = f * area * thickness; the nodal-field version agrees for a uniform field.
  const Eigen::VectorXd G = bodyForceLoads(m, Vec2(0, -9.81 * 700), t);
  const Eigen::VectorXd G2 = bodyForceLoads(m, std::vector<Vec2>(m.numNodes(), Vec2(0, -9.81 * 700)), t);
  double gy = 0.0;
  for (int i = 0; i < m.numNodes(); ++i) gy += G[2 * i + 1];
  EXPECT_NEAR(gy, -9.81 * 700 * totalArea(m) * t, 1e-9);
  EXPECT_NEAR(G2.sum(), G.sum(), 1e-9);
  EXPECT_THROW(consistentEdgeLoads(m, std::vector<Vec2>(3), t), std::invalid_argument);
}

TEST(SolidElasticity, MaterialValidationNamesTheField) {
  Material m;
  m.nu = 0.5;
  try {
    m.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Material.nu"), std::string::npos);
  }
  m = Material();
  m.youngs_modulus = -1.0;
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = Material();
  m.plane = PlaneModel::PlaneStress;
  m.nu = 0.7;  // allowed in plane stress (2D auxetic/orthotropic limit is 1)
  EXPECT_NO_THROW(m.validate());
}
