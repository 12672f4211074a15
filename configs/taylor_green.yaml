# Taylor-Green vortex in a periodic unit box at Re = U L / nu = 100.
# Exact: kinetic energy decays as exp(2 b t), b = -8 pi^2 / Re = -0.790 1/s.
scene: taylor_green
dimension: 2
time:
  end: 1.0
  output_interval: 0.1
  probe_interval: 0.01
resolution:
  dx: 0.01               # 100 x 100 particles
domain:
  lower: [0.0, 0.0]
  upper: [1.0, 1.0]
  periodic: [true, true]
fluids:
  - name: fluid
    shape: {box: {lower: [0.0, 0.0], upper: [1.0, 1.0]}}
    density: 1.0
    max_speed: 1.0         # U = 1 m/s, c = 10 m/s
    initial_velocity:
      - -cos(2*pi*x)*sin(2*pi*y)
      - sin(2*pi*x)*cos(2*pi*y)
    effects:
      viscosity: {dynamic_viscosity: 0.01}   # Re = rho U L / eta = 100
      # Shifting keeps the lattice from tearing at the four stagnation points; without it the
      # energy decays 2-3 times too fast (see README, validation). 1.25 per reference step
      # 0.25 h / U is 0.5 per advection step of advection_cfl 0.1 (the rate this scene was
      # validated with, when the shift was a fixed amount per step).
      transport_velocity: {coefficient: 1.25}
numerics:
  advection_cfl: 0.1       # the step this scene was validated with
probes:
  - name: energy
    type: kinetic_energy
