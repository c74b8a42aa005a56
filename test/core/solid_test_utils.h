#pragma once
// Helpers shared by the solid tests (not part of the library): a private NACA 4-digit outline
// (the official one lives in the geometry module) and beam set-ups of thesis §3.2.

#include <cmath>
#include <vector>

#include "ibmfem/core/solid/constraints.h"
#include "ibmfem/core/solid/mesh.h"
#include "ibmfem/core/solid/mesh_io.h"

namespace solid_test {

using ibmfem::Vec2;

/// Symmetric NACA 00tt outline, chord `c`, closed trailing edge (-0.1036 x^4 coefficient),
/// cosine spacing with `n_side` intervals per side (2 n_side vertices); counter-clockwise starting
/// at the trailing edge (upper side first), not repeating the start.
inline std::vector<Vec2> nacaOutline(double t, int n_side, double c = 1.0) {
  auto yt = [t](double x) {
    return 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                      0.1036 * x * x * x * x);
  };
  std::vector<Vec2> pts;
  // CCW: from the trailing edge along the upper side to the leading edge, back along the lower.
  for (int i = 0; i < n_side; ++i) {  // upper: x from 1 to 0 (excluding LE)
    const double x = 0.5 * (1.0 + std::cos(M_PI * i / n_side));
    pts.emplace_back(c * x, c * yt(x));
  }
  for (int i = 0; i < n_side; ++i) {  // lower: x from 0 to 1 (excluding TE)
    const double x = 0.5 * (1.0 - std::cos(M_PI * i / n_side));
    pts.emplace_back(c * x, -c * yt(x));
  }
  return pts;
}

inline std::vector<Vec2> rectangleOutline(double L, double T) {
  return {Vec2(0, 0), Vec2(L, 0), Vec2(L, T), Vec2(0, T)};
}

/// Clamps the root edge x = 0 of a beam lying on [0, L] x [0, T].
inline ibmfem::solid::Constraints clampRoot(const ibmfem::solid::Mesh& m, double T) {
  ibmfem::solid::Constraints c;
  c.fixSegment(m, Vec2(0, 0), Vec2(0, T), 1e-9);
  return c;
}

}  // namespace solid_test
