#include "ibmfem/core/solid/elasticity.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ibmfem {
namespace solid {

void Material::validate() const {
  auto bad = [](const char* field, const char* why) {
    throw std::invalid_argument(std::string("Material.") + field + ": " + why);
  };
  if (!std::isfinite(youngs_modulus) || youngs_modulus <= 0.0) bad("youngs_modulus", "must be positive and finite");
  if (!std::isfinite(rho) || rho <= 0.0) bad("rho", "must be positive and finite");
  if (!std::isfinite(thickness) || thickness <= 0.0) bad("thickness", "must be positive and finite");
  if (!std::isfinite(nu) || nu <= -1.0) bad("nu", "must be greater than -1");
  if (plane == PlaneModel::PlaneStrain && nu >= 0.5)
    bad("nu", "must be below 0.5 in plane strain (incompressible limit makes K singular)");
  if (plane == PlaneModel::PlaneStress && nu >= 1.0) bad("nu", "must be below 1 in plane stress");
}

Eigen::Matrix3d constitutiveMatrix(const Material& mat) {
  const double E = mat.youngs_modulus, nu = mat.nu;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  if (mat.plane == PlaneModel::PlaneStrain) {
    const double c = E / ((1.0 + nu) * (1.0 - 2.0 * nu));
    D << c * (1.0 - nu), c * nu, 0.0, c * nu, c * (1.0 - nu), 0.0, 0.0, 0.0, c * (0.5 - nu);
  } else {
    const double c = E / (1.0 - nu * nu);
    D << c, c * nu, 0.0, c * nu, c, 0.0, 0.0, 0.0, c * 0.5 * (1.0 - nu);
  }
  return D;
}

Eigen::Matrix<double, 3, 2> shapeGradients(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double two_a = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  Eigen::Matrix<double, 3, 2> g;
  g << b.y() - c.y(), c.x() - b.x(),  //
      c.y() - a.y(), a.x() - c.x(),   //
      a.y() - b.y(), b.x() - a.x();
  return g / two_a;
}

Matrix3x6 strainDisplacement(const Eigen::Matrix<double, 3, 2>& g) {
  Matrix3x6 B = Matrix3x6::Zero();
  for (int a = 0; a < 3; ++a) {
    B(0, 2 * a) = g(a, 0);
    B(1, 2 * a + 1) = g(a, 1);
    B(2, 2 * a) = g(a, 1);
    B(2, 2 * a + 1) = g(a, 0);
  }
  return B;
}

Matrix6 elementStiffness(const Mesh& mesh, int e, const Eigen::Matrix3d& D, double thickness) {
  const Triangle& t = mesh.triangles[e];
  const Vec2 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
  const Matrix3x6 B = strainDisplacement(shapeGradients(a, b, c));
  return thickness * signedArea(a, b, c) * B.transpose() * D * B;
}

Matrix6 elementMass(const Mesh& mesh, int e, double rho, double thickness, bool lumped) {
  const double m = rho * thickness * signedArea(mesh, e);  // element mass [kg/m]
  Matrix6 Me = Matrix6::Zero();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      // Consistent: integral of N_a N_b over a triangle = A (1 + delta_ab) / 12.
      const double v = lumped ? (a == b ? m / 3.0 : 0.0) : m * (a == b ? 2.0 : 1.0) / 12.0;
      Me(2 * a, 2 * b) = v;
      Me(2 * a + 1, 2 * b + 1) = v;
    }
  return Me;
}

namespace {
template <class ElementMatrix>
SparseMatrix assemble(const Mesh& mesh, ElementMatrix element_matrix) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(36 * mesh.triangles.size());
  for (int e = 0; e < mesh.numTriangles(); ++e) {
    const Matrix6 ke = element_matrix(e);
    const Triangle& t = mesh.triangles[e];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (ke(i, j) != 0.0) trip.emplace_back(2 * t[i / 2] + i % 2, 2 * t[j / 2] + j % 2, ke(i, j));
  }
  SparseMatrix A(mesh.numDofs(), mesh.numDofs());
  A.setFromTriplets(trip.begin(), trip.end());
  return A;
}
}  // namespace

SparseMatrix assembleStiffness(const Mesh& mesh, const Material& mat) {
  mat.validate();
  const Eigen::Matrix3d D = constitutiveMatrix(mat);
  return assemble(mesh, [&](int e) { return elementStiffness(mesh, e, D, mat.thickness); });
}

SparseMatrix assembleMass(const Mesh& mesh, const Material& mat, bool lumped) {
  mat.validate();
  return assemble(mesh, [&](int e) { return elementMass(mesh, e, mat.rho, mat.thickness, lumped); });
}

Eigen::Matrix3Xd elementStrains(const Mesh& mesh, const Eigen::VectorXd& u) {
  Eigen::Matrix3Xd eps(3, mesh.numTriangles());
  for (int e = 0; e < mesh.numTriangles(); ++e) {
    const Triangle& t = mesh.triangles[e];
    const Matrix3x6 B = strainDisplacement(shapeGradients(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]));
    Eigen::Matrix<double, 6, 1> ue;
    for (int a = 0; a < 3; ++a) ue.segment<2>(2 * a) = u.segment<2>(2 * t[a]);
    eps.col(e) = B * ue;
  }
  return eps;
}

DeformationMeasure deformationMeasure(const Mesh& mesh, const Eigen::VectorXd& u) {
  DeformationMeasure d;
  double worst = -1.0;
  for (int e = 0; e < mesh.numTriangles(); ++e) {
    const Triangle& t = mesh.triangles[e];
    const auto g = shapeGradients(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]);
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();  // displacement gradient du_i/dX_J
    for (int a = 0; a < 3; ++a) H += u.segment<2>(2 * t[a]) * g.row(a);
    const Eigen::Matrix2d eps = 0.5 * (H + H.transpose());
    // Largest principal strain magnitude of the symmetric 2x2 tensor.
    const double m = 0.5 * (eps(0, 0) + eps(1, 1));
    const double r = std::hypot(0.5 * (eps(0, 0) - eps(1, 1)), eps(0, 1));
    const double s = std::max(std::abs(m + r), std::abs(m - r));
    const double w = std::abs(0.5 * (H(1, 0) - H(0, 1)));
    d.max_strain = std::max(d.max_strain, s);
    d.max_rotation = std::max(d.max_rotation, w);
    if (std::max(s, w) > worst) worst = std::max(s, w), d.element = e;
  }
  return d;
}

}  // namespace solid
}  // namespace ibmfem
