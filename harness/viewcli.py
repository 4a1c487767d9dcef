"""Command-line parts of the viewing commands: ``harness replot | show | compare``.

Kept apart from :mod:`harness.cli` (which registers them with one call) so that each
command's options and checks live next to each other.
"""

from __future__ import annotations

import argparse
import contextlib
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from harness.errors import UserError

__all__ = ["add_view_commands"]


#: Columns each viewing command reads, by table (every run writes them all): checked from the
#: tables' headers before anything is drawn, so a damaged table is one line, not a traceback.
_NEEDS = {
    "replot": {"targets": ("time_s", "ego_id", "method", "err_m", "range_m"),
               "frames": ("time_s", "ego_id", "num_targets")},
    "show": {"targets": ("time_s", "ego_id", "method", "err_m", "true_x_m", "true_y_m", "est_x_m", "est_y_m"),
             "frames": ("time_s", "ego_id")},
}


def _run_dir(path: str, *, option: str = "RUN_DIR", command: str | None = None) -> Path:
    """A complete run folder (its manifest is written last), else a one-line UserError.

    ``command`` (``replot``, ``show``): also check that the run's tables have the columns it reads.
    """
    from harness.io.tables import table_columns, table_path

    p = Path(path)
    if not p.is_dir():
        raise UserError(f"{option}: no such folder: {p}")
    if not (p / "manifest.json").is_file():
        raise UserError(f"{p}: manifest.json missing (not a run folder, or the run did not finish)")
    try:
        manifest = json.loads((p / "manifest.json").read_text())
    except json.JSONDecodeError as exc:
        raise UserError(f"{p / 'manifest.json'}: not JSON ({exc.msg}, line {exc.lineno})") from None
    except UnicodeDecodeError:
        raise UserError(f"{p / 'manifest.json'}: not UTF-8 text") from None
    if not isinstance(manifest, dict) or not isinstance(manifest.get("scenario"), dict):
        raise UserError(f"{p / 'manifest.json'}: scenario: expected a JSON object holding a 'scenario' object, got "
                        f"{type(manifest.get('scenario') if isinstance(manifest, dict) else manifest).__name__}")
    if not any((p / f"targets{ext}").is_file() for ext in (".csv", ".parquet")):
        raise UserError(f"{p}: neither targets.csv nor targets.parquet")
    for name, cols in _NEEDS.get(command, {}).items():
        try:
            have = set(table_columns(p, name))
        except FileNotFoundError:
            raise UserError(f"{p}: neither {name}.csv nor {name}.parquet") from None
        except (ValueError, OSError) as exc:  # pandas / pyarrow parser errors, bad bytes: a damaged file
            raise UserError(f"{table_path(p, name)}: not a readable table ({type(exc).__name__})") from None
        missing = [c for c in cols if c not in have]
        if missing:
            raise UserError(f"{table_path(p, name)}: {missing[0]}: column missing (harness {command} reads "
                            f"{', '.join(cols)})")
    return p


@contextlib.contextmanager
def _readable(run_dir) -> Iterator[None]:
    """A run folder's files that have the right columns but damaged contents (text in a number
    column, a truncated ``vehicles.npz``) stop a viewer with one line, not a traceback."""
    import zipfile

    try:
        yield
    except (ValueError, TypeError, zipfile.BadZipFile, EOFError) as exc:
        raise UserError(f"{run_dir}: a file of the run is damaged ({type(exc).__name__}: {exc})") from None


def _cmd_replot(args: argparse.Namespace) -> int:
    from harness.figures import write_run_figures

    run_dir = _run_dir(args.run_dir, command="replot")
    manifest = json.loads((run_dir / "manifest.json").read_text())
    bin_s = args.time_bin if args.time_bin is not None else float(manifest.get("time_bin_s", 10.0))
    if not bin_s > 0:
        raise UserError(f"--time-bin must be positive, got {bin_s:g}")
    with _readable(run_dir):
        written = write_run_figures(run_dir, scenario=manifest["scenario"], time_bin_s=bin_s)
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in str(name))


def _cmd_show(args: argparse.Namespace) -> int:
    import shutil

    from harness.show import animate, animation_writer, load_run, pick_frame, show_frame

    _run_dir(args.run_dir, command="show")
    for option, values in (("--time", [args.time]), ("--animate", args.animate or []), ("--fps", [args.fps])):
        if any(v is not None and not np.isfinite(v) for v in values):
            raise UserError(f"{option}: must be finite, got {' '.join(f'{v:g}' for v in values)}")
    if args.animate is not None and args.time is not None:
        raise UserError("--animate START END and --time exclude each other")
    if not args.fps > 0:
        raise UserError(f"--fps must be positive, got {args.fps:g}")
    if args.animate is not None:
        start, end = args.animate
        if not end > start:
            raise UserError(f"--animate: END must be after START, got {start:g} {end:g}")
        out = Path(args.out) if args.out else None
        if out is not None:
            animation_writer(out)  # checked before anything is read
    with _readable(args.run_dir):
        run = load_run(args.run_dir)
    if args.animate is not None:
        ego = args.ego
        if ego is None:
            # the ego of the worst frame within the interval
            t = run.targets[(run.targets["time_s"] >= start) & (run.targets["time_s"] <= end)]
            _, ego = pick_frame(run, None, None) if not len(t) else pick_frame(
                run, float(t.loc[t["err_m"].fillna(-1).idxmax(), "time_s"]), None)
        elif not (run.frames["ego_id"] == ego).any():
            raise UserError(f"--ego: {ego!r} is never an ego in this run")
        if out is None:
            ext = "mp4" if shutil.which("ffmpeg") else "gif"
            out = Path(args.run_dir) / "show" / f"ego{_safe(ego)}_{start:g}-{end:g}s.{ext}"
        n = animate(run, ego, start, end, out, fps=args.fps)
        print(f"wrote {out} ({n} frames of ego {ego}, {args.fps:g} frames/s)")
        return 0
    time_s, ego = pick_frame(run, args.time, args.ego)
    out = Path(args.out) if args.out else Path(args.run_dir) / "show" / f"t{time_s:g}s_ego{_safe(ego)}.png"
    if out.suffix.lower() != ".png":
        raise UserError(f"--out {out}: a frame is written as .png, got {out.suffix or 'no suffix'}")
    info = show_frame(run, time_s, ego, out)
    w = info["worst"]
    what = f"; worst target {w[0]} ({w[1]}, {w[2]:.3g} m)" if w else ""
    print(f"wrote {out} (t = {time_s:g} s, ego {ego}{what})")
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    from harness.compare import compare

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out}: exists and is not a folder")
    res = compare(args.dirs, by=args.by, out=out)
    agg = res["table"]
    keys = res["keys"]
    print(f"{res['runs']} runs, grouped by {', '.join(keys) if keys else 'nothing (no field differs)'}: "
          "mean and 95% t-interval over seeds")
    wide = agg.assign(value=[f"{m:.4g} [{lo:.4g}, {hi:.4g}]" if np.isfinite(lo) else f"{m:.4g}"
                             for m, lo, hi in zip(agg["mean"], agg["ci_low"], agg["ci_high"])])
    cols = ["scenario", *keys, "method", "n"]
    print(wide.pivot_table(index=cols, columns="metric", values="value", aggfunc="first", sort=False)
          [[m for m in dict.fromkeys(agg["metric"])]].to_string())
    print("wrote " + ", ".join(str(p) for p in res["files"]))
    return 0


def add_view_commands(sub) -> None:
    """Register ``replot`` (and the other viewing commands) on the ``harness`` subparsers."""
    p = sub.add_parser("replot", help="redraw a run's figures from its tables (error over time, CCDF, "
                                      "against range and targets per frame)")
    p.add_argument("run_dir", metavar="RUN_DIR")
    p.add_argument("--time-bin", type=float, default=None,
                   help="time bin width in s (default: the run's, from its manifest)")
    p.set_defaults(func=_cmd_replot)

    p = sub.add_parser("show", help="draw one frame of a run over its SUMO network (default: the worst "
                                    "frame), or animate an ego over time")
    p.add_argument("run_dir", metavar="RUN_DIR")
    p.add_argument("--time", type=float, default=None, metavar="T", help="frame time in s (default: the worst frame)")
    p.add_argument("--ego", default=None, metavar="ID", help="ego vehicle id (default: the worst of that time)")
    p.add_argument("--out", default=None, metavar="FILE",
                   help="output .png (a frame) or .gif/.mp4 (--animate); default RUN_DIR/show/...")
    p.add_argument("--animate", nargs=2, type=float, default=None, metavar=("START", "END"),
                   help="animate the ego's frames from START to END s (MP4 with ffmpeg, else GIF)")
    p.add_argument("--fps", type=float, default=4.0, help="animation frames per second (default 4)")
    p.set_defaults(func=_cmd_show)

    p = sub.add_parser("compare", help="metrics of runs or batches against a swept scenario field, 95%% "
                                       "intervals over seeds (tidy CSV and plots)")
    p.add_argument("dirs", nargs="+", metavar="DIR", help="run folders, or folders holding runs (a batch's --out)")
    p.add_argument("--by", action="append", default=None, metavar="KEY",
                   help="scenario field to group by, e.g. demand.period_s (repeatable; default: the fields "
                        "that differ between the runs)")
    p.add_argument("--out", default="results/compare", help="output folder (default results/compare)")
    p.set_defaults(func=_cmd_compare)
