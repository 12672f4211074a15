# Schaefer & Turek 1996, benchmark 2D-1: steady laminar flow past a cylinder at Re = 20.
# Channel 2.2 x 0.41 m, cylinder of diameter D = 0.1 m centred at (0.2, 0.2), parabolic inflow
# u = 4 U_m y (H - y) / H^2 with U_m = 0.3 m/s (mean 0.2 m/s), rho = 1, nu = 1e-3 m^2/s.
# Reference: c_D = 5.57-5.59, c_L = 0.0104-0.0110 (with U = 0.2 m/s and L = D), pressure
# difference p(0.15, 0.2) - p(0.25, 0.2) = 0.1172-0.1176 Pa, recirculation length 0.0842-0.0852 m.
# The cylinder is a 48-gon of wall particles on the lattice (a body-fitted `circle` shape,
# {circle: {centre: [0.2, 0.2], radius: 0.05}} for the wall and the fluid's `remove`, measured
# higher: tests/fluid/test_cylinder_drag.cpp). Coarse: D/dx = 10 (tests/fluid); the finer point
# is bench/fluid/cylinder_bench.py (D/dx = 20). Measurements and the experiments behind the
# choices below: tests/fluid/test_cylinder_drag.cpp.
scene: channel_cylinder
dimension: 2
time:
  end: 6.0
  output_interval: 1.0
  probe_interval: 0.05
resolution:
  dx: 0.01
domain:
  lower: [-0.3, -0.2]
  upper: [2.7, 0.61]
fluids:
  - name: fluid
    shape:
      subtract:
        from: {box: {lower: [-0.1, 0.0], upper: [2.3, 0.41]}}
        remove: {polygon: [[0.25000, 0.20000], [0.24957, 0.20653], [0.24830, 0.21294], [0.24619, 0.21913], [0.24330, 0.22500], [0.23967, 0.23044], [0.23536, 0.23536], [0.23044, 0.23967], [0.22500, 0.24330], [0.21913, 0.24619], [0.21294, 0.24830], [0.20653, 0.24957], [0.20000, 0.25000], [0.19347, 0.24957], [0.18706, 0.24830], [0.18087, 0.24619], [0.17500, 0.24330], [0.16956, 0.23967], [0.16464, 0.23536], [0.16033, 0.23044], [0.15670, 0.22500], [0.15381, 0.21913], [0.15170, 0.21294], [0.15043, 0.20653], [0.15000, 0.20000], [0.15043, 0.19347], [0.15170, 0.18706], [0.15381, 0.18087], [0.15670, 0.17500], [0.16033, 0.16956], [0.16464, 0.16464], [0.16956, 0.16033], [0.17500, 0.15670], [0.18087, 0.15381], [0.18706, 0.15170], [0.19347, 0.15043], [0.20000, 0.15000], [0.20653, 0.15043], [0.21294, 0.15170], [0.21913, 0.15381], [0.22500, 0.15670], [0.23044, 0.16033], [0.23536, 0.16464], [0.23967, 0.16956], [0.24330, 0.17500], [0.24619, 0.18087], [0.24830, 0.18706], [0.24957, 0.19347]]}
    density: 1.0
    max_speed: 0.5          # c = 5 m/s: 10 times the largest speed, about 1.5 U_m
    # No background pressure: in the momentum pairs it dissipates (c_D 8.17 at p_b = 1 Pa, 6.07
    # at 0; fluid_solver/equation_of_state.hpp). The wake's tension is carried by the walls (no
    # dummy-pressure floor) and its voids closed by the shifting.
    wall_tension: true
    effects:
      viscosity: {dynamic_viscosity: 0.001}
      # 0.5 per reference step 0.25 h / U_ref, the scene's advection step; the shift is in
      # proportion to the step (c_D 6.24 at 0.25; tests/fluid/test_cylinder_drag.cpp).
      transport_velocity: {coefficient: 0.5}
inlets:
  - name: inflow
    lower: [-0.1, 0.0]
    upper: [0.0, 0.41]
    direction: [1, 0]
    velocity:
      # Ramped up smoothly over 2 s, longer than the channel's quarter-wave acoustic period
      # 4 L / c = 1.9 s (L = 2.4 m): a 0.5 s linear ramp left a standing wave with a standard
      # deviation of 2.8 in c_D over [2, 4] s (the gauge pressure at the cylinder -0.2 Pa at
      # t = 4 s, 10 times the dynamic pressure), the smooth ramp 0.9-1.0 over [4, 6] s.
      - 4*0.3*y*(0.41-y)/0.41^2*0.5*(1-cos(pi*min(t/2, 1)))
      - 0
outlets:
  - name: outflow
    lower: [2.2, 0.0]
    upper: [2.3, 0.41]
    direction: [1, 0]
    pressure: 0
walls:
  - name: bottom
    shape: {box: {lower: [-0.1, -0.04], upper: [2.3, 0.0]}}
  - name: top
    shape: {box: {lower: [-0.1, 0.41], upper: [2.3, 0.45]}}
  - name: cylinder
    shape: {polygon: [[0.25000, 0.20000], [0.24957, 0.20653], [0.24830, 0.21294], [0.24619, 0.21913], [0.24330, 0.22500], [0.23967, 0.23044], [0.23536, 0.23536], [0.23044, 0.23967], [0.22500, 0.24330], [0.21913, 0.24619], [0.21294, 0.24830], [0.20653, 0.24957], [0.20000, 0.25000], [0.19347, 0.24957], [0.18706, 0.24830], [0.18087, 0.24619], [0.17500, 0.24330], [0.16956, 0.23967], [0.16464, 0.23536], [0.16033, 0.23044], [0.15670, 0.22500], [0.15381, 0.21913], [0.15170, 0.21294], [0.15043, 0.20653], [0.15000, 0.20000], [0.15043, 0.19347], [0.15170, 0.18706], [0.15381, 0.18087], [0.15670, 0.17500], [0.16033, 0.16956], [0.16464, 0.16464], [0.16956, 0.16033], [0.17500, 0.15670], [0.18087, 0.15381], [0.18706, 0.15170], [0.19347, 0.15043], [0.20000, 0.15000], [0.20653, 0.15043], [0.21294, 0.15170], [0.21913, 0.15381], [0.22500, 0.15670], [0.23044, 0.16033], [0.23536, 0.16464], [0.23967, 0.16956], [0.24330, 0.17500], [0.24619, 0.18087], [0.24830, 0.18706], [0.24957, 0.19347]]}
numerics:
  # The continuity equation's wall term as the time derivative of the density summation's:
  # c_D 6.51 -> 5.98 and its dependence on the advection step -0.67 -> +0.11 (halving it;
  # fluid_solver/fluid_system.cpp, density_relaxation). Not the default: it weakens walls in
  # impacts, which this steady channel has none of.
  summation_wall_rate: true
probes:
  - name: cylinder_force
    type: force_coefficients
    wall: cylinder
    reference_length: 0.1
    reference_speed: 0.2
  - name: mass
    type: mass
  - name: density
    type: density_range
  # Schaefer & Turek's pressure difference p(0.15, 0.2) - p(0.25, 0.2) = 0.1172-0.1176 Pa
  # between the front and rear ends of the cylinder (Shepard means of the fluid next to them).
  - name: pressure_front
    type: point_pressure
    point: [0.15, 0.2]
  - name: pressure_rear
    type: point_pressure
    point: [0.25, 0.2]
  # Recirculation length L_a = 0.0842-0.0852 m behind the rear end (0.25, 0.2).
  - name: recirculation
    type: recirculation_length
    from: [0.25, 0.2]
    to: [0.45, 0.2]
    samples: 201
