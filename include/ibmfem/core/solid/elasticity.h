#pragma once
// Linear elasticity with constant-strain triangles (CST): stiffness K and mass M of eq. 2.25,
// element strains and energies. Thickness is per unit depth (2D), so forces are N/m, masses kg/m.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "ibmfem/core/solid/mesh.h"

namespace ibmfem {
namespace solid {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Matrix3x6 = Eigen::Matrix<double, 3, 6>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Plane strain (thesis §2.3.1: thick section, eps_zz = 0) or plane stress (thin plate, s_zz = 0).
enum class PlaneModel { PlaneStrain, PlaneStress };

struct Material {
  double youngs_modulus = 5.0e6;  ///< E [Pa] (Table 4.2)
  double nu = 0.45;               ///< Poisson's ratio nu_s [-] (Table 4.2)
  double rho = 1.0e3;             ///< density rho_s [kg/m^3]
  double thickness = 1.0;         ///< out-of-plane depth [m]; 1 = per unit span
  PlaneModel plane = PlaneModel::PlaneStrain;
  /// Throws std::invalid_argument naming the field: E > 0, -1 < nu < 0.5 (plane strain) or
  /// -1 < nu < 1 (plane stress), rho > 0, thickness > 0, all finite.
  void validate() const;
};

/// Constitutive matrix D (Voigt: [s_xx, s_yy, s_xy] = D [e_xx, e_yy, 2 e_xy]) [Pa].
Eigen::Matrix3d constitutiveMatrix(const Material& mat);

/// Shape-function gradients of a CST: row a = (dN_a/dx, dN_a/dy) [1/m]; constant in the element.
Eigen::Matrix<double, 3, 2> shapeGradients(const Vec2& a, const Vec2& b, const Vec2& c);
/// Strain-displacement matrix B (e = B u_e, u_e = [ux0 uy0 ux1 uy1 ux2 uy2]).
Matrix3x6 strainDisplacement(const Eigen::Matrix<double, 3, 2>& grad);

/// Element stiffness k_e = t A B^T D B.
Matrix6 elementStiffness(const Mesh& mesh, int element, const Eigen::Matrix3d& D, double thickness);
/// Consistent element mass rho t A/12 (1 + delta_ab) per direction; lumped: rho t A/3 per node.
Matrix6 elementMass(const Mesh& mesh, int element, double rho, double thickness, bool lumped);

/// Global stiffness (2n x 2n, symmetric, both triangles stored).
SparseMatrix assembleStiffness(const Mesh& mesh, const Material& mat);
/// Global mass; consistent by default.
SparseMatrix assembleMass(const Mesh& mesh, const Material& mat, bool lumped = false);

/// Strain of each element (Voigt [e_xx, e_yy, 2 e_xy]) for the displacement vector u (2n).
Eigen::Matrix3Xd elementStrains(const Mesh& mesh, const Eigen::VectorXd& u);

/// Size of the displacement gradient of a linear run, to decide whether the small-strain model is
/// still valid: the largest principal strain magnitude and the largest rigid rotation
/// |0.5 (du_y/dx - du_x/dy)| [rad] over all elements.
struct DeformationMeasure {
  double max_strain = 0.0;
  double max_rotation = 0.0;
  int element = -1;  ///< element where max(max_strain, max_rotation) is attained
};
DeformationMeasure deformationMeasure(const Mesh& mesh, const Eigen::VectorXd& u);

}  // namespace solid
}  // namespace ibmfem
