# Dense urban grid: four trips per second, the grid congests at the traffic lights.
network: sumo_nets/grid.net.xml
demand:
  kind: random_trips
  period_s: 0.25
  fringe_factor: 5.0
simulation:
  duration_s: 300.0
  step_length_s: 0.1
  frame_interval_s: 0.5
  warmup_s: 120.0
  seed: 1
pairing:
  policy: nearest
  comm_range_m: 100.0
  max_egos: 40
