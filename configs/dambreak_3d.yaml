# Three-dimensional dam break: the seed's column in a tank 0.15 m deep (walls on all sides, open
# top). The same code as the 2D case with dimension: 3.
scene: dambreak_3d
dimension: 3
time:
  end: 0.4
  output_interval: 0.02
  probe_interval: 0.002
resolution:
  dx: 0.01
domain:
  lower: [-0.06, -0.06, -0.06]
  upper: [0.644, 0.21, 0.8]
fluids:
  - name: water
    shape: {box: {lower: [0.0, 0.0, 0.0], upper: [0.146, 0.15, 0.292]}}
    density: 1000.0
    max_speed: 3.385
    effects:
      gravity: {g: [0.0, 0.0, -9.81]}
      free_surface: {}
walls:
  - name: tank
    shape: {box_shell: {lower: [0.0, 0.0, 0.0], upper: [0.584, 0.15, 0.5], thickness: 0.05, open_top: true}}
    layers: 3            # rows kept next to the water; the outer face keeps its rows too
probes:
  - name: front
    type: front
    axis: 0
    max_height: 0.03
  - name: max_speed
    type: max_speed
