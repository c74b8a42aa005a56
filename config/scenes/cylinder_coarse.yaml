# Coarse, fast circular cylinder (D = 1, Re = 100) for the ROS tests and quick demos: 8 D x 4 D,
# 80 x 40 cells (10 cells per diameter), fixed dt = 0.02 s (CFL 0.2 at U0 = 1). Not a validation case.
name: cylinder_coarse
description: Coarse cylinder at Re 100 (fast; ROS tests)
domain: {size: [8.0, 4.0], origin: [-2.0, -2.0]}
grid: {cells: [80, 40]}
time: {dt: 0.02, end: 20.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, re: 100}
solver: {threads: 1}
boundary:
  left: {type: inflow, velocity: 1.0, ramp_time: 0.5}
  right: {type: convective_outflow}
  bottom: {type: free_slip_wall}
  top: {type: free_slip_wall}
bodies:
  - name: cylinder
    shape: {type: circle, center: [0.0, 0.0], radius: 0.5, points: 64}
output: {interval: 0.1}
