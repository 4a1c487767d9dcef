"""The run's figures, drawn from its written tables (``harness run``, ``harness replot``).

Reading the tables back (in chunks, a few compact columns) rather than keeping rows in
memory during the run lets every figure use what the run wrote, including columns other
stages add when present: the location CRB per target (``crb_mono_m``, ``crb_bi_m``,
``crb_coop_m``) becomes the reference curve, and rows without an error (misses, false
alarms) are left out of the error statistics.

Figures (in the run folder):

- ``error_over_time.png``: RMSE, median error and target count per time bin, at the bin centre;
- ``error_ccdf.png``: the complementary CDF of the error, log-log (the tail carries the RMSE);
- ``error_vs_range.png``: the same statistics per range bin of the mono-static range;
- ``error_vs_targets.png``: per number of targets in the frame.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from harness import interrupts
from harness.io.atomic import atomic_path
from harness.io.tables import iter_table, read_table, table_columns

__all__ = ["RunErrors", "load_errors", "binned", "describe_config", "write_run_figures", "RUN_FIGURES"]

RUN_FIGURES = ("error_over_time.png", "error_ccdf.png", "error_vs_range.png", "error_vs_targets.png")
_CRB_COLUMN = {"mono": "crb_mono_m", "bi": "crb_bi_m", "coop": "crb_coop_m"}


@dataclass(frozen=True)
class RunErrors:
    """Compact per-row columns of a run's ``targets`` table (rows with a finite error only).

    Attributes
    ----------
    methods : tuple of str
        Method names; ``method`` indexes them.
    time_s : (R,) float64
    method : (R,) int8
    err_m, range_m, crb_m : (R,) float32
        Error, mono-static range and the location CRB of the row's own method (NaN if the
        table has no CRB column), metres.
    num_targets : (R,) int32
        Targets in the row's frame (``frames`` table), -1 where unknown.
    """

    methods: tuple[str, ...]
    time_s: np.ndarray
    method: np.ndarray
    err_m: np.ndarray
    range_m: np.ndarray
    crb_m: np.ndarray
    num_targets: np.ndarray

    def frame(self) -> pd.DataFrame:
        return pd.DataFrame({"time_s": self.time_s, "method": self.method, "err_m": self.err_m,
                             "range_m": self.range_m, "crb_m": self.crb_m, "num_targets": self.num_targets})


def load_errors(run_dir: str | os.PathLike, *, chunk_rows: int = 500_000) -> RunErrors:
    """Read the columns the figures need from ``targets`` and ``frames`` (CSV or Parquet).

    Memory is about 30 bytes per row with an error, whatever the table's width.
    """
    have = set(table_columns(run_dir, "targets"))
    crb_cols = [c for c in _CRB_COLUMN.values() if c in have]
    frames = read_table(run_dir, "frames", ["time_s", "ego_id", "num_targets"])
    frames = frames.drop_duplicates(["time_s", "ego_id"])
    methods: list[str] = []
    parts = []
    for chunk in iter_table(run_dir, "targets", ["time_s", "ego_id", "method", "err_m", "range_m", *crb_cols],
                            chunk_rows=chunk_rows):
        chunk = chunk[np.isfinite(chunk["err_m"].to_numpy(float))]
        if not len(chunk):
            continue
        for m in dict.fromkeys(chunk["method"]):
            if m not in methods:
                methods.append(m)
        code = chunk["method"].map({m: i for i, m in enumerate(methods)}).to_numpy(np.int8)
        crb = np.full(len(chunk), np.nan, dtype=np.float32)
        for m, col in _CRB_COLUMN.items():
            if col in chunk and m in methods:
                sel = code == methods.index(m)
                crb[sel] = chunk[col].to_numpy(np.float32)[sel]
        k = chunk[["time_s", "ego_id"]].merge(frames, on=["time_s", "ego_id"], how="left")["num_targets"]
        parts.append((chunk["time_s"].to_numpy(np.float64), code, chunk["err_m"].to_numpy(np.float32),
                      chunk["range_m"].to_numpy(np.float32), crb, k.fillna(-1).to_numpy(np.int32)))
    if parts:
        cols = [np.concatenate(c) for c in zip(*parts)]
    else:
        cols = [np.empty(0, dt) for dt in (np.float64, np.int8, np.float32, np.float32, np.float32, np.int32)]
    return RunErrors(tuple(methods), *cols)


def binned(errors: RunErrors, key: np.ndarray, *, name: str) -> pd.DataFrame:
    """RMSE, median, 90th percentile, count and median CRB per (bin, method).

    Parameters
    ----------
    errors : RunErrors
    key : (R,) float ndarray
        Each row's bin value (e.g. the bin centre); NaN rows are dropped.
    name : str
        Column name of the bin value in the result.

    Returns
    -------
    pandas.DataFrame
        ``name, method, rmse_m, median_m, p90_m, targets, crb_median_m``.
    """
    key = np.asarray(key, dtype=float)
    if key.shape != errors.err_m.shape:
        raise ValueError(f"key must have shape {errors.err_m.shape}, got {key.shape}")
    ok = np.isfinite(key)
    df = pd.DataFrame({name: key[ok], "method": errors.method[ok], "err": errors.err_m[ok].astype(float),
                       "sq": errors.err_m[ok].astype(float) ** 2, "crb": errors.crb_m[ok].astype(float)})
    g = df.groupby([name, "method"], sort=True)
    out = pd.DataFrame({
        "rmse_m": np.sqrt(g["sq"].mean()), "median_m": g["err"].median(), "p90_m": g["err"].quantile(0.9),
        "targets": g["err"].size(), "crb_median_m": g["crb"].median(),
    }).reset_index()
    out["method"] = np.asarray(errors.methods, dtype=object)[out["method"].to_numpy(int)] if len(out) else []
    return out


def describe_config(scenario: dict) -> str:
    """One line naming what a figure's numbers depend on: estimator, cooperative method,
    detection, SNRs and RCS, cooperators, occlusion, seed.

    Reads the resolved scenario (``manifest.json``'s ``scenario``); sections or fields
    this version does not know are left out rather than guessed.
    """
    loc = scenario.get("localizer", {})
    parts = []
    est = loc.get("estimator")
    if est:
        grid = loc.get("grid")
        parts.append(f"{est}" + (f" {grid[0]}x{grid[1]}" if grid else ""))
    coop = loc.get("cooperative")
    pair = " / ".join(str(loc[k]) for k in ("association", "fusion") if loc.get(k))
    if coop and coop != "two_step":
        parts.append(f"coop {coop}")
    elif pair:
        parts.append(("coop two-step: " if coop else "") + pair)
    det = scenario.get("detection")
    if not isinstance(det, dict):
        det = {k: loc[k] for k in ("detection", "pfa", "max_targets") if k in loc}
        if det.get("detection") in (None, "known"):
            det = {}
    if det:
        kind = det.get("method", det.get("kind", det.get("detector", det.get("detection", "detection"))))
        extra = [f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in det.items()
                 if k not in ("method", "kind", "detector", "detection") and isinstance(v, (int, float, str))
                 and not isinstance(v, bool)]
        parts.append(f"detection {kind}" + (f" ({', '.join(extra[:2])})" if extra else ""))
    else:
        parts.append("known target count")
    lb = scenario.get("link_budget", {})
    if "snr_mono_db" in lb:
        rcs = f", RCS {lb['rcs_model']}" if lb.get("rcs_model") else ""
        parts.append(f"SNR mono {lb['snr_mono_db']:g} dB, bi {lb.get('snr_bi_db', float('nan')):g} dB{rcs}")
    pr = scenario.get("pairing", {})
    if pr:
        n = next((pr[k] for k in ("num_coops", "max_coops", "cooperators") if k in pr), 1)
        parts.append(f"{n} cooperator{'s' if n != 1 else ''} ({pr.get('policy', '?')}, "
                     f"<= {pr.get('comm_range_m', float('nan')):g} m)")
    scene = scenario.get("scene", {})
    if isinstance(scene, dict) and "occlusion" in scene:
        parts.append("occlusion" if scene["occlusion"] else "no occlusion")
    seed = scenario.get("simulation", {}).get("seed")
    if seed is not None:
        parts.append(f"seed {seed}")
    return " · ".join(parts)


def _range_bins(range_m: np.ndarray, *, width_m: float) -> np.ndarray:
    return (np.floor(range_m / width_m) + 0.5) * width_m


def write_run_figures(run_dir: str | os.PathLike, *, scenario: dict | None = None, time_bin_s: float = 10.0,
                      title: str | None = None) -> list[Path]:
    """Draw :data:`RUN_FIGURES` into ``run_dir`` from its tables.

    Parameters
    ----------
    run_dir : path-like
        A run folder (``targets`` and ``frames`` tables).
    scenario : dict, optional
        The resolved scenario; default ``manifest.json``'s.
    time_bin_s : float
        Width of the time bins, seconds.
    title : str, optional
        Default ``"<scenario name>: seed <N>"``.

    Returns
    -------
    list of Path
        The files written.
    """
    from harness import plots

    if not time_bin_s > 0:
        raise ValueError(f"time_bin_s must be positive, got {time_bin_s}")
    run_dir = Path(run_dir)
    if scenario is None:
        scenario = json.loads((run_dir / "manifest.json").read_text())["scenario"]
    if title is None:
        title = f"{scenario.get('name') or run_dir.name}: seed {scenario.get('simulation', {}).get('seed', '?')}"
    subtitle = describe_config(scenario)
    e = load_errors(run_dir)
    written = []

    def save(name, draw):
        # matplotlib can swallow a signal's exception (its handler ran inside a C callback):
        # the run then stops before the next figure, not after the last (seconds under load)
        interrupts.check()
        with atomic_path(run_dir / name) as tmp:
            draw(tmp)
        written.append(run_dir / name)

    centre = (np.floor(e.time_s / time_bin_s) + 0.5) * time_bin_s
    series = binned(e, centre, name="bin_centre_s")
    save("error_over_time.png", lambda p: plots.binned_errors(
        p, series, x="bin_centre_s", xlabel=f"simulation time [s] (bin centres, {time_bin_s:g} s bins)",
        title=title, subtitle=subtitle))
    crb = {m: float(np.nanmedian(e.crb_m[e.method == i])) if np.isfinite(e.crb_m[e.method == i]).any() else np.nan
           for i, m in enumerate(e.methods)}
    canon = sorted(range(len(e.methods)), key=lambda i: (("mono", "bi", "coop") + e.methods).index(e.methods[i]))
    save("error_ccdf.png", lambda p: plots.error_ccdf(
        p, {e.methods[i]: e.err_m[e.method == i] for i in canon}, title=title, subtitle=subtitle,
        crb_median_m=crb))
    max_range = float(scenario.get("radar", {}).get("max_range_m", np.nanmax(e.range_m, initial=50.0)))
    width = max(max_range / 20.0, 0.5)
    by_range = binned(e, _range_bins(e.range_m.astype(float), width_m=width), name="range_m")
    save("error_vs_range.png", lambda p: plots.binned_errors(
        p, by_range, x="range_m", xlabel=f"mono-static range [m] (bin centres, {width:g} m bins)",
        title=title, subtitle=subtitle))
    k = np.where(e.num_targets >= 0, e.num_targets, np.nan).astype(float)
    by_k = binned(e, k, name="num_targets")
    save("error_vs_targets.png", lambda p: plots.binned_errors(
        p, by_k, x="num_targets", xlabel="targets in the frame", title=title, subtitle=subtitle, discrete=True))
    return written
