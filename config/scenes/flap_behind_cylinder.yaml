# Compound scene: a fixed rigid cylinder with an elastic flap clamped to it, in a channel with no-slip
# walls and parabolic inflow (after the Turek-Hron FSI benchmark, coarsened: D = 0.25, flap 0.8 x 0.1).
name: flap_behind_cylinder
domain: {size: [4.0, 1.0]}
grid: {cells: [160, 40]}
time: {dt: 0.004, end: 10.0}
reference: {length: 0.25, velocity: 1.0}
fluid: {rho: 1.0, nu: 0.0025}
boundary:
  left: {type: inflow, velocity: 1.5, profile: parabolic, ramp_time: 1.0}
  right: {type: convective_outflow}
  bottom: {type: no_slip_wall}
  top: {type: no_slip_wall}
bodies:
  - name: cylinder
    shape: {type: circle, center: [0.6, 0.5], radius: 0.125, points: 64}
  - name: flap
    shape: {type: rectangle, corner: [0.65, 0.45], length: 0.8, thickness: 0.1, spacing: 0.0125}
    solid:
      youngs_modulus: 2.0e4
      poisson_ratio: 0.4
      density: 10.0
      plane: strain
      mesh: {element_size: 0.03}
      clamp_to: cylinder
coupling: {scheme: strong, tolerance: 1.0e-5, max_iterations: 40}
ib: {margin: 6}
solver: {threads: 1}
output: {every: 10}
