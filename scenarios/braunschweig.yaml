# Braunschweig inner city (the OSM extract shipped with SUMO under tools/game/bs3d),
# random trips between edges at least 200 m apart, five minutes after a one-minute warm-up.
network: sumo:game/bs3d/bs.net.xml
demand:
  kind: random_trips
  period_s: 1.0
  fringe_factor: 5.0
  min_distance_m: 200.0
simulation:
  duration_s: 300.0
  step_length_s: 0.1
  frame_interval_s: 0.5
  warmup_s: 60.0
  seed: 1
pairing:
  policy: nearest
  comm_range_m: 100.0
  max_egos: 30
