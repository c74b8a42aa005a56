#pragma once
// Uniform Cartesian MAC (staggered) grid and the fields that live on it.
//
// Staggering (thesis §2.1.2 uses a uniform Cartesian grid; we stagger to avoid pressure
// checkerboarding): pressure and volume fraction at cell centres, u on the x-faces, v on the y-faces.
// Every field uses the same padded array shape, so that one flat index `k` addresses "the same (i,j)"
// in every field and a direction d moves by `step(d)`. That lets each stencil be written once for
// both directions.
//
//   p(i,j) at ((i+1/2) dx, (j+1/2) dy)     i = 0..nx-1, j = 0..ny-1
//   u(i,j) at ( i      dx, (j+1/2) dy)     i = 0..nx    (faces 0 and nx lie on the x-boundaries)
//   v(i,j) at ((i+1/2) dx,  j      dy)     j = 0..ny    (faces 0 and ny lie on the y-boundaries)
//
// Indices run from -1 to n+1 in each direction (one ghost layer beyond the last face).

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "ibmfem/core/parallel/aligned.h"

namespace ibmfem {

/// Inclusive cell (or face) index ranges i0..i1 x j0..j1, empty when i1 < i0 or j1 < j0: the bodies'
/// box, a correction's window, where a right-hand side is nonzero or where a solution is wanted.
struct CellRange {
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  bool empty() const { return i1 < i0 || j1 < j0; }
  int width() const { return empty() ? 0 : i1 - i0 + 1; }
  int height() const { return empty() ? 0 : j1 - j0 + 1; }
  bool contains(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
  bool operator==(const CellRange& o) const { return i0 == o.i0 && i1 == o.i1 && j0 == o.j0 && j1 == o.j1; }
};

using Vec2 = Eigen::Vector2d;

/// Where on the MAC cell a quantity is stored.
enum class Location { Center, FaceX, FaceY };

/// Staggered location of velocity component d (0 = u on x-faces, 1 = v on y-faces).
inline Location faceOf(int d) { return d == 0 ? Location::FaceX : Location::FaceY; }

struct Grid {
  int nx = 0, ny = 0;          ///< number of cells in x and y
  double x0 = 0.0, y0 = 0.0;   ///< lower-left corner of the domain [m]
  double dx = 0.0, dy = 0.0;   ///< cell size [m]

  static constexpr int ghost = 1;

  Grid() = default;
  Grid(int nx_, int ny_, double lx, double ly, double x0_ = 0.0, double y0_ = 0.0)
      : nx(nx_), ny(ny_), x0(x0_), y0(y0_), dx(lx / nx_), dy(ly / ny_) {}

  int n(int d) const { return d == 0 ? nx : ny; }
  double h(int d) const { return d == 0 ? dx : dy; }
  double length(int d) const { return n(d) * h(d); }
  long cells() const { return static_cast<long>(nx) * ny; }

  /// Padded array extent (indices -1 .. n+1); a row is a whole number of 64-byte cache lines (the
  /// entries past i = n+1 are unused), so that with Field's storage every row's cell i = 0 starts a line.
  int sx() const { return wholeLines(nx + 3); }
  int sy() const { return ny + 3; }
  std::size_t size() const { return static_cast<std::size_t>(sx()) * sy(); }

  /// Flat index of (i,j); i and j may be -1 .. n+1.
  int idx(int i, int j) const { return (j + ghost) * sx() + (i + ghost); }
  /// Flat index offset of one step in direction d.
  int step(int d) const { return d == 0 ? 1 : sx(); }
  int iOf(int k) const { return k % sx() - ghost; }
  int jOf(int k) const { return k / sx() - ghost; }

  /// Physical position of (i,j) at a staggered location [m].
  Vec2 position(int i, int j, Location loc) const {
    const double ox = loc == Location::FaceX ? 0.0 : 0.5;
    const double oy = loc == Location::FaceY ? 0.0 : 0.5;
    return {x0 + (i + ox) * dx, y0 + (j + oy) * dy};
  }
  Vec2 center(int i, int j) const { return position(i, j, Location::Center); }

  /// Index of the cell containing point x (may lie outside 0..n-1 for points off the grid).
  std::array<int, 2> cellOf(const Vec2& x) const;
};

/// A scalar on the padded array of a Grid (see the layout above).
class Field {
 public:
  Field() = default;
  explicit Field(const Grid& g, double value = 0.0) : sx_(g.sx()), size_(g.size()), data_(g.size() + kShift, value) {}

  double& operator()(int i, int j) { return data()[(j + 1) * sx_ + (i + 1)]; }
  double operator()(int i, int j) const { return data()[(j + 1) * sx_ + (i + 1)]; }
  double& operator[](int k) { return data()[k]; }
  double operator[](int k) const { return data()[k]; }

  double* data() { return data_.data() + kShift; }
  const double* data() const { return data_.data() + kShift; }
  std::size_t size() const { return size_; }
  void fill(double v) { std::fill(data_.begin(), data_.end(), v); }

 private:
  // Cell (0, j) of every row on the first double of a cache line: the storage starts on a line and
  // entry 0, the ghost (-1, -1), kShift doubles into it (sx is a multiple of 8). The row kernels' vector
  // loads then do not straddle lines: the fluid step at 400 x 300 took 0.94x the time on 1 thread
  // (bench_fluid, AVX-512 host).
  static constexpr std::size_t kShift = 7;
  int sx_ = 0;
  std::size_t size_ = 0;
  AlignedVector data_;
};

/// Bilinear interpolation of a field stored at `loc` to a point: four flat indices and their weights.
/// Points up to half a cell beyond the outermost samples use the ghost layer (the index is clamped).
struct BilinearStencil {
  std::array<int, 4> k{};
  std::array<double, 4> w{};
  double apply(const Field& f) const { return w[0] * f[k[0]] + w[1] * f[k[1]] + w[2] * f[k[2]] + w[3] * f[k[3]]; }
};
BilinearStencil bilinearStencil(const Grid& g, Location loc, const Vec2& x);

/// The MAC velocity: component d on faceOf(d).
struct VelocityField {
  std::array<Field, 2> c;
  VelocityField() = default;
  explicit VelocityField(const Grid& g) : c{Field(g), Field(g)} {}
  Field& operator[](int d) { return c[d]; }
  const Field& operator[](int d) const { return c[d]; }
};

}  // namespace ibmfem
