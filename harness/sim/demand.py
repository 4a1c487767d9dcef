"""Deterministic demand and the run's replayable SUMO inputs.

:func:`write_sumo_inputs` writes ``<out>/sumo/``:

- ``routes.rou.xml`` -- random trips routed by randomTrips.py/duarouter from the demand
  seed (kind ``random_trips``), or copies of the scenario's route files (kind ``routes``,
  ``routes_0.rou.xml``, ...);
- ``run.sumocfg`` -- the network by absolute path, the route files, begin/end, step length,
  ``--seed`` and the processing options, so that ``sumo -c <out>/sumo/run.sumocfg``
  replays the run's traffic exactly.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.config import Scenario
from harness.errors import ToolError
from harness.sim.nets import resolve_reference, sumo_tool

__all__ = ["SumoInputs", "derive_seeds", "write_sumo_inputs", "random_trips"]

#: Named random streams derived from the scenario seed, in a fixed order (append only, so
#: adding a stream never changes another stream's numbers).
# New streams go at the end: spawn() children are by position, so the others keep their seeds.
SEED_STREAMS = ("sumo", "demand", "egos", "phases", "codes", "noise", "rcs", "pose", "pose_extra")


def derive_seeds(seed: int) -> dict[str, np.random.SeedSequence]:
    """Child seed sequences of the root `seed`, one per name in :data:`SEED_STREAMS`.

    ``derive_seeds(s)["sumo"].generate_state(1)[0] % 2**31`` is the integer SUMO gets;
    ``np.random.default_rng(derive_seeds(s)["phases"])`` a generator.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    children = np.random.SeedSequence(int(seed)).spawn(len(SEED_STREAMS))
    return dict(zip(SEED_STREAMS, children))


def _int_seed(ss: np.random.SeedSequence) -> int:
    # SUMO and randomTrips take a 31-bit integer seed.
    return int(ss.generate_state(1, dtype=np.uint32)[0] % 2**31)


@dataclass(frozen=True)
class SumoInputs:
    """The files of a run's SUMO inputs (absolute paths).

    Attributes
    ----------
    config_file : Path
        ``<out>/sumo/run.sumocfg``.
    net_file : Path
        The network (outside the run folder, referenced).
    route_files : tuple of Path
        Route files inside ``<out>/sumo/``.
    sumo_seed : int
        ``--seed`` written into the configuration.
    """

    config_file: Path
    net_file: Path
    route_files: tuple[Path, ...]
    sumo_seed: int


def random_trips(net_file: str | os.PathLike[str], routes_file: str | os.PathLike[str], *,
                 seed: int, begin_s: float, end_s: float, period_s: float, fringe_factor: float,
                 min_distance_m: float = 0.0, vehicle_class: str = "passenger",
                 validate: bool = True, prefix: str = "") -> Path:
    """Routed random trips with ``randomTrips.py`` (subprocess, this interpreter).

    Parameters
    ----------
    net_file, routes_file : path-like
        Network in, routes out (``-r``: trips routed by duarouter). The trips file is
        written beside the routes as ``trips.trips.xml``.
    seed : int
        ``--seed`` of randomTrips (Python's random; deterministic for a given SUMO version).
    begin_s, end_s, period_s : float
        Departures in [begin_s, end_s) every `period_s` seconds on average.
    fringe_factor, min_distance_m, vehicle_class, validate, prefix
        randomTrips options ``--fringe-factor``, ``--min-distance``, ``--vehicle-class``,
        ``--validate``, ``--prefix`` (vehicle id prefix).

    Returns
    -------
    Path
        `routes_file`.

    Raises
    ------
    ToolError
        (a RuntimeError) If randomTrips fails or writes no vehicle; one line, with its last
        output line.
    """
    routes = Path(routes_file)
    trips = routes.with_name("trips.trips.xml")
    cmd = [
        sys.executable, str(sumo_tool("randomTrips.py")),
        "-n", str(net_file), "-o", str(trips), "-r", str(routes),
        "--seed", str(int(seed)), "-b", f"{begin_s:g}", "-e", f"{end_s:g}",
        "-p", f"{period_s:g}", "--fringe-factor", f"{fringe_factor:g}",
        "--min-distance", f"{min_distance_m:g}", "--vehicle-class", vehicle_class,
        # Insert on the best lane at the fastest safe speed, as SUMO's own demos do.
        "--trip-attributes", 'departLane="best" departSpeed="max"',
    ]
    if validate:
        cmd.append("--validate")
    if prefix:
        cmd += ["--prefix", prefix]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=routes.parent)
    if proc.returncode != 0 or not routes.is_file():
        lines = (proc.stderr or proc.stdout).strip().splitlines() or ["(no output)"]
        raise ToolError(f"randomTrips.py failed ({proc.returncode}) on {Path(net_file).name}: {lines[-1].strip()}")
    if b"<vehicle" not in routes.read_bytes():
        raise ToolError(f"randomTrips.py found no routable trip on {Path(net_file).name} (demand.vehicle_class "
                        f"{vehicle_class!r}, demand.min_distance_m {min_distance_m:g})")
    return routes


def _sumocfg(net: Path, routes: list[str], *, begin_s: float, end_s: float, step_s: float,
             seed: int, time_to_teleport_s: float) -> ET.ElementTree:
    root = ET.Element("configuration")
    inp = ET.SubElement(root, "input")
    ET.SubElement(inp, "net-file", value=str(net))
    ET.SubElement(inp, "route-files", value=",".join(routes))
    tm = ET.SubElement(root, "time")
    ET.SubElement(tm, "begin", value=f"{begin_s:g}")
    ET.SubElement(tm, "end", value=f"{end_s:g}")
    ET.SubElement(tm, "step-length", value=f"{step_s:g}")
    proc = ET.SubElement(root, "processing")
    ET.SubElement(proc, "time-to-teleport", value=f"{time_to_teleport_s:g}")
    # Shipped route files (A10KW) contain a few unroutable vehicles; skip, don't abort.
    ET.SubElement(proc, "ignore-route-errors", value="true")
    rnd = ET.SubElement(root, "random_number")
    ET.SubElement(rnd, "seed", value=str(seed))
    rep = ET.SubElement(root, "report")
    ET.SubElement(rep, "no-step-log", value="true")
    ET.SubElement(rep, "no-warnings", value="true")
    ET.SubElement(rep, "duration-log.disable", value="true")
    tree = ET.ElementTree(root)
    ET.indent(tree)
    return tree


def write_sumo_inputs(scenario: Scenario, out_dir: str | os.PathLike[str]) -> SumoInputs:
    """Write the run's SUMO inputs into ``<out_dir>/sumo/`` (see the module docstring).

    Parameters
    ----------
    scenario : Scenario
        A loaded scenario (its file references are resolved again here).
    out_dir : path-like
        The run folder.

    Returns
    -------
    SumoInputs
    """
    sumo_dir = Path(out_dir).resolve() / "sumo"
    sumo_dir.mkdir(parents=True, exist_ok=True)
    net = resolve_reference(scenario.network.file)
    sim, dem = scenario.simulation, scenario.demand
    seeds = derive_seeds(sim.seed)
    route_paths: list[Path] = []
    if dem.kind == "random_trips":
        end = sim.duration_s if dem.end_s is None else dem.end_s
        route_paths.append(random_trips(
            net, sumo_dir / "routes.rou.xml", seed=_int_seed(seeds["demand"]),
            begin_s=dem.begin_s, end_s=end, period_s=dem.period_s,
            fringe_factor=dem.fringe_factor, min_distance_m=dem.min_distance_m,
            vehicle_class=dem.vehicle_class, validate=dem.validate))
    else:
        for i, ref in enumerate(dem.route_files):
            src = resolve_reference(ref)
            dst = sumo_dir / f"routes_{i}{''.join(src.suffixes[-2:]) or '.xml'}"
            shutil.copyfile(src, dst)
            route_paths.append(dst)
    sumo_seed = _int_seed(seeds["sumo"])
    cfg = sumo_dir / "run.sumocfg"
    _sumocfg(net, [p.name for p in route_paths], begin_s=0.0, end_s=sim.duration_s,
             step_s=sim.step_length_s, seed=sumo_seed,
             time_to_teleport_s=sim.time_to_teleport_s).write(cfg, encoding="UTF-8",
                                                               xml_declaration=True)
    return SumoInputs(cfg, net, tuple(route_paths), sumo_seed)
