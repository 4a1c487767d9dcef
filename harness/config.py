"""Scenario schema: typed, frozen, validated once, with a documented default and unit per field.

A scenario YAML has the sections below; every field has a default, so the minimal file is

.. code-block:: yaml

    network: sumo_nets/grid.net.xml

(``network: <ref>`` is shorthand for ``network: {file: <ref>}``; references are explained in
:mod:`harness.sim.nets`). :func:`schema_table` renders all fields with defaults and units.

Any problem -- YAML syntax, unknown key, wrong type, value out of range, missing file,
unknown method name -- raises :class:`ConfigError` with the one-line message
``<file>: <dotted.key>: <problem>``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import re
import types
import typing
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

from harness.errors import ConfigError
from harness.registry import Registry

__all__ = [
    "ConfigError",
    "NetworkConfig",
    "DemandConfig",
    "SimulationConfig",
    "RadarConfig",
    "LinkBudgetConfig",
    "PairingConfig",
    "LocalizerConfig",
    "SceneConfig",
    "PoseConfig",
    "Scenario",
    "load_scenario",
    "parse_scenario",
    "scenario_hash",
    "default_registries",
    "schema_table",
    "yaml_load",
]


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader, with numbers as people write them.

    YAML 1.1 (PyYAML) reads ``2e8`` and ``-3e-2`` as strings: its float needs a decimal
    point. Here any decimal number with an exponent is a float (YAML 1.2 does the same).
    """


def _construct_mapping(loader: _Loader, node: yaml.MappingNode, deep: bool = False) -> dict:
    # a key given twice: PyYAML keeps the last one silently, which hides a typo or a paste
    seen: dict[Any, Any] = {}
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":  # '<<: *anchor', flattened by PyYAML
            continue
        key = loader.construct_object(key_node, deep=deep)
        try:
            first = seen.setdefault(key, key_node.start_mark)
        except TypeError:  # unhashable: construct_mapping reports it
            continue
        if first is not key_node.start_mark:
            raise yaml.constructor.ConstructorError(
                None, None, f"key {key!r} appears twice (lines {first.line + 1} and {key_node.start_mark.line + 1})",
                key_node.start_mark)
    return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def yaml_load(text: str) -> Any:
    """Parse YAML the way scenario files and ``--set`` values are parsed (``2e8`` is a number)."""
    return yaml.load(text, Loader=_Loader)  # noqa: S506 -- a SafeLoader subclass


def _f(default: Any, doc: str, *, unit: str = "", gt: float | None = None,
       ge: float | None = None, le: float | None = None, lt: float | None = None,
       method: bool = False) -> Any:
    """A dataclass field with its documentation, unit and range in the metadata.

    ``method=True`` marks a name looked up in a registry (see :func:`default_registries`).
    """
    meta = {"doc": doc, "unit": unit, "gt": gt, "ge": ge, "le": le, "lt": lt, "method": method}
    if isinstance(default, (list, tuple)):
        return field(default_factory=lambda: tuple(default), metadata=meta)
    return field(default=default, metadata=meta)


@dataclass(frozen=True)
class NetworkConfig:
    """The SUMO network."""

    file: str = _f("", "network reference: sumo:<path under SUMO_HOME/tools>, or a path "
                       "relative to the scenario file or the repo (required)")


@dataclass(frozen=True)
class DemandConfig:
    """Traffic demand, generated deterministically from the simulation seed."""

    kind: Literal["random_trips", "routes"] = _f(
        "random_trips", "random_trips: randomTrips.py on the network; routes: route_files as given")
    period_s: float = _f(1.0, "mean time between inserted trips (randomTrips --period)",
                         unit="s", gt=0)
    fringe_factor: float = _f(5.0, "weight of fringe edges as trip start/end (--fringe-factor)",
                              ge=0)
    min_distance_m: float = _f(0.0, "minimum straight-line trip distance (--min-distance)",
                               unit="m", ge=0)
    begin_s: float = _f(0.0, "first trip departure", unit="s", ge=0)
    end_s: float | None = _f(None, "last trip departure; null = simulation.duration_s",
                             unit="s", gt=0)
    vehicle_class: str = _f("passenger", "SUMO vehicle class of the random trips")
    validate: bool = _f(True, "drop trips with no route (randomTrips --validate)")
    route_files: tuple[str, ...] = _f((), "route files for kind=routes (references like "
                                          "network.file), copied into the run folder")


@dataclass(frozen=True)
class SimulationConfig:
    """SUMO time stepping and the radar frame clock."""

    duration_s: float = _f(300.0, "simulated time (SUMO end)", unit="s", gt=0)
    step_length_s: float = _f(0.1, "SUMO step length (SUMO's least is 0.001 s)", unit="s", ge=0.001, le=10)
    frame_interval_s: float = _f(0.1, "time between radar frames; a multiple of step_length_s",
                                 unit="s", gt=0)
    warmup_s: float = _f(0.0, "simulated time before the first radar frame", unit="s", ge=0)
    seed: int = _f(1, "root seed: SUMO --seed, demand, egos, phases, codes and noise derive "
                      "from it", ge=0, lt=2**31)
    time_to_teleport_s: float = _f(300.0, "SUMO --time-to-teleport; <= 0 disables teleports",
                                   unit="s")


@dataclass(frozen=True)
class RadarConfig:
    """PMCW radar of every vehicle (paper's defaults)."""

    bandwidth_hz: float = _f(150e6, "chip rate = bandwidth (paper: 150 MHz), 1 MHz to 10 GHz", unit="Hz",
                              ge=1e6, le=1e10)
    code_length: int = _f(50, "code length L (paper: 50); unambiguous delay L / bandwidth",
                          ge=2)
    num_antennas: int = _f(10, "receive ULA elements N (paper: 10); at least 2 for an angle",
                           ge=2)
    fov_deg: float = _f(120.0, "full field of view, centred on the heading", unit="deg",
                        gt=0, le=180)
    max_range_m: float = _f(50.0, "targets farther than this from the ego's radar are ignored",
                            unit="m", gt=0)
    min_range_m: float = _f(1.0, "targets nearer than this are ignored (radar equation "
                                 "diverges)", unit="m", ge=0)
    max_echo_range_m: float = _f(150.0, "vehicles out to this range (and >= max_range_m) send "
                                        "echoes, folded into the delay window, not counted as "
                                        "targets (default 3 unambiguous ranges)", unit="m", gt=0)
    target_point: Literal["center", "rear", "front"] = _f(
        "center", "a target vehicle's reference point: centre, rear or front bumper")


@dataclass(frozen=True)
class LinkBudgetConfig:
    """Radar equation scaling: a reference target at a reference range has the stated SNR."""

    reference_rcs_m2: float = _f(10.0, "RCS of the reference target", unit="m^2", gt=0)
    reference_range_m: float = _f(20.0, "range of the reference target (bi-static: both legs)",
                                  unit="m", gt=0)
    snr_mono_db: float = _f(20.0, "mono-static per-sample SNR of the reference target",
                            unit="dB", ge=-100, le=100)
    snr_bi_db: float = _f(25.0, "bi-static per-sample SNR of the reference target", unit="dB", ge=-100,
                          le=100)
    target_rcs_m2: float | None = _f(None, "mean RCS of every target vehicle; null = per SUMO "
                                           "vehicle class (harness.scene.rcs, README)",
                                     unit="m^2", gt=0)
    rcs_model: Literal["constant", "swerling1", "swerling3"] = _f(
        "swerling1", "RCS fluctuation, drawn per frame, target and system: constant, "
                     "swerling1 (exponential power), swerling3 (chi-square, 4 dof)")
    noise_var: float = _f(1.0, "noise variance sigma^2 per frequency-domain sample", gt=0)


@dataclass(frozen=True)
class PairingConfig:
    """Egos and their cooperating transmitters."""

    policy: str = _f("nearest", "pairing policy name (harness.frames.PAIRING_POLICIES)",
                     method=True)
    comm_range_m: float = _f(100.0, "V2V range: cooperators farther than this are not used",
                             unit="m", gt=0)
    max_egos: int | None = _f(None, "egos per frame: null = every vehicle, else a seeded "
                                    "sample of at most this many", ge=1)
    cooperators: int = _f(1, "cooperators per ego: the policy's best N, each a bi-static system "
                             "with its own code and visibility", ge=1, le=8)


@dataclass(frozen=True)
class LocalizerConfig:
    """Localizer methods by name; the fields of :class:`harness.localize.pipeline.LocalizerOptions`
    (``LocalizerOptions(**dataclasses.asdict(scenario.localizer))``). The paper's method is
    ``{estimator: fft, grid: [256, 256], association: exhaustive, fusion: amplitude,
    cooperative: two_step}``."""

    estimator: str = _f("nomp", "delay/DOA estimator: fft (paper) or nomp (off-grid refined)",
                        method=True)
    grid: tuple[int, int] | None = _f(None, "FFT search grid (M_tau, M_theta), at least "
                                            "(code_length, num_antennas); null = the "
                                            "estimator's default (fft 256 x 256, nomp 128 x 32; "
                                            "the direct estimator's search 96 x 24), "
                                            "grown by powers of two where the code or array "
                                            "is larger", ge=1)
    association: str = _f("hungarian", "mono/bi association: exhaustive, greedy, hungarian, gnn",
                          method=True)
    fusion: str = _f("covariance", "fusion: amplitude (paper eq. 29), covariance, wls",
                     method=True)
    cooperative: str = _f("direct", "cooperative estimate: direct (one fit of target locations "
                                    "to both systems' data) or two_step (per-system estimates, "
                                    "association, fusion)", method=True)
    detection: Literal["known", "cfar"] = _f(
        "cfar", "cfar: each system (and the joint direct fit) detects its targets at the false-alarm "
                "rate pfa (harness.localize.detect); known: each extracts the targets it has in view "
                "(the paper's oracle)")
    pfa: float = _f(1e-3, "cfar: probability that a noise-only frame gives a detection, per system",
                    gt=0, le=0.1)
    max_targets: int = _f(40, "cfar: most detections per frame and system (folded echoes "
                          "from beyond max_range_m included)", ge=1, le=64)
    fold_prior: Literal["radar_equation", "none"] = _f(
        "radar_equation", "cfar: where an echo's range fold is not told by the delays, the power the radar "
                          "equation predicts at each fold decides it (harness.localize.ghosts): folded "
                          "ghosts of vehicles beyond the window are dropped; none: the nearest fold is kept")
    duplicates: Literal["drop", "keep"] = _f(
        "drop", "cfar, direct: a joint detection that is another's bi-static echo, displaced along the same "
                "bearing by the reported pose's error (bi-static paths within 3 sigma of the pose's, where 3 sigma "
                "exceeds a range cell, c / B), is dropped "
                "(harness.localize.ghosts.joint_duplicates), and so is one within a quarter of a resolution cell "
                "of a stronger one, in range and angle at once (joint_coincident); keep: every detection is "
                "reported")


@dataclass(frozen=True)
class MetricsConfig:
    """Error and set metrics of a run."""

    gospa_c_m: float = _f(2.0, "GOSPA cutoff c (alpha = 2, p = 2): a pair of estimate and target this far "
                               "apart or more is a miss and a false estimate", unit="m", gt=0, le=1000)
    truth: Literal["scene", "view"] = _f(
        "scene", "cfar: the true targets each method is scored against (Pd, GOSPA, outcome rows); "
                 "scene: those in the ego's view, seen by any of the frame's systems (a single "
                 "system misses what it cannot see); view: each system's own view (bi-static: "
                 "both legs clear), coop the scene. Known counts always score each system's view")
    guard_m: float = _f(1.0, "cfar: every method reports estimates out to max_range_m + guard_m from "
                             "the ego; an estimate of a vehicle beyond max_range_m (within c of one "
                             "nearer than max_range_m + guard_m + c) is neither a hit nor false "
                             "(one range cell at the defaults)", unit="m", ge=0)


@dataclass(frozen=True)
class SceneConfig:
    """What of the physical scene is modelled beyond the free-space radar equation."""

    occlusion: bool = _f(True, "a leg (radar or cooperator to target) crossing another vehicle's "
                               "footprint is blocked (harness.scene.visibility)")


@dataclass(frozen=True)
class PoseConfig:
    """Errors of the geometry the localizer is told (harness.scene.pose), drawn per frame;
    the signal uses the true geometry."""

    position_std_m: float = _f(0.1, "per-axis std of the ego's and the cooperator's reported "
                                    "positions (GNSS-RTK/INS class in traffic; README)",
                               unit="m", ge=0, le=100)
    heading_std_deg: float = _f(0.2, "std of the ego's reported heading (dual-antenna GNSS/INS "
                                     "class; README)", unit="deg", ge=0, le=180)
    clock_std_ns: float = _f(0.3, "std of the cooperator-ego clock offset, a bias of the "
                                  "bi-static delay (1 ns = 30 cm of path; README)",
                             unit="ns", ge=0, le=1000)


_SECTIONS = {
    "network": NetworkConfig,
    "demand": DemandConfig,
    "simulation": SimulationConfig,
    "radar": RadarConfig,
    "link_budget": LinkBudgetConfig,
    "pairing": PairingConfig,
    "localizer": LocalizerConfig,
    "scene": SceneConfig,
    "metrics": MetricsConfig,
    "pose": PoseConfig,
}


@dataclass(frozen=True)
class Scenario:
    """A resolved scenario: all defaults filled, file references normalized.

    Attributes
    ----------
    name : str
        Scenario name (default: the YAML file's stem).
    network, demand, simulation, radar, link_budget, pairing, localizer, scene, metrics, pose
        The sections; see each class.
    """

    name: str = _f("", "scenario name, the default run folder results/<name>: a plain folder name; default "
                       "the file name without .yaml")
    network: NetworkConfig = field(default_factory=NetworkConfig)
    demand: DemandConfig = field(default_factory=DemandConfig)
    simulation: SimulationConfig = field(default_factory=SimulationConfig)
    radar: RadarConfig = field(default_factory=RadarConfig)
    link_budget: LinkBudgetConfig = field(default_factory=LinkBudgetConfig)
    pairing: PairingConfig = field(default_factory=PairingConfig)
    localizer: LocalizerConfig = field(default_factory=LocalizerConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    metrics: MetricsConfig = field(default_factory=MetricsConfig)
    pose: PoseConfig = field(default_factory=PoseConfig)

    def to_dict(self) -> dict[str, Any]:
        """The resolved scenario as plain JSON-able types (tuples become lists)."""
        return json.loads(json.dumps(dataclasses.asdict(self)))

    def scenario_hash(self) -> str:
        """sha256 hex digest of the canonical JSON of :meth:`to_dict`."""
        canonical = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"),
                               allow_nan=False)
        return hashlib.sha256(canonical.encode()).hexdigest()

    @property
    def frame_every_steps(self) -> int:
        """SUMO steps per radar frame."""
        return round(self.simulation.frame_interval_s / self.simulation.step_length_s)


def scenario_hash(scenario: Scenario) -> str:
    """sha256 of the scenario's canonical JSON; see :meth:`Scenario.scenario_hash`."""
    return scenario.scenario_hash()


# --------------------------------------------------------------------------------------
# Registries

_LOCALIZER_REGISTRIES = {
    # dotted key -> (module, attribute) of the registry that knows the names
    "localizer.estimator": ("harness.localize.estimate", "ESTIMATORS"),
    "localizer.association": ("harness.localize.associate", "ASSOCIATIONS"),
    "localizer.fusion": ("harness.localize.fuse", "FUSIONS"),
    "localizer.cooperative": ("harness.localize.pipeline", "COOPERATIVE_METHODS"),
}


def default_registries() -> dict[str, Registry | Collection[str]]:
    """Registries that check the method names of a scenario, by dotted key.

    The pairing policies come from :mod:`harness.frames`. The localizer's registries are
    taken from their modules when those exist; until the localizer lands, its names are
    only type-checked.
    """
    import importlib

    from harness.frames import PAIRING_POLICIES

    regs: dict[str, Registry | Collection[str]] = {"pairing.policy": PAIRING_POLICIES}
    for key, (module, attr) in _LOCALIZER_REGISTRIES.items():
        try:
            regs[key] = getattr(importlib.import_module(module), attr)
        except (ImportError, AttributeError):
            pass
    return regs


# --------------------------------------------------------------------------------------
# Validation


class _Invalid(Exception):
    """Internal: a problem at a dotted key, turned into a ConfigError with the file name."""

    def __init__(self, key: str, problem: str) -> None:
        super().__init__(key, problem)
        self.key = key
        self.problem = problem


def _type_name(value: Any) -> str:
    return "null" if value is None else type(value).__name__


def _check_range(key: str, value: float, meta: Mapping[str, Any]) -> None:
    gt, ge, le, lt = meta.get("gt"), meta.get("ge"), meta.get("le"), meta.get("lt")

    def num(b: float) -> str:
        return str(int(b)) if float(b).is_integer() else f"{b:g}"

    lo = f"({num(gt)}" if gt is not None else f"[{num(ge)}" if ge is not None else None
    hi = f"{num(le)}]" if le is not None else f"{num(lt)})" if lt is not None else None
    ok = ((gt is None or value > gt) and (ge is None or value >= ge)
          and (le is None or value <= le) and (lt is None or value < lt))
    if ok:
        return
    if lo and hi:
        raise _Invalid(key, f"must be in {lo}, {hi}, got {value!r}")
    if lo:
        raise _Invalid(key, f"must be {'>' if gt is not None else '>='} {lo[1:]}, got {value!r}")
    raise _Invalid(key, f"must be {'<=' if le is not None else '<'} {hi[:-1]}, got {value!r}")


def _convert(key: str, value: Any, tp: Any, meta: Mapping[str, Any]) -> Any:
    """Check `value` against the annotation `tp`; return it in the field's type."""
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        (inner,) = [a for a in args if a is not type(None)]
        return _convert(key, value, inner, meta)
    if origin is Literal:
        if value not in args:
            raise _Invalid(key, f"must be one of {', '.join(map(str, args))}, got {value!r}")
        return value
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise _Invalid(key, f"expected a list, got {_type_name(value)} {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(f"{key}[{i}]", v, args[0], meta) for i, v in enumerate(value))
        if len(value) != len(args):
            raise _Invalid(key, f"expected a list of {len(args)} items, got {len(value)}")
        return tuple(_convert(f"{key}[{i}]", v, a, meta) for i, (v, a) in enumerate(zip(value, args)))
    if tp is bool:
        if not isinstance(value, bool):
            raise _Invalid(key, f"expected true or false, got {_type_name(value)} {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise _Invalid(key, f"expected an integer, got {_type_name(value)} {value!r}")
        _check_range(key, value, meta)
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise _Invalid(key, f"expected a number, got {_type_name(value)} {value!r}")
        value = float(value)
        if not math.isfinite(value):
            raise _Invalid(key, f"must be finite, got {value!r}")
        _check_range(key, value, meta)
        return value
    if tp is str:
        if not isinstance(value, str):
            raise _Invalid(key, f"expected a string, got {_type_name(value)} {value!r}")
        return value
    raise TypeError(f"unsupported schema type {tp!r} at {key}")  # a bug in the schema


def _build(cls: type, raw: Any, prefix: str) -> Any:
    """Instantiate dataclass `cls` from the mapping `raw`, checking every key."""
    if raw is None:
        raw = {}
    if not isinstance(raw, Mapping):
        raise _Invalid(prefix, f"expected a mapping, got {_type_name(raw)} {raw!r}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for k in raw:
        if k not in fields:
            known = ", ".join(fields)
            raise _Invalid(f"{prefix}.{k}" if prefix else str(k),
                           f"unknown key; known keys here: {known}")
    kwargs = {}
    for name, f in fields.items():
        if name not in raw:
            continue
        key = f"{prefix}.{name}" if prefix else name
        tp = hints[name]
        if dataclasses.is_dataclass(tp):
            kwargs[name] = _build(tp, raw[name], key)
        else:
            kwargs[name] = _convert(key, raw[name], tp, f.metadata)
    return cls(**kwargs)


def _check_methods(scenario: Scenario, registries: Mapping[str, Registry | Collection[str]]) -> None:
    for key, registry in registries.items():
        section, name = key.split(".")
        value = getattr(getattr(scenario, section), name)
        if value not in registry:
            known = registry.names() if isinstance(registry, Registry) else sorted(registry)
            what = registry.name if isinstance(registry, Registry) else "name"
            raise _Invalid(key, f"unknown {what} {value!r}; known: {', '.join(known)}")


#: SUMO's vehicle classes (``vClass``) that ``demand.vehicle_class`` may take: the current ones
#: of SUMO 1.28 (``sumolib.net.lane.SUMO_VEHICLE_CLASSES`` less the deprecated).
SUMO_VEHICLE_CLASSES = (
    "passenger", "private", "taxi", "bus", "coach", "delivery", "truck", "trailer", "emergency", "authority", "army",
    "vip", "hov", "motorcycle", "moped", "bicycle", "pedestrian", "evehicle", "tram", "rail_urban", "rail",
    "rail_electric", "ship", "subway", "aircraft", "wheelchair", "scooter", "drone", "container", "cable_car",
    "custom1", "custom2",
)

#: Largest per-sample signal power (noise_var x SNR) a target may reach: the FFT search runs
#: in single precision (max 3.4e38), and the grid adds up to (N L)^2 on top.
MAX_SAMPLE_POWER = 1e30

#: Most random trips a scenario may ask randomTrips.py for: it writes every trip before SUMO
#: starts (10^5 trips on the spider network: 13 s, 85 MB of memory, 17 MB of files; 10^6: 115 s,
#: 460 MB, 175 MB; 10^9, a duration of 1e9 s, filled 2.4 GB of memory in 6 s).
MAX_RANDOM_TRIPS = 1_000_000

#: Largest scenario file read (bytes).
MAX_SCENARIO_BYTES = 1_000_000

#: Most unambiguous ranges (delay windows, ``c L / (2 B)``) out to ``radar.max_echo_range_m``: the
#: joint search spans each of them (its cell maps grow with their number; the default is 3, and
#: 1e9 m asked numpy for 19 GiB for one block).
MAX_ECHO_WINDOWS = 16

#: Most cells of an FFT search grid (``localizer.grid``, ``--grid``): a frame's search holds a few
#: arrays of 8 bytes a cell (32 MiB each at this size; the defaults are 128 x 32 and 256 x 256),
#: and 10^6 x 10^6 asked numpy for 7.3 TiB at once.
MAX_GRID_CELLS = 2 ** 22


def grid_cells_problem(grid) -> str | None:
    """Why an (M_tau, M_theta) grid is too large, or None (:data:`MAX_GRID_CELLS`)."""
    cells = int(grid[0]) * int(grid[1])
    if cells <= MAX_GRID_CELLS:
        return None
    return (f"{grid[0]} x {grid[1]} = {cells:,} cells is more than {MAX_GRID_CELLS:,} (a frame's search holds "
            f"8 bytes a cell several times over); give a coarser grid, e.g. 4096 x 1024")


def _check_link_budget(sc: Scenario) -> None:
    """The strongest target the link budget allows must fit the single-precision search."""
    lb = sc.link_budget
    rcs = lb.target_rcs_m2
    if rcs is None:
        try:
            from harness.scene.rcs import RCS_BY_CLASS_M2

            rcs = max(RCS_BY_CLASS_M2.values())
        except ImportError:  # pragma: no cover
            return
    r_min = max(sc.radar.min_range_m, 1e-3)  # where frames.py clamps the radar equation
    # log10 of noise_var x SNR x RCS ratio x (R_ref / R_min)^4, the nearest strongest target's power
    log_power = (math.log10(lb.noise_var) + max(lb.snr_mono_db, lb.snr_bi_db) / 10
                 + math.log10(rcs / lb.reference_rcs_m2) + 4 * math.log10(lb.reference_range_m / r_min))
    if log_power > math.log10(MAX_SAMPLE_POWER):
        raise _Invalid("link_budget", f"a target at radar.min_range_m would have power 1e{log_power:.0f} per "
                                      f"sample (noise_var x SNR x RCS / reference_rcs_m2 x (reference_range_m / "
                                      f"min_range_m)^4), above {MAX_SAMPLE_POWER:g}, more than the "
                                      f"single-precision search holds; lower snr_mono_db / snr_bi_db, noise_var "
                                      f"or the RCS")


def _check_cross(sc: Scenario) -> None:
    _check_link_budget(sc)
    sim = sc.simulation
    ratio = sim.frame_interval_s / sim.step_length_s
    if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6:
        raise _Invalid("simulation.frame_interval_s",
                       f"must be a whole multiple of step_length_s = {sim.step_length_s:g}, "
                       f"got {sim.frame_interval_s:g}")
    if sim.warmup_s >= sim.duration_s:
        raise _Invalid("simulation.warmup_s",
                       f"must be < duration_s = {sim.duration_s:g}, got {sim.warmup_s:g}")
    if sc.radar.max_echo_range_m < sc.radar.max_range_m:
        raise _Invalid("radar.max_echo_range_m", f"must be >= max_range_m = {sc.radar.max_range_m:g}, "
                                                 f"got {sc.radar.max_echo_range_m:g}")
    from harness.radar.waveform import SPEED_OF_LIGHT_M_S

    window_m = SPEED_OF_LIGHT_M_S * sc.radar.code_length / (2.0 * sc.radar.bandwidth_hz)
    if sc.radar.max_echo_range_m > MAX_ECHO_WINDOWS * window_m * (1 + 1e-9):
        # the joint search spans every delay window out to max_echo_range_m (its maps grow with them)
        raise _Invalid("radar.max_echo_range_m", f"must be at most {MAX_ECHO_WINDOWS} unambiguous ranges of c "
                                                 f"code_length / (2 bandwidth_hz) = {window_m:.4g} m "
                                                 f"({MAX_ECHO_WINDOWS * window_m:.4g} m), got "
                                                 f"{sc.radar.max_echo_range_m:g}")
    if sc.radar.min_range_m >= sc.radar.max_range_m:
        raise _Invalid("radar.min_range_m", f"must be < max_range_m = {sc.radar.max_range_m:g}, "
                                            f"got {sc.radar.min_range_m:g}")
    d = sc.demand
    end = sim.duration_s if d.end_s is None else d.end_s
    if d.kind == "random_trips" and d.begin_s >= end:
        raise _Invalid("demand.begin_s", f"must be < end_s = {end:g}, got {d.begin_s:g}")
    if d.kind == "random_trips" and (end - d.begin_s) / d.period_s > MAX_RANDOM_TRIPS:
        raise _Invalid("demand.period_s", f"{(end - d.begin_s) / d.period_s:.3g} random trips ((end_s - begin_s) / "
                                          f"period_s = ({end:g} - {d.begin_s:g}) / {d.period_s:g}) are more than "
                                          f"{MAX_RANDOM_TRIPS:,} (randomTrips.py writes them all before SUMO "
                                          f"starts); raise period_s, shorten the demand window, or give route "
                                          f"files (demand.kind: routes)")
    if d.vehicle_class not in SUMO_VEHICLE_CLASSES:
        raise _Invalid("demand.vehicle_class", f"unknown SUMO vehicle class {d.vehicle_class!r}; known: "
                                               f"{', '.join(SUMO_VEHICLE_CLASSES)}")
    if d.kind == "routes" and not d.route_files:
        raise _Invalid("demand.route_files", "kind 'routes' needs at least one route file")
    if d.kind == "random_trips" and d.route_files:
        raise _Invalid("demand.route_files", "read only with demand.kind: routes (random_trips generates its own "
                                             "trips): set kind: routes, or drop route_files")
    grid = sc.localizer.grid
    if grid is not None and (grid[0] < sc.radar.code_length or grid[1] < sc.radar.num_antennas):
        raise _Invalid("localizer.grid", f"must be at least (code_length, num_antennas) = "
                                         f"({sc.radar.code_length}, {sc.radar.num_antennas}), "
                                         f"got {list(grid)}")
    if grid is not None and grid_cells_problem(grid):
        raise _Invalid("localizer.grid", grid_cells_problem(grid))
    if not sc.network.file:
        raise _Invalid("network.file", "required: name the SUMO network")
    if sc.name and (sc.name in (".", "..") or sc.name.startswith(".") or "/" in sc.name or "\\" in sc.name
                    or os.sep in sc.name or "\0" in sc.name):
        # the default run folder is results/<name>: a name must not lead out of it
        raise _Invalid("name", f"must be a plain folder name (no '/', not starting with '.'), got {sc.name!r}")
    if grid is None:
        try:
            from harness.localize.estimate import DEFAULT_GRID, default_grid
        except ImportError:  # pragma: no cover -- the localizer is part of the package
            DEFAULT_GRID = {}
        # the default grid grows with the code and the array (default_grid): past the cells limit
        # the user chooses
        for method in dict.fromkeys((sc.localizer.estimator, "direct")):
            if method not in DEFAULT_GRID:
                continue
            default = default_grid(method, sc.radar.code_length, sc.radar.num_antennas)
            if grid_cells_problem(default):
                raise _Invalid("localizer.grid", f"not given, and the {method} default for (code_length, "
                                                 f"num_antennas) = ({sc.radar.code_length}, "
                                                 f"{sc.radar.num_antennas}), {default[0]} x {default[1]}: "
                                                 f"{grid_cells_problem(default)}")


def _resolve_files(sc: Scenario, base_dir: Path | None) -> Scenario:
    from harness.sim.nets import normalize_reference

    try:
        net = normalize_reference(sc.network.file, base_dir=base_dir)
    except FileNotFoundError as e:
        raise _Invalid("network.file", str(e)) from None
    routes = []
    for i, ref in enumerate(sc.demand.route_files):
        try:
            routes.append(normalize_reference(ref, base_dir=base_dir))
        except FileNotFoundError as e:
            raise _Invalid(f"demand.route_files[{i}]", str(e)) from None
    return dataclasses.replace(
        sc,
        network=dataclasses.replace(sc.network, file=net),
        demand=dataclasses.replace(sc.demand, route_files=tuple(routes)),
    )


def _schema_keys(cls: type = Scenario, prefix: str = "") -> dict[str, Any]:
    """Dotted key -> annotation for every leaf field of the schema."""
    out: dict[str, Any] = {}
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        key = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(hints[f.name]):
            out.update(_schema_keys(hints[f.name], key + "."))
        else:
            out[key] = hints[f.name]
    return out


def _apply_overrides(raw: dict[str, Any], overrides: Sequence[str]) -> dict[str, str]:
    """Set ``key.path=value`` overrides into `raw` (in place); returns key -> override text."""
    leaves = _schema_keys()
    applied: dict[str, str] = {}
    for text in overrides:
        if not isinstance(text, str) or "=" not in text:
            raise _Invalid(str(text), "override must look like key.path=value")
        key, _, value_text = text.partition("=")
        key = key.strip()
        if key not in leaves and key != "network":
            raise _Invalid(key, f"override {text!r} names no field; fields: {', '.join(leaves)}")
        try:
            value = yaml_load(value_text) if value_text.strip() else None
        except (yaml.YAMLError, RecursionError) as e:
            raise _Invalid(key, f"override {text!r}: value is not YAML ({_one_line(e) or 'nested too deeply'})") from None
        if key == "network":
            key = "network.file"
        section, _, name = key.rpartition(".")
        target = raw
        if section:
            sub = raw.get(section)
            if isinstance(sub, str) and section == "network":
                sub = {"file": sub}
            if sub is None:
                sub = {}
            if not isinstance(sub, dict):
                raise _Invalid(section, f"expected a mapping, got {_type_name(sub)} {sub!r}")
            raw[section] = sub
            target = sub
        target[name] = value
        applied[key] = text
    return applied


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split())


def parse_scenario(raw: Any, *, source: str = "<scenario>", base_dir: str | os.PathLike[str] | None = None,
                   name: str = "", overrides: Sequence[str] | None = None,
                   registries: Mapping[str, Registry | Collection[str]] | None = None) -> Scenario:
    """Build and check a :class:`Scenario` from an already parsed YAML document.

    Parameters
    ----------
    raw : mapping
        The YAML document.
    source : str
        File name used in error messages.
    base_dir : path-like, optional
        Directory relative file references are resolved against first.
    name : str
        Default scenario name when `raw` has none.
    overrides : sequence of str, optional
        ``key.path=value`` strings; the value is parsed as YAML.
    registries : mapping, optional
        Dotted key -> :class:`~harness.registry.Registry` (or collection of names) that
        checks method names; default :func:`default_registries`.

    Raises
    ------
    ConfigError
        One line: ``<source>: <dotted.key>: <problem>``.
    """
    applied: dict[str, str] = {}
    try:
        if raw is None:
            raw = {}
        if not isinstance(raw, Mapping):
            raise _Invalid("(top level)", f"expected a mapping of sections, got {_type_name(raw)}")
        raw = {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in raw.items()}
        if isinstance(raw.get("network"), str):
            raw["network"] = {"file": raw["network"]}
        applied = _apply_overrides(raw, overrides or ())
        sc = _build(Scenario, raw, "")
        if not sc.name:
            sc = dataclasses.replace(sc, name=name)
        _check_cross(sc)
        _check_methods(sc, default_registries() if registries is None else registries)
        sc = _resolve_files(sc, Path(base_dir) if base_dir is not None else None)
    except _Invalid as e:
        origin = applied.get(e.key.split("[")[0])
        suffix = f" (from override {origin!r})" if origin and "override" not in e.problem else ""
        raise ConfigError(f"{source}: {e.key}: {e.problem}{suffix}") from None
    return sc


def load_scenario(path: str | os.PathLike[str], overrides: Sequence[str] | None = None, *,
                  registries: Mapping[str, Registry | Collection[str]] | None = None) -> Scenario:
    """Read, check and resolve a scenario YAML file.

    Parameters
    ----------
    path : path-like
        The YAML file.
    overrides : sequence of str, optional
        ``key.path=value`` strings applied before checking (batch sweeps, ``--set``); the
        value is parsed with :func:`yaml_load`; an override naming no field is an error.
    registries : mapping, optional
        See :func:`parse_scenario`.

    Returns
    -------
    Scenario

    Raises
    ------
    ConfigError
        One line naming the file and the dotted key, e.g.
        ``scenarios/x.yaml: radar.fov_deg: must be in (0, 180], got 200.0``.
    """
    source = os.fspath(path)
    try:
        with open(path, "rb") as fh:
            # a scenario is a few kB: more is not one (/dev/zero was read until memory ran out)
            data = fh.read(MAX_SCENARIO_BYTES + 1)
        if len(data) > MAX_SCENARIO_BYTES:
            raise ConfigError(f"{source}: more than {MAX_SCENARIO_BYTES:,} bytes: not a scenario file")
        text = data.decode("utf-8")
    except OSError as e:
        raise ConfigError(f"{source}: cannot read scenario: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise ConfigError(f"{source}: not a YAML text file: byte 0x{e.object[e.start]:02x} at offset {e.start} "
                          f"is not UTF-8") from None
    try:
        raw = yaml_load(text)
    except RecursionError:
        raise ConfigError(f"{source}: YAML nested too deeply") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark is not None else ""
        problem = getattr(e, "problem", None) or _one_line(e)
        raise ConfigError(f"{source}: YAML syntax error: {where}{_one_line(Exception(problem))}") from None
    return parse_scenario(raw, source=source, base_dir=Path(path).resolve().parent,
                          name=Path(path).name.removesuffix(".yaml").removesuffix(".yml"),
                          overrides=overrides, registries=registries)


def schema_table() -> str:
    """All scenario fields as a Markdown table: key, default, unit, meaning."""
    rows = ["| key | default | unit | meaning |", "|---|---|---|---|"]
    name = next(f for f in dataclasses.fields(Scenario) if f.name == "name")
    rows.append(f"| `name` | `{json.dumps(name.default)}` |  | {name.metadata['doc']} |")
    for section, cls in _SECTIONS.items():
        for f in dataclasses.fields(cls):
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
            shown = json.dumps(list(default) if isinstance(default, tuple) else default)
            rows.append(f"| `{section}.{f.name}` | `{shown}` | {f.metadata.get('unit', '')} "
                        f"| {f.metadata.get('doc', '')} |")
    return "\n".join(rows)
