"""Reading SUMO --fcd-output files in tests (imported by test modules, not a test itself)."""

import xml.etree.ElementTree as ET


def read_fcd(path):
    """time -> {id: (x, y, angle)} from a SUMO --fcd-output file."""
    out = {}
    for ts in ET.parse(path).getroot().iter("timestep"):
        out[round(float(ts.get("time")), 6)] = {
            v.get("id"): tuple(float(v.get(k)) for k in ("x", "y", "angle")) for v in ts.iter("vehicle")}
    return out
