# NACA 0012, chord 1, Re = 500, rigid and fixed at -5 deg (nose down for negative angles), leading edge at the
# origin, rotated about it. Thesis §3.1.1 validation domain: 7L x 3L, LE 3L from the inlet, dx = 0.01 (700 x 300), dt 0.003;
# top/bottom periodic (the thesis does not say for §3.1; ch. 4 uses periodic).
# Second-stage correction: true; eq. 2.21 solved on the whole grid and applied near the body (windowed). See docs/validation.md.
name: naca0012_validation_m5
domain: {size: [7.0, 3.0], origin: [-3.0, -1.5]}
grid: {cells: [700, 300]}
time: {dt: 0.003, end: 20.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, re: 500}
boundary:
  left: {type: inflow, velocity: 1.0, ramp_time: 0.5}
  right: {type: convective_outflow}
  bottom: {type: periodic}
  top: {type: periodic}
bodies:
  - name: airfoil
    shape: {type: naca, code: "0012", chord: 1.0, angle_of_attack: -5, leading_edge: [0.0, 0.0], points: 200}
ib: {correction: true, domain: windowed}
solver: {threads: 1}
output: {interval: 0.03}
snapshots: {interval: 1.0, vorticity_scale: 20}
