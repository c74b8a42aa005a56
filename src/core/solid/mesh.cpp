#include "ibmfem/core/solid/mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace ibmfem {
namespace solid {

const std::vector<int>& Mesh::outerBoundary() const {
  static const std::vector<int> empty;
  return boundary_loops.empty() ? empty : boundary_loops.front();
}

double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
}

double signedArea(const Mesh& mesh, int element) {
  const Triangle& t = mesh.triangles[element];
  return signedArea(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]);
}

double totalArea(const Mesh& mesh) {
  double a = 0.0;
  for (int e = 0; e < mesh.numTriangles(); ++e) a += signedArea(mesh, e);
  return a;
}

void buildBoundary(Mesh& mesh) {
  // An interior edge appears once in each direction; a boundary edge only in the direction that
  // keeps its (counter-clockwise) triangle on the left.
  std::map<std::pair<int, int>, int> count;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  mesh.boundary_edges.clear();
  std::map<int, int> next;  // boundary successor of each boundary node
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const int c = count[{std::min(a, b), std::max(a, b)}];
      if (c > 2)
        throw std::invalid_argument("mesh: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                    ") is shared by " + std::to_string(c) + " triangles");
      if (c == 1) {
        mesh.boundary_edges.push_back({a, b});
        if (!next.emplace(a, b).second)
          throw std::invalid_argument("mesh: boundary node " + std::to_string(a) +
                                      " starts two boundary edges (non-manifold vertex)");
      }
    }
  mesh.boundary_loops.clear();
  std::map<int, bool> used;
  for (const auto& kv : next) {
    if (used[kv.first]) continue;
    std::vector<int> loop;
    int a = kv.first;
    while (!used[a]) {
      used[a] = true;
      loop.push_back(a);
      auto it = next.find(a);
      if (it == next.end())
        throw std::invalid_argument("mesh: boundary is not closed at node " + std::to_string(a));
      a = it->second;
    }
    if (a != loop.front())
      throw std::invalid_argument("mesh: boundary loop through node " + std::to_string(a) +
                                  " does not close on itself");
    mesh.boundary_loops.push_back(std::move(loop));
  }
  // Outer loop first: the one with the largest |enclosed area| (it is CCW since material is on the
  // left of every boundary edge).
  auto loop_area = [&](const std::vector<int>& loop) {
    double s = 0.0;
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec2& p = mesh.nodes[loop[i]];
      const Vec2& q = mesh.nodes[loop[(i + 1) % loop.size()]];
      s += p.x() * q.y() - q.x() * p.y();
    }
    return 0.5 * s;
  };
  std::stable_sort(mesh.boundary_loops.begin(), mesh.boundary_loops.end(),
                   [&](const std::vector<int>& l, const std::vector<int>& r) {
                     return std::abs(loop_area(l)) > std::abs(loop_area(r));
                   });
  // Start the outer loop at its left-most node (the leading edge of an airfoil) for stable output.
  if (!mesh.boundary_loops.empty()) {
    auto& outer = mesh.boundary_loops.front();
    auto it = std::min_element(outer.begin(), outer.end(), [&](int l, int r) {
      return mesh.nodes[l].x() < mesh.nodes[r].x();
    });
    std::rotate(outer.begin(), it, outer.end());
  }
}

PointLocation locatePoint(const Mesh& mesh, const Vec2& p, double tolerance) {
  PointLocation best;
  double best_violation = std::numeric_limits<double>::infinity();
  for (int e = 0; e < mesh.numTriangles(); ++e) {
    const Triangle& t = mesh.triangles[e];
    const Vec2 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
    const double area = signedArea(a, b, c);
    const std::array<double, 3> w = {signedArea(p, b, c) / area, signedArea(a, p, c) / area,
                                     signedArea(a, b, p) / area};
    const double violation = -std::min({w[0], w[1], w[2], 0.0});
    if (violation < best_violation) {
      best_violation = violation;
      best.element = e;
      best.weights = w;
      if (violation == 0.0) return best;
    }
  }
  // Convert the barycentric violation to a distance using the element's size.
  if (best.element >= 0) {
    const Triangle& t = mesh.triangles[best.element];
    const double h = (mesh.nodes[t[0]] - mesh.nodes[t[1]]).norm();
    if (best_violation * h > tolerance) best.element = -1;
  }
  return best;
}

int nearestNode(const Mesh& mesh, const Vec2& p) {
  int best = -1;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < mesh.numNodes(); ++i) {
    const double di = (mesh.nodes[i] - p).squaredNorm();
    if (di < d) d = di, best = i;
  }
  return best;
}

Mesh rectangleMesh(double lx, double ly, int nx, int ny, bool crossed, double x0, double y0) {
  if (nx < 1 || ny < 1 || !(lx > 0) || !(ly > 0))
    throw std::invalid_argument("rectangleMesh: need nx, ny >= 1 and positive lengths");
  Mesh m;
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.emplace_back(x0 + lx * i / nx, y0 + ly * j / ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (crossed) {
        const int o = m.numNodes();
        m.nodes.push_back(0.25 * (m.nodes[a] + m.nodes[b] + m.nodes[c] + m.nodes[d]));
        m.triangles.push_back({a, b, o});
        m.triangles.push_back({b, c, o});
        m.triangles.push_back({c, d, o});
        m.triangles.push_back({d, a, o});
      } else if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  buildBoundary(m);
  return m;
}

}  // namespace solid
}  // namespace ibmfem
