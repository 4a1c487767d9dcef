"""SUMO networks: where a scenario's network reference points, and the repo's generated nets.

A network (or route file) reference in a scenario is one of

- ``sumo:<path>``: a file shipped with the ``eclipse-sumo`` package, resolved under
  ``<SUMO_HOME>/tools/``. The city networks live under ``game/``:
  ``sumo:game/fkk_in/ingolstadt.net.xml.gz`` (Ingolstadt), ``sumo:game/bs3d/bs.net.xml``
  (Braunschweig), ``sumo:game/A10KW/osm.net.xml`` (A10 motorway, with its route files
  ``sumo:game/A10KW/osm.*.rou.xml``).
- a relative path, looked up first next to the scenario file, then under the repository
  root (so ``sumo_nets/grid.net.xml`` works from ``scenarios/``);
- an absolute path.

The synthetic networks in ``sumo_nets/`` are regenerated with
``python -m harness.sim.nets`` (calls ``netgenerate``); see :data:`GENERATED_NETS`.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

__all__ = [
    "SUMO_PREFIX",
    "REPO_ROOT",
    "GENERATED_NETS",
    "sumo_home",
    "sumo_binary",
    "sumo_tool",
    "resolve_reference",
    "normalize_reference",
    "generate_nets",
    "main",
]

SUMO_PREFIX = "sumo:"
REPO_ROOT = Path(__file__).resolve().parents[2]

#: netgenerate arguments of the repo's synthetic networks (file name -> arguments).
#: The grid has 150 m fringe edges (``attach-length``) so random trips can start and end
#: at the border (randomTrips' fringe factor); all junctions are traffic lights.
GENERATED_NETS: dict[str, tuple[str, ...]] = {
    "grid.net.xml": (
        "--grid", "--grid.number", "5", "--grid.length", "150",
        "--grid.attach-length", "150",
        "--default.lanenumber", "2", "--default.speed", "13.89",
        "--default-junction-type", "traffic_light", "--no-turnarounds", "true",
    ),
    "spider.net.xml": (
        "--spider", "--spider.arm-number", "6", "--spider.circle-number", "4",
        "--spider.space-radius", "100", "--spider.omit-center", "true",
        "--default.lanenumber", "2", "--default.speed", "13.89",
        "--default-junction-type", "traffic_light", "--no-turnarounds", "true",
    ),
}


def sumo_home() -> Path:
    """``SUMO_HOME`` of the installed ``eclipse-sumo`` package (or the environment)."""
    try:
        import sumo  # the eclipse-sumo wheel

        return Path(sumo.SUMO_HOME)
    except ImportError:
        env = os.environ.get("SUMO_HOME")
        if env:
            return Path(env)
        raise RuntimeError("SUMO not found: install eclipse-sumo or set SUMO_HOME") from None


def sumo_binary(name: str) -> str:
    """Path of a SUMO executable (``sumo``, ``netgenerate``, ...).

    ``<SUMO_HOME>/bin`` first, so the binaries match the libsumo version, then ``PATH``.
    """
    candidate = sumo_home() / "bin" / name
    if candidate.is_file() and os.access(candidate, os.X_OK):
        return str(candidate)
    found = shutil.which(name)
    if found is None:
        raise RuntimeError(f"SUMO executable {name!r} not found in {candidate.parent} or PATH")
    return found


def sumo_tool(relpath: str) -> Path:
    """Path of a script under ``<SUMO_HOME>/tools`` (e.g. ``randomTrips.py``)."""
    path = sumo_home() / "tools" / relpath
    if not path.is_file():
        raise RuntimeError(f"SUMO tool not found: {path}")
    return path


def resolve_reference(ref: str, *, base_dir: str | os.PathLike[str] | None = None) -> Path:
    """Absolute path of a network or route file reference (see the module docstring).

    Parameters
    ----------
    ref : str
        ``sumo:<path>``, a relative path or an absolute path.
    base_dir : path-like, optional
        Directory of the scenario file; relative references are tried there first, then
        under the repository root.

    Raises
    ------
    FileNotFoundError
        If the file does not exist; the message lists the places tried.
    """
    if not isinstance(ref, str) or not ref:
        raise FileNotFoundError(f"empty file reference {ref!r}")
    if ref.startswith(SUMO_PREFIX):
        candidates = [sumo_home() / "tools" / ref[len(SUMO_PREFIX):]]
    elif Path(ref).is_absolute():
        candidates = [Path(ref)]
    else:
        candidates = ([Path(base_dir) / ref] if base_dir is not None else []) + [REPO_ROOT / ref]
    for path in candidates:
        if path.is_file():
            return path.resolve()
    raise FileNotFoundError(
        f"file not found: {ref!r} (tried {', '.join(str(p) for p in candidates)})"
    )


def normalize_reference(ref: str, *, base_dir: str | os.PathLike[str] | None = None) -> str:
    """A machine-independent spelling of `ref`: kept if ``sumo:``, repo-relative if the
    file is inside the repository, else absolute. Raises FileNotFoundError like
    :func:`resolve_reference`."""
    path = resolve_reference(ref, base_dir=base_dir)
    if ref.startswith(SUMO_PREFIX):
        return ref
    try:
        return path.relative_to(REPO_ROOT).as_posix()
    except ValueError:
        return str(path)


def generate_nets(out_dir: str | os.PathLike[str], *, names: Sequence[str] | None = None) -> list[Path]:
    """Regenerate the synthetic networks of :data:`GENERATED_NETS` with ``netgenerate``.

    Parameters
    ----------
    out_dir : path-like
        Destination folder (created if missing).
    names : sequence of str, optional
        Subset of :data:`GENERATED_NETS` keys; default all.

    Returns
    -------
    list of Path
        The written ``.net.xml`` files.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = list(GENERATED_NETS) if names is None else list(names)
    unknown = [n for n in names if n not in GENERATED_NETS]
    if unknown:
        raise ValueError(f"unknown networks {unknown}; known: {sorted(GENERATED_NETS)}")
    netgenerate = sumo_binary("netgenerate")
    written = []
    for name in names:
        target = out / name
        # Corner fringe nodes get a traffic-light type but control no links: netgenerate
        # warns and builds none, which is what we want, hence --no-warnings.
        cmd = [netgenerate, *GENERATED_NETS[name], "--no-warnings", "true",
               "--output-file", name]
        # Relative output name: the file's header then records no machine-specific path.
        subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=out)
        written.append(target)
    return written


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m harness.sim.nets [--out DIR] [NAME ...]``: regenerate ``sumo_nets/``."""
    parser = argparse.ArgumentParser(prog="python -m harness.sim.nets", description=main.__doc__)
    parser.add_argument("names", nargs="*", help=f"subset of {sorted(GENERATED_NETS)}")
    parser.add_argument("--out", default=str(REPO_ROOT / "sumo_nets"), help="output folder")
    args = parser.parse_args(argv)
    for path in generate_nets(args.out, names=args.names or None):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
