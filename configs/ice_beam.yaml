# Three-point bending of an ice beam (the seed's slow-loading case; Lu 2017). 2D plane strain,
# per metre of depth.
#
# Beam 650 x 70 mm on two supports 600 mm apart, pressed at mid-span by a loader moving down at
# 0.763 mm/s. Ice: rho 896.977, E 6.81 GPa, nu 0.33 (the seed). The seed gives no strength; here
# j2_plasticity with a yield stress of 3 MPa, no hardening, and fracture at an effective plastic
# strain of 0.001: a brittle material that fails soon after first yield. 3 MPa is the flexural
# strength for which Euler-Bernoulli, sigma_f = 6 E h delta / L^2, puts failure at the mid-span
# deflection of Lu's experiment at 0.49 s (0.37 mm). Gravity is left out: its static sag is 5 um.
#
# loading_time_scale S: the loader moves S times faster and the end time is divided by S; the
# physics is otherwise unchanged. S = 1 is the experiment (the seed needed 22.6 million steps
# for 10 s); the default S = 10 keeps the loading ten times slower than the beam's first
# bending period (4.1 ms) over the ~50 ms to failure, so the response stays quasi-static.
# bench/solid reports the deflection at failure and the wall time for several S.
# Supports and loader are ice-stiff blocks 28 mm (8 dx) wide moved as rigid bodies (every
# particle constrained). Narrower ones (3 dx) concentrate the contact stress so much that the
# pressure-insensitive J2 model crushes the ice under them before the tension face yields.
scene: ice_beam
dimension: 2
parameters:
  loading_time_scale: 10
time: {end: "1.0 / loading_time_scale", output_interval: 0.002, probe_interval: 0.0002}
resolution: {dx: 0.0035}
domain: {lower: [-0.4, -0.2], upper: [0.4, 0.2]}
solids:
  - name: ice
    shape: {box: {lower: [-0.325, 0.0], upper: [0.325, 0.07]}}
    material: {model: j2_plasticity, density: 896.977, youngs_modulus: 6.81e9, poisson_ratio: 0.33,
               yield_stress: 3.0e6, hardening_modulus: 0.0}
    effects:
      fracture: {max_plastic_strain: 0.001}
      damping: {coefficient: 0.25}
      contact: {}
    constraints:
      # Symmetry plane: the two mid-span columns (x = +-dx/2) may not move sideways. Without it the frictionless
      # beam slid 3 mm along its supports at S = 3 and lost the loader.
      - {name: symmetry, type: clamp, axes: [x], region: {box: {lower: [-0.002, -0.01], upper: [0.002, 0.08]}}}
  - name: left_support
    shape: {box: {lower: [-0.314, -0.0105], upper: [-0.286, 0.0]}}
    material: {model: linear_elastic, density: 896.977, youngs_modulus: 6.81e9, poisson_ratio: 0.33}
    effects: {contact: {}}
    constraints: [{name: fixed, type: clamp}]
  - name: right_support
    shape: {box: {lower: [0.286, -0.0105], upper: [0.314, 0.0]}}
    material: {model: linear_elastic, density: 896.977, youngs_modulus: 6.81e9, poisson_ratio: 0.33}
    effects: {contact: {}}
    constraints: [{name: fixed, type: clamp}]
  - name: loader
    shape: {box: {lower: [-0.014, 0.07], upper: [0.014, 0.0875]}}
    material: {model: linear_elastic, density: 896.977, youngs_modulus: 6.81e9, poisson_ratio: 0.33}
    effects: {contact: {}}
    constraints:
      - {name: drive, type: velocity, velocity: ["0", "-0.763e-3 * loading_time_scale"]}
probes:
  # Mid-span deflection at mid-thickness, and the force the beam exerts on the loader.
  - {name: midspan, type: displacement, body: ice, point: [0.0, 0.035], components: [y],
     reaction_of: loader}
  - {name: chains, type: chains, body: ice}
