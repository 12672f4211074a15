# Notched aluminium beam struck by a projectile: the seed's scheme 3 (Tables 1-2; Chen & Yu
# 2004), notch type II (1.5 mm wide, 2.12 mm high), projectile at 19.2 m/s. 2D plane strain, per
# metre of depth.
#
# Beam 142.24 x 6.35 mm between its clamps, plus 10 mm clamped at each end (the seed clamps
# "both ends" without giving the grip length). Notch at mid-span on the face opposite the
# impact. Aluminium, j2_plasticity with linear isotropic hardening: rho 2680, E 68.95 GPa,
# nu 0.33, yield 277.8 MPa, hardening modulus 0.466 GPa (read as the plastic modulus H).
# Fracture at an effective plastic strain of 0.2 (not given in the seed; an assumption within
# the range of Al 6061-T6, elongation at break 12-17 %, true fracture strain higher).
# Projectile 14.74 mm wide and 50 mm tall, steel, linear elastic (rho 7850, E 200 GPa,
# nu 0.3; the seed gives only its size), starting 0.5 mm above the beam.
# dx 0.423 mm as in the seed: 8,894 beam particles with the clamps, 4,012 for the projectile
# in the seed (here the lattice gives the counts in summary.json).
scene: notched_beam_scheme3
dimension: 2
parameters:
  impact_speed: 19.2   # m/s
time: {end: 0.0015, output_interval: 0.00005, probe_interval: 0.000005}
resolution: {dx: 0.000423}
domain: {lower: [-0.12, -0.1], upper: [0.12, 0.12]}
solids:
  - name: beam
    shape:
      subtract:
        from: {box: {lower: [-0.08112, 0.0], upper: [0.08112, 0.00635]}}
        remove: [{box: {lower: [-0.00075, -0.001], upper: [0.00075, 0.00212]}}]
    material: {model: j2_plasticity, density: 2680, youngs_modulus: 68.95e9, poisson_ratio: 0.33,
               yield_stress: 277.8e6, hardening_modulus: 0.466e9}
    effects:
      fracture: {max_plastic_strain: 0.2}
      damping: {coefficient: 0.25}
      contact: {}
    constraints:
      - {name: left_clamp, type: clamp, region: {box: {lower: [-0.09, -0.01], upper: [-0.07112, 0.01]}}}
      - {name: right_clamp, type: clamp, region: {box: {lower: [0.07112, -0.01], upper: [0.09, 0.01]}}}
  - name: projectile
    shape: {box: {lower: [-0.00737, 0.00685], upper: [0.00737, 0.05685]}}
    material: {model: linear_elastic, density: 7850, youngs_modulus: 200.0e9, poisson_ratio: 0.3}
    effects:
      damping: {coefficient: 0.25}
      contact: {}
    initial_velocity: {x: "0", y: "-impact_speed"}
probes:
  # Deflection: top face at mid-span, under the projectile.
  - {name: midspan, type: displacement, body: beam, point: [0.0, 0.00635], components: [y]}
  - {name: chains, type: chains, body: beam}
  - {name: energy, type: energy}
