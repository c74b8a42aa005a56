# Thesis ch. 4, case III at -5 deg: elastic NACA 0012 (E = 2e2 Pa), Re = 500, explicit coupling.
# Domain 10 L x 7.5 L, leading edge 2.5 L from the inlet, 400 x 300 cells, dt = 0.003 (Table 4.1).
# The thesis gives no densities: rho_f = 1, rho_s = 1000 (its beam validation used 1e3).
name: airfoil_m5_E2e2
domain: {size: [10.0, 7.5], origin: [-2.5, -3.75]}
grid: {cells: [400, 300]}
time: {dt: 0.003, end: 60.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, re: 500}
boundary:
  left: {type: inflow, velocity: 1.0, ramp_time: 1.0}   # smooth start: an impulsive start puts a ~1e3 Pa pressure pulse on a 1e2 Pa solid
  right: {type: convective_outflow}
  bottom: {type: periodic}
  top: {type: periodic}
bodies:
  - name: airfoil
    shape: {type: naca, code: "0012", chord: 1.0, angle_of_attack: -5.0, leading_edge: [0.0, 0.0], points: 128}
    solid:
      youngs_modulus: 2.0e2
      poisson_ratio: 0.45
      density: 1000.0
      mesh: {nodes: 293}
      fixed_points: [[0.3, 0.0], [0.4, 0.0]]
coupling: {scheme: explicit}
output: {every: 10}
snapshots: {interval: 5.0, vorticity_scale: 10.0}
