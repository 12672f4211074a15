# A notched bar pulled apart: left end clamped, right end pulled at 0.2 m/s (strain rate ~2 /s,
# wave transit 0.5 ms, so quasi-static). Aluminium-like strains at 1/1000 of the stiffness
# (E = 70 MPa, yield 0.28 MPa) keep the time step coarse; fracture at 15 % plastic strain.
# The notches at mid-length localise the plastic strain, so the bar must break there.
scene: tension_bar
dimension: 2
time: {end: 0.06, output_interval: 0.005, probe_interval: 0.0005}
resolution: {dx: 0.0025}
domain: {lower: [-0.05, -0.05], upper: [0.25, 0.05]}
solids:
  - name: bar
    shape:
      subtract:
        from: {box: {lower: [0.0, -0.01], upper: [0.1, 0.01]}}
        remove:
          - {box: {lower: [0.0475, -0.011], upper: [0.0525, -0.0075]}}
          - {box: {lower: [0.0475, 0.0075], upper: [0.0525, 0.011]}}
    material: {model: j2_plasticity, density: 2700, youngs_modulus: 7.0e7, poisson_ratio: 0.33,
               yield_stress: 2.8e5, hardening_modulus: 1.0e5}
    effects:
      fracture: {max_plastic_strain: 0.15}
      damping: {coefficient: 0.25}
      contact: {}
    constraints:
      - {name: clamp, type: clamp, region: {box: {lower: [-0.01, -0.02], upper: [0.01, 0.02]}}}
      - {name: pull, type: velocity, region: {box: {lower: [0.09, -0.02], upper: [0.11, 0.02]}},
         velocity: ["0.2", "0"]}
probes:
  - {name: chains, type: chains, body: bar}
  - {name: right_end, type: displacement, body: bar, point: [0.08, 0.0]}
