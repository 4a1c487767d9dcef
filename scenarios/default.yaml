# Default scenario (`harness run`): the synthetic urban grid (sumo_nets/grid.net.xml) with
# four minutes of random traffic, radar frames every 0.5 s for up to 20 egos after a
# one-minute warm-up. Every field not named here has its default (harness.config).
network: sumo_nets/grid.net.xml
demand:
  kind: random_trips
  period_s: 1.0          # one new trip per second
  fringe_factor: 5.0
simulation:
  duration_s: 240.0
  step_length_s: 0.1
  frame_interval_s: 0.5
  warmup_s: 60.0
  seed: 1
pairing:
  policy: nearest
  comm_range_m: 100.0
  max_egos: 20
