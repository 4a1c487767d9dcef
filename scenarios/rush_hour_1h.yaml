# One hour of dense rush-hour traffic on the urban grid (the scale check of the harness:
# memory must stay bounded, results are streamed): 4 trips/s, 40 radar vehicles, a frame
# every 0.5 s after a two-minute warm-up.
network: sumo_nets/grid.net.xml
demand:
  kind: random_trips
  period_s: 0.25
  fringe_factor: 5.0
simulation:
  duration_s: 3600.0
  step_length_s: 0.1
  frame_interval_s: 0.5
  warmup_s: 120.0
  seed: 1
pairing:
  policy: nearest
  comm_range_m: 100.0
  max_egos: 40
