# A tall water column at rest: 0.6 m wide, 1.2 m high (60 particles high at dx = 20 mm) in a
# tank with an open top. The settling effect damps the start-up until 0.3 s; after that nothing
# damps the column but the scheme, which must not feed the acoustic ringing that is left.
# The numerics for water at rest or in slow motion (README, "Density re-initialisation"): the
# Shepard filter as re-initialisation with the hydrostatic reconstruction. With the defaults
# (re-initialisation by summation) this column rings (tests/fluid/test_tall_column.cpp).
scene: tall_column
dimension: 2
time:
  end: 1.0
  output_interval: 1.0
  probe_interval: 0.002
resolution:
  dx: 0.02
domain:
  lower: [-0.1, -0.1]
  upper: [0.7, 1.5]
numerics:
  density_reinitialisation: shepard
  hydrostatic_reconstruction: true
fluids:
  - name: water
    shape: {box: {lower: [0.0, 0.0], upper: [0.6, 1.2]}}
    density: 1000.0
    max_speed: 6.86      # 2 sqrt(g H)
    effects:
      gravity: {g: [0.0, -9.81]}
      free_surface: {}
      settling: {duration: 0.3, time_constant: 0.02}
walls:
  - name: tank
    shape: {box_shell: {lower: [0.0, 0.0], upper: [0.6, 1.4], thickness: 0.08, open_top: true}}
    layers: 4
probes:
  - name: floor_pressure   # the fluid's force on the floor per unit width / the floor's width
    type: wall_pressure
    wall: tank
    region: {box: {lower: [0.0, -0.08], upper: [0.6, 0.0]}}
    normal: [0.0, 1.0]
    area: 0.6
