# A water column in the middle of a tank collapses to both sides: a left-right symmetric scene
# whose two surge fronts must stay mirror images (a check on the pair loops and the walls).
scene: symmetric_collapse
dimension: 2
time:
  end: 0.3
  output_interval: 0.05
  probe_interval: 0.005
resolution:
  dx: 0.01
domain:
  lower: [-0.06, -0.06]
  upper: [0.66, 0.8]
fluids:
  - name: water
    shape: {box: {lower: [0.2, 0.0], upper: [0.4, 0.2]}}
    density: 1000.0
    max_speed: 2.8        # 2 sqrt(g H) for H = 0.2 m
    effects:
      gravity: {g: [0.0, -9.81]}
      free_surface: {}
walls:
  - name: tank
    shape: {box_shell: {lower: [0.0, 0.0], upper: [0.6, 0.5], thickness: 0.04, open_top: true}}
probes:
  - {name: right_front, type: front, axis: 0, direction: positive, max_height: 0.03}
  - {name: left_front, type: front, axis: 0, direction: negative, max_height: 0.03}
  - {name: energy, type: kinetic_energy}
  - {name: mass, type: mass}
