# The smallest scenario: only the network; everything else takes its documented default
# (see harness.config.schema_table()): 300 s of random trips, a frame every 0.1 s for
# every vehicle, the paper's radar.
network: sumo_nets/spider.net.xml
