# A stiff steel plate clamped at both ends as the floor under a resting water column: a hard
# case for the coupling (issue 11). The plate must come to rest at its static deflection.
# Plate: 0.6 m span between the clamp faces (x = 0 and x = 0.6), 0.02 m thick, E = 200 GPa,
# nu = 0.3, 7850 kg/m^3; clamped over 0.04 m beyond each end, under the side walls.
# Water: 0.6 m wide, 1.2 m high, starting from rest with the fluid's settling effect.
# Beam theory (2D plane strain, clamped-clamped, uniform load):
#   q = rho_w g H + rho_s g t = 11772 + 1540.2 = 13312.2 N/m^2,
#   D = E t^3 / (12 (1 - nu^2)) = 1.4652e5 N m,   w_mid = q L^4 / (384 D) = 3.0664e-5 m,
#   with shear (Timoshenko, kappa = 5/6, G = E / (2 (1 + nu))): + q L^2 / (8 kappa G t)
#   = 4.67e-7 m, 3.1131e-5 m in all.
# At the scene's spacing the plate is two particles thick and 89 % too compliant. For its
# deflection give it its own spacing, `formulation: {gradient: quadratic}` and mirrored clamps
# (tests/stability/test_steel_plate_stability.cpp, bench/coupled/steel_plate_bench.py):
#   --set solids.0.resolution.dx=0.0033333333333333335 --set solids.0.formulation.gradient=quadratic
#   --set solids.0.constraints.0.surface=mirror --set solids.0.constraints.1.surface=mirror
# Explicit coupling (lockstep, subcycled) is refused for this plate by the added-mass check
# (docs/protocol.md, "The added-mass check"); `implicit` holds it.
scene: steel_plate_water_column
dimension: 2
time:
  end: 1.0
  output_interval: 0.1
  probe_interval: 0.001
resolution:
  dx: 0.01
domain:
  lower: [-0.1, -0.1]
  upper: [0.7, 1.5]
numerics:
  # A resting column this tall (120 particles) rings by itself after the settling ends with the
  # defaults. Controlled runs of the same column on a rigid floor (dx = 10 mm, settling to
  # 0.3 s; floor-pressure oscillation over 0.3-0.5 / 0.5-0.75 / 0.75-1 s): defaults 1.8 / 31.6 /
  # 36.1 %; without re-initialisation 1.6 / 4.7 / 8.7 %; without it and with advection_cfl
  # 0.125 1.7 / 1.4 / 0.8 % (decaying). What feeds it is the re-initialisation by summation,
  # which reads the particles' disorder as density (pressure jumps of 1-3 kPa RMS at each
  # advection step against 11.8 kPa on the floor); the Shepard filter with the hydrostatic
  # reconstruction holds the rigid-floor column at the default step (0.9 / 1.5 / 1.7 %), but on
  # this plate it left a ringing of 5.5e-6 m (the test's bound is 1.2e-6), so the scene keeps
  # these two settings.
  density_reinitialisation: none
  advection_cfl: 0.125
coupling:
  # Explicit coupling cannot hold this plate (subcycled, 1 s: it rings at 92 % / 560 % of its
  # mean on the advection / acoustic window once the fluid's settling ends) and is refused by the
  # added-mass check (docs/protocol.md); implicit coupling creates no energy here.
  scheme: implicit
  window: advection
  implicit: {acceleration: iqn-ils, initial_relaxation: 0.5, tolerance: 1.0e-3, max_iterations: 30}
fluids:
  - name: water
    shape: {box: {lower: [0.0, 0.0], upper: [0.6, 1.2]}}
    density: 1000.0
    max_speed: 6.86          # 2 sqrt(g H)
    effects:
      gravity: {g: [0.0, -9.81]}
      free_surface: {}
      settling: {duration: 0.3, time_constant: 0.02}
walls:
  - name: sides
    # The tank's side walls only: the plate is the floor.
    shape:
      subtract:
        from: {box_shell: {lower: [0.0, 0.0], upper: [0.6, 1.4], thickness: 0.05, open_top: true}}
        remove: {box: {lower: [-0.06, -0.06], upper: [0.66, 0.0]}}
    layers: 4
solids:
  - name: plate
    shape: {box: {lower: [-0.04, -0.02], upper: [0.64, 0.0]}}
    material: {model: linear_elastic, density: 7850, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
    effects:
      gravity: {g: [0.0, -9.81]}
      coupling: {}
    constraints:
      - {name: left, type: clamp, region: {box: {lower: [-0.05, -0.03], upper: [0.0, 0.01]}}}
      - {name: right, type: clamp, region: {box: {lower: [0.6, -0.03], upper: [0.65, 0.01]}}}
probes:
  - name: midspan
    type: displacement
    solver: solid
    body: plate
    point: [0.3, -0.01]       # mid-span on the mid-plane (Shepard average around it)
    components: [y]
  - name: load
    type: fluid_force        # the water's total load on the plate (its weight: 7063.2 N/m)
    solver: solid
    body: plate
