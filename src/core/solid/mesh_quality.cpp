#include "ibmfem/core/solid/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace ibmfem {
namespace solid {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

MeshQuality checkMesh(const Mesh& mesh, double relative_area_tol) {
  MeshQuality q;
  q.min_angle_deg = 180.0;
  q.min_area = std::numeric_limits<double>::infinity();
  const int n = mesh.numNodes();
  if (n == 0 || mesh.triangles.empty()) {
    q.errors.push_back("mesh is empty");
    return q;
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(n, 0);
  double hmax = 0.0;
  for (int e = 0; e < mesh.numTriangles(); ++e) {
    const Triangle& t = mesh.triangles[e];
    std::ostringstream why;
    if (std::any_of(t.begin(), t.end(), [n](int i) { return i < 0 || i >= n; })) {
      why << "element " << e << ": node index out of range [0, " << n << ")";
      q.errors.push_back(why.str());
      continue;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      why << "element " << e << ": degenerate (repeats node " << (t[0] == t[1] ? t[0] : t[2]) << ")";
      q.errors.push_back(why.str());
      continue;
    }
    const double area = signedArea(mesh, e);
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      const int ra = findRoot(parent, t[k]), rb = findRoot(parent, t[(k + 1) % 3]);
      parent[ra] = rb;
      longest = std::max(longest, (mesh.nodes[t[k]] - mesh.nodes[t[(k + 1) % 3]]).norm());
    }
    hmax = std::max(hmax, longest);
    if (area < q.min_area) q.min_area = area;
    if (std::abs(area) <= relative_area_tol * longest * longest) {
      why << "element " << e << ": degenerate (zero area " << area << " m^2, collinear nodes)";
      q.errors.push_back(why.str());
      continue;
    }
    if (area < 0.0) {
      why << "element " << e << ": inverted (clockwise, area " << area << " m^2)";
      q.errors.push_back(why.str());
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const Vec2 u = mesh.nodes[t[(k + 1) % 3]] - mesh.nodes[t[k]];
      const Vec2 v = mesh.nodes[t[(k + 2) % 3]] - mesh.nodes[t[k]];
      const double ang = std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0)) *
                         180.0 / M_PI;
      if (ang < q.min_angle_deg) q.min_angle_deg = ang, q.min_angle_element = e;
    }
  }
  for (int i = 0; i < n; ++i)
    if (!used[i]) q.errors.push_back("node " + std::to_string(i) + ": used by no element");
  // Duplicate nodes: sort by x and compare neighbours within the tolerance window.
  const double tol = 1e-9 * std::max(hmax, 1e-300);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return mesh.nodes[a].x() < mesh.nodes[b].x(); });
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n && mesh.nodes[order[j]].x() - mesh.nodes[order[i]].x() <= tol; ++j)
      if ((mesh.nodes[order[j]] - mesh.nodes[order[i]]).norm() <= tol)
        q.errors.push_back("node " + std::to_string(std::max(order[i], order[j])) +
                           ": duplicate of node " + std::to_string(std::min(order[i], order[j])));
  for (int i = 0; i < n; ++i)
    if (used[i] && findRoot(parent, i) == i) ++q.components;
  if (q.components > 1)
    q.errors.push_back("mesh has " + std::to_string(q.components) +
                       " disconnected parts (element-connected components)");
  return q;
}

MeshQuality validateMesh(Mesh& mesh) {
  MeshQuality q = checkMesh(mesh);
  if (!q.ok()) {
    std::ostringstream msg;
    msg << "bad mesh (" << q.errors.size() << " problem" << (q.errors.size() > 1 ? "s" : "")
        << "): ";
    for (size_t i = 0; i < std::min<size_t>(q.errors.size(), 5); ++i)
      msg << (i ? "; " : "") << q.errors[i];
    throw std::invalid_argument(msg.str());
  }
  if (mesh.boundary_loops.empty()) buildBoundary(mesh);
  return q;
}

}  // namespace solid
}  // namespace ibmfem
