# A water column at rest in a closed-bottom tank: the floor pressure must settle to rho g H,
# with no spurious flow and no particle through a wall.
scene: hydrostatic
dimension: 2
time:
  end: 2.0               # s: about 50 acoustic periods 4H/c, enough to settle
  output_interval: 0.1
  probe_interval: 0.005
resolution:
  dx: 0.005              # m
domain:
  lower: [-0.06, -0.06]
  upper: [0.46, 0.6]
fluids:
  - name: water
    shape: {box: {lower: [0.0, 0.0], upper: [0.4, 0.3]}}   # H = 0.3 m
    density: 1000.0
    max_speed: 3.43      # 2 sqrt(g H): the speed scale a disturbance of this column could reach
    effects:
      gravity: {g: [0.0, -9.81]}
      free_surface: {}
      settling: {duration: 0.5, time_constant: 0.02}   # reach equilibrium; undamped after 0.5 s
walls:
  - name: tank
    shape: {box_shell: {lower: [0.0, 0.0], upper: [0.4, 0.5], thickness: 0.05, open_top: true}}
    layers: 4
probes:
  - name: floor_pressure   # mean pressure on the floor from the fluid force on it (Eqs. 20-21)
    type: wall_pressure
    wall: tank
    region: {box: {lower: [0.0, -0.05], upper: [0.4, 0.0]}}
    normal: [0.0, 1.0]
    area: 0.4
  - name: max_speed
    type: max_speed
  - name: mid_pressure
    type: point_pressure
    point: [0.2, 0.15]     # half depth: rho g H / 2 = 1471.5 Pa
  - name: energy
    type: kinetic_energy
  - name: leaked            # particles that got through a wall: must stay 0
    type: outside
    region: {box: {lower: [0.0, 0.0], upper: [0.4, 0.5]}}
  - name: mass
    type: mass
