# The A10 motorway ring near Berlin with the routes SUMO ships for it (tools/game/A10KW):
# cars and trucks on the motorway and its ramps. The cooperator is the nearest vehicle
# ahead, and the V2V range is longer than in town.
network: sumo:game/A10KW/osm.net.xml
demand:
  kind: routes
  route_files:
    - sumo:game/A10KW/osm.passenger.rou.xml
    - sumo:game/A10KW/osm.truck.rou.xml
    - sumo:game/A10KW/osm.passenger_mw.rou.xml
    - sumo:game/A10KW/osm.truck_mw.rou.xml
    - sumo:game/A10KW/osm.passenger_mwb.rou.xml
    - sumo:game/A10KW/osm.truck_mwb.rou.xml
simulation:
  duration_s: 300.0
  step_length_s: 0.1
  frame_interval_s: 0.5
  warmup_s: 120.0
  seed: 1
radar:
  fov_deg: 90.0
pairing:
  policy: ahead
  comm_range_m: 200.0
  max_egos: 30
