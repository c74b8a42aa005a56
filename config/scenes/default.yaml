# The default scene of the quick start (until the airfoil scenes land: the lid-driven cavity).
# Lid-driven square cavity at Re = 100 (U_lid = 1 m/s, side 1 m, nu = 0.01 m^2/s).
# A fluid-only scene: walls on all sides, the top one sliding.
name: default
description: Lid-driven cavity, Re = 100, 128 x 128 cells, run to steady state
domain: {size: [1.0, 1.0]}
grid: {cells: [128, 128]}
time: {cfl: 0.5, end: 15.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, re: 100}
boundary:
  left: {type: no_slip_wall}
  right: {type: no_slip_wall}
  bottom: {type: no_slip_wall}
  top: {type: no_slip_wall, velocity: 1.0}
output: {interval: 0.1}
