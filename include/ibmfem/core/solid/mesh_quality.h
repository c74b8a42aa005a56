#pragma once
// Quality checks run on every mesh that enters the solver (thesis App. B.2 asks Triangle for a
// minimum angle of 20-30 degrees; we report the angle and reject only meshes that cannot work).

#include <string>
#include <vector>

#include "ibmfem/core/solid/mesh.h"

namespace ibmfem {
namespace solid {

struct MeshQuality {
  double min_angle_deg = 0.0;  ///< smallest interior angle over all triangles [deg]
  int min_angle_element = -1;
  double min_area = 0.0;       ///< smallest signed area [m^2]
  int components = 0;          ///< number of edge-connected parts
  /// Fatal problems, each naming the element or node and the reason; empty for a usable mesh.
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

/// Inspects `mesh`: inverted (clockwise, negative area) and degenerate (area below
/// `relative_area_tol` times the squared longest edge) elements, out-of-range indices, repeated
/// nodes within an element, duplicate nodes (closer than 1e-9 of the mesh size), nodes used by no
/// triangle, parts not connected to the rest. Never throws.
MeshQuality checkMesh(const Mesh& mesh, double relative_area_tol = 1e-10);

/// Runs checkMesh() and throws std::invalid_argument listing the first errors (e.g.
/// "element 17: inverted (clockwise, area -2.1e-04 m^2)") if there are any. Builds the boundary
/// if it is missing. Returns the quality report.
MeshQuality validateMesh(Mesh& mesh);

}  // namespace solid
}  // namespace ibmfem
