"""Checks made before any work starts: output locations, network and route files, options.

Every command runs these before it writes anything or starts SUMO, so bad input gives one
line naming the file or option (and the key), exit status 2, and nothing written. The
scenario's own fields are checked by :mod:`harness.config` (types, ranges, cross-field
constraints); this module checks what needs the file system:

- :func:`check_scenario_files`: the network parses as a SUMO network (plain or gzipped
  XML, root ``<net>``), and every route file parses and names only edges of the network;
- :func:`check_run_folder`, :func:`check_output_dir`, :func:`check_output_file`: an
  output location is not an existing file (or folder), its nearest existing parent is a
  writable folder, and a run folder about to be replaced holds only a run's files;
- :func:`number`: ``argparse`` types for finite numbers in a range.
"""

from __future__ import annotations

import argparse
import functools
import gzip
import math
import os
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

from harness.errors import ConfigError, UserError

__all__ = [
    "RUN_ENTRIES", "check_scenario_files", "network_edges", "route_edges", "check_run_folder",
    "check_output_dir", "check_output_file", "number",
]

#: What a run folder holds (``harness run``): its tables (any format), figures, manifest and
#: ``sumo/``. A folder holding anything else, and no manifest, is not replaced.
RUN_ENTRIES = frozenset({"manifest.json", "sumo", "show"})  # show/: harness show's pictures
_RUN_TABLES = frozenset({"targets", "frames", "summary", "timeseries", "vehicles"})


def _is_run_entry(name: str) -> bool:
    return name in RUN_ENTRIES or name.endswith(".png") or name.split(".", 1)[0] in _RUN_TABLES


class _FileProblem(Exception):
    """Internal: what is wrong with a file (one line, without the file name)."""


def _open_xml(path: Path):
    with open(path, "rb") as fh:
        gz = fh.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gz else open(path, "rb")


def _iterparse(path: Path):
    """``(event, element)`` of ``path`` (gzip or not); read errors become :class:`_FileProblem`."""
    try:
        with _open_xml(path) as fh:
            yield from ET.iterparse(fh, events=("start",))
    except ET.ParseError as exc:
        raise _FileProblem(f"not well-formed XML ({exc})") from None
    except (EOFError, gzip.BadGzipFile, zlib.error) as exc:
        raise _FileProblem(f"truncated or corrupt gzip file ({exc or type(exc).__name__})") from None
    except OSError as exc:
        raise _FileProblem(f"cannot read: {exc.strerror or exc}") from None


@functools.lru_cache(maxsize=32)
def _network_edges(path: str, _stamp: tuple[int, int]) -> tuple[frozenset[str], frozenset[str]]:
    """The edge ids, and the vehicle classes some lane of a non-internal edge allows."""
    from harness.config import SUMO_VEHICLE_CLASSES

    every = frozenset(SUMO_VEHICLE_CLASSES)
    edges: set[str] = set()
    classes: set[str] = set()
    root = None
    internal = False
    for _, el in _iterparse(Path(path)):
        if root is None:
            root = el.tag
            if root != "net":
                raise _FileProblem(f"not a SUMO network: the root element is <{root}>, not <net>")
        elif el.tag == "edge":
            internal = el.get("function") == "internal"
            if not internal:
                edges.add(el.get("id", ""))
        elif el.tag == "lane" and not internal and not classes >= every:
            allow, disallow = el.get("allow"), el.get("disallow")
            if allow is not None:
                classes.update(every if "all" in allow.split() else allow.split())
            elif disallow is not None:
                classes.update(() if "all" in disallow.split() else every - set(disallow.split()))
            else:
                classes.update(every)
        el.clear()
    if root is None:
        raise _FileProblem("empty file")
    if not edges:
        raise _FileProblem("the network has no edges")
    return frozenset(edges), frozenset(classes)


def _stamp(path: Path) -> tuple[int, int]:
    st = path.stat()
    return st.st_size, st.st_mtime_ns


def network_edges(path: str | os.PathLike) -> frozenset[str]:
    """The (non-internal) edge ids of a SUMO network file, checking that it is one.

    Parsed once per file version (size and modification time). Raises ``ValueError`` with
    a one-line reason.
    """
    return _network_contents(path)[0]


def network_vehicle_classes(path: str | os.PathLike) -> frozenset[str]:
    """The vehicle classes some lane of a SUMO network allows (parsed with :func:`network_edges`)."""
    return _network_contents(path)[1]


def _network_contents(path) -> tuple[frozenset[str], frozenset[str]]:
    path = Path(path)
    try:
        return _network_edges(str(path), _stamp(path))
    except _FileProblem as exc:
        raise ValueError(str(exc)) from None
    except OSError as exc:
        raise ValueError(f"cannot read: {exc.strerror or exc}") from None


_ROUTE_ROOTS = ("routes", "additional")


def route_edges(path: str | os.PathLike) -> dict[str, str]:
    """Edges a SUMO route file names: edge id -> where (``vehicle 'v7'``), first mention.

    Covers ``<route edges>``, and ``from``, ``to`` and ``via`` of ``<trip>``, ``<flow>``
    and ``<vehicle>``. Raises ``ValueError`` with a one-line reason if the file is not XML
    or not a route file.
    """
    named: dict[str, str] = {}
    root = None
    owner = ""
    try:
        for _, el in _iterparse(Path(path)):
            if root is None:
                root = el.tag
                if root not in _ROUTE_ROOTS:
                    raise _FileProblem(f"not a SUMO route file: the root element is <{root}>, not <routes>")
                continue
            if el.tag in ("vehicle", "trip", "flow"):
                owner = f"{el.tag} {el.get('id', '')!r}"
                for attr in ("from", "to"):
                    if el.get(attr):
                        named.setdefault(el.get(attr), owner)
                for e in (el.get("via") or "").split():
                    named.setdefault(e, owner)
            if el.tag == "route":
                where = owner if el.get("id") is None else f"route {el.get('id')!r}"
                for e in (el.get("edges") or "").split():
                    named.setdefault(e, where)
    except _FileProblem as exc:
        raise ValueError(str(exc)) from None
    if root is None:
        raise ValueError("empty file")
    return named


def check_scenario_files(scenario, *, source: str) -> None:
    """Check a loaded scenario's network and route files (see the module docstring).

    Raises
    ------
    ConfigError
        ``<source>: network.file: <path>: <problem>`` or ``demand.route_files[i]``.
    """
    from harness.sim.nets import resolve_reference

    try:
        net = resolve_reference(scenario.network.file)
    except FileNotFoundError as exc:
        raise ConfigError(f"{source}: network.file: {exc}") from None
    try:
        edges = network_edges(net)
    except ValueError as exc:
        raise ConfigError(f"{source}: network.file: {net}: {exc}") from None
    if scenario.demand.kind != "routes":
        # randomTrips.py only said "Trips couldn't be generated as requested" (a rail network)
        vclass, allowed = scenario.demand.vehicle_class, network_vehicle_classes(net)
        if vclass not in allowed:
            shown = ", ".join(sorted(allowed)[:8]) + (", ..." if len(allowed) > 8 else "") or "none"
            raise ConfigError(f"{source}: demand.vehicle_class: no lane of the network {Path(net).name} allows "
                              f"{vclass!r} (its lanes allow: {shown}); choose one of those, or another network")
        return
    for i, ref in enumerate(scenario.demand.route_files):
        key = f"demand.route_files[{i}]"
        try:
            path = resolve_reference(ref)
            named = route_edges(path)
        except FileNotFoundError as exc:
            raise ConfigError(f"{source}: {key}: {exc}") from None
        except ValueError as exc:
            raise ConfigError(f"{source}: {key}: {path}: {exc}") from None
        missing = [e for e in named if e not in edges]
        if missing:
            more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
            raise ConfigError(f"{source}: {key}: {path}: {named[missing[0]]} names edge {missing[0]!r}, which "
                              f"the network {Path(net).name} does not have{more}")


# --------------------------------------------------------------------------------------
# Output locations


def _writable(folder: Path) -> str | None:
    """None if a folder can be created in `folder` (tried, and removed at once), else why not.

    Tried rather than ``os.access``: that says yes to root on a read-only file system or
    under ``/proc``.
    """
    import tempfile

    try:
        os.rmdir(tempfile.mkdtemp(prefix=".harness-probe-", dir=folder))
    except OSError as exc:
        return exc.strerror or str(exc)
    return None


def _check_parent(path: Path, option: str) -> None:
    """The nearest existing ancestor of `path` is a folder this user may write into."""
    parent = path.absolute().parent
    while not parent.exists():
        if parent.is_symlink():
            raise UserError(f"{option} {path}: {parent} is a broken link")
        parent = parent.parent
    if not parent.is_dir():
        raise UserError(f"{option} {path}: {parent} is a file, not a folder")
    why = _writable(parent)
    if why is not None:
        raise UserError(f"{option} {path}: cannot write into {parent} ({why})")


def check_output_dir(path: str | os.PathLike, *, option: str = "--out") -> None:
    """An output folder: an existing folder or creatable; not a file.

    Raises
    ------
    UserError
        One line naming the option and the path.
    """
    path = Path(path)
    _check_name_lengths(path, option)
    if path.exists() or path.is_symlink():
        if not path.is_dir():
            raise UserError(f"{option} {path}: exists and is not a folder")
        why = _writable(path)
        if why is not None:
            raise UserError(f"{option} {path}: cannot write into it ({why})")
        return
    _check_parent(path, option)


#: Longest name of one path component most file systems take (bytes), less what the staging
#: sibling of a run folder adds to it (``.<name>.partial-<pid>``, io/folder.py).
_NAME_MAX = 255
_STAGING_EXTRA = len(".") + len(".partial-") + 10


def _check_name_lengths(path: Path, option: str) -> None:
    """Every component of `path` fits the file system's name limit, the last with room for the
    staging sibling's prefix and suffix (a 300-character name failed after SUMO had started)."""
    parts = path.parts
    for i, part in enumerate(parts):
        limit = _NAME_MAX - (_STAGING_EXTRA if i == len(parts) - 1 else 0)
        size = len(os.fsencode(part))
        if size > limit:
            raise UserError(f"{option} {path}: the name {part[:20]!r}... is {size} bytes, more than {limit} "
                            f"(the file system's limit, less room for the run's temporary sibling)")


def check_output_file(path: str | os.PathLike, *, option: str = "--out") -> None:
    """An output file: not a folder, and its folder exists or can be created and is writable.

    Raises
    ------
    UserError
        One line naming the option and the path.
    """
    path = Path(path)
    if path.is_dir():
        raise UserError(f"{option} {path}: is a folder, expected a file name")
    _check_parent(path, option)


def check_run_folder(path: str | os.PathLike, *, option: str = "--out") -> None:
    """A run folder ``harness run`` may write: new, empty, or a previous run's (it is replaced).

    The run is written into a temporary sibling and swapped in at the end, so the parent
    must be writable too.

    Raises
    ------
    UserError
        If `path` is a file, not writable, or a folder holding files that are not a run's.
    """
    path = Path(path)
    check_output_dir(path, option=option)
    _check_parent(path, option)
    if path.is_dir():
        entries = sorted(e.name for e in path.iterdir() if not e.name.startswith("."))
        foreign = [e for e in entries if not _is_run_entry(e)]
        if foreign and not (path / "manifest.json").is_file():
            shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
            raise UserError(f"{option} {path}: holds files that are not a run's ({shown}); a run replaces its "
                            f"folder, so name a new or empty folder")


# --------------------------------------------------------------------------------------
# Options


def number(kind: type = float, *, gt: float | None = None, ge: float | None = None, le: float | None = None):
    """An ``argparse`` type: a finite ``kind`` (int or float) within the bounds.

    ``type=number(float, gt=0)``; the error names the value and the bound (argparse adds
    the option's name).
    """

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected {'an integer' if kind is int else 'a number'}, got {text!r}") from None
        if kind is float and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
        for bound, ok, word in ((gt, lambda v, b: v > b, ">"), (ge, lambda v, b: v >= b, ">="),
                                (le, lambda v, b: v <= b, "<=")):
            if bound is not None and not ok(value, bound):
                shown = str(int(bound)) if float(bound).is_integer() else f"{bound:g}"
                raise argparse.ArgumentTypeError(f"must be {word} {shown}, got {text}")
        return value

    parse.__name__ = kind.__name__  # argparse's "invalid <name> value" fallback
    return parse
