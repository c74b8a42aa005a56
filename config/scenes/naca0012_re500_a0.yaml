# NACA 0012, chord 1, Re = 500, rigid and fixed at 0 deg (nose down for negative angles), leading edge at the
# origin, rotated about it. Thesis §4.1 FSI domain: 10L x 7.5L, LE 2.5L from the inlet, 400 x 300 (dx = 0.025), dt 0.003, periodic
# top/bottom.
# Second-stage correction: true; eq. 2.21 solved on the whole grid and applied near the body (windowed). See docs/validation.md.
name: naca0012_re500_a0
domain: {size: [10.0, 7.5], origin: [-2.5, -3.75]}
grid: {cells: [400, 300]}
time: {dt: 0.003, end: 40.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, re: 500}
boundary:
  left: {type: inflow, velocity: 1.0, ramp_time: 0.5}
  right: {type: convective_outflow}
  bottom: {type: periodic}
  top: {type: periodic}
bodies:
  - name: airfoil
    shape: {type: naca, code: "0012", chord: 1.0, angle_of_attack: 0, leading_edge: [0.0, 0.0], points: 200}
ib: {correction: true, domain: windowed}
solver: {threads: 1}
output: {interval: 0.03}
snapshots: {interval: 1.0, vorticity_scale: 20}
