# The thesis's FSI domain (§4.1) without a body: 10 x 7.5 chords, 400 x 300 cells, dt = 0.003,
# uniform inflow U0 = 1 ramped over 0.5 s, convective outflow, periodic top and bottom, Re = 500.
name: thesis_domain_empty
domain: {size: [10.0, 7.5], origin: [-2.5, -3.75]}
grid: {cells: [400, 300]}
time: {dt: 0.003, end: 3.0}
reference: {length: 1.0, velocity: 1.0}
fluid: {rho: 1.0, nu: 0.002}
boundary:
  left: {type: inflow, velocity: 1.0, ramp_time: 0.5}
  right: {type: convective_outflow}
  bottom: {type: periodic}
  top: {type: periodic}
output: {interval: 0.03}
