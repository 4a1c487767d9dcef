# One hour of dense rush-hour traffic on the urban grid (the scale check of the harness:
# memory must stay bounded, results are streamed): 4 trips/s, 20 radar vehicles, a frame
# every second after a two-minute warm-up. The grid fills up over the hour (10 targets per
# frame on average in the first 20 minutes, 16 by minute 40, up to 40), and frames with
# that many targets localize at tens per second: 40 radar vehicles at 2 frames/s took
# 67 minutes for the first 42 simulated minutes on a shared 2-core machine.
network: sumo_nets/grid.net.xml
demand:
  kind: random_trips
  period_s: 0.25
  fringe_factor: 5.0
simulation:
  duration_s: 3600.0
  step_length_s: 0.1
  frame_interval_s: 1.0
  warmup_s: 120.0
  seed: 1
pairing:
  policy: nearest
  comm_range_m: 100.0
  max_egos: 20
