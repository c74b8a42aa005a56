#pragma once
// A body immersed in the flow: its surface polygon and how it moves. Rigid bodies are fixed or move
// with a prescribed motion (evaluated exactly at each time, so positions never drift); the elastic
// solid joins through the coupling.

#include <string>

#include "ibmfem/core/digitizer.h"
#include "ibmfem/core/geometry.h"

namespace ibmfem {

struct BodyParams {
  std::string name = "body";
  enum class Shape { Naca, Circle, Polygon } shape = Shape::Naca;
  NacaParams naca;
  CircleParams circle;
  std::string polygon_file;

  /// fixed; prescribed: constant velocity and angular velocity about `motion.center`;
  /// heave: y(t) = A sin(2 pi f t), no rotation.
  enum class Motion { Fixed, Prescribed, Heave } motion = Motion::Fixed;
  RigidMotion rigid;              ///< prescribed motion at t = 0 (centre moves with velocity)
  double heave_amplitude = 0.0;   ///< A [m]
  double heave_frequency = 0.0;   ///< f [Hz]

  Vec2 moment_center{0, 0};  ///< [m]; default: quarter chord (NACA) or centre (circle) or centroid
  bool moment_center_given = false;
  double reference_length = 0.0;  ///< of the coefficients [m]; 0: chord (NACA), diameter (circle), scene's reference
  void validate() const;
};

class Body {
 public:
  explicit Body(const BodyParams& p);

  const std::string& name() const { return params_.name; }
  const BodyParams& params() const { return params_; }
  const SurfacePolygon& surface() const { return surface_; }
  /// Puts the body where its prescribed motion has it at time t, with the node velocities of that motion.
  void moveTo(double t);
  bool moving() const { return params_.motion != BodyParams::Motion::Fixed; }
  /// Velocity of the rigid motion at a point (for v_p inside the body).
  SolidVelocityFn velocityField() const;

  Vec2 momentCenter() const;
  /// Leading and trailing edge (NACA: the chord's ends; otherwise the extreme points along x).
  Vec2 leadingEdge() const;
  Vec2 trailingEdge() const;
  /// Reference length of the coefficients [m] (0 = use the scene's).
  double referenceLength() const;

 private:
  Vec2 displace(const Vec2& x0) const;  ///< position now of a point that was at x0 at t = 0

  BodyParams params_;
  SurfacePolygon initial_, surface_;
  Vec2 le0_, te0_;
  double t_ = 0.0;
  RigidMotion now_;  ///< the motion at time t_ (centre at its current place)
};

}  // namespace ibmfem
