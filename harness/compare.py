"""``harness compare``: metrics of many runs against a swept scenario field, with 95 % intervals.

Reads run folders (``manifest.json`` and ``summary.csv``), given directly or found under
batch folders, groups them by the value of one or more scenario fields (``--by
demand.period_s``; default: every field whose value differs between the runs, the seed
excepted) and by scenario name, and gives per group and method the mean over the runs
(seeds) of each metric with a 95 % Student-t interval: ``mean +- t(0.975, n - 1) s / sqrt(n)``
(``s`` the sample standard deviation over the n runs; no interval for n = 1).

Metrics: those of :data:`METRICS` that the runs' ``summary.csv`` holds (RMSE, median, 95th
percentile, the gain over mono-static; GOSPA and the detection probability where the run
wrote them).
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from harness.errors import UserError

__all__ = ["METRICS", "find_runs", "run_table", "aggregate", "compare", "flatten"]

#: Summary columns compared, in plot order, with their axis labels.
METRICS = {
    "rmse_m": "RMSE [m]",
    "median_m": "median error [m]",
    "p95_m": "95th percentile error [m]",
    "gain_vs_mono": "gain over mono-static (RMSE ratio)",
    "gospa_mean_m": "mean GOSPA [m]",
    "gospa_rel_mean_m": "mean GOSPA in the ego's frame [m]",
    "pd": "detection probability",
    "false_per_frame": "false targets per frame",
}
_LOG_METRICS = {"rmse_m", "median_m", "p95_m", "gospa_mean_m", "gospa_rel_mean_m"}


def flatten(d: dict, prefix: str = "") -> dict:
    """Nested dict -> ``{"a.b": value}`` (lists kept as values)."""
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out


def find_runs(dirs: Sequence[str | os.PathLike]) -> list[Path]:
    """Complete run folders (a ``manifest.json`` beside a ``summary.csv``) in or under ``dirs``."""
    runs: list[Path] = []
    for d in dirs:
        d = Path(d)
        if not d.is_dir():
            raise UserError(f"DIR: no such folder: {d}")
        found = [m.parent for m in sorted(d.rglob("manifest.json")) if (m.parent / "summary.csv").is_file()]
        if not found:
            raise UserError(f"{d}: no complete run (manifest.json and summary.csv) in or under it")
        runs += found
    return list(dict.fromkeys(p.resolve() for p in runs))


def run_table(runs: Sequence[Path]) -> tuple[pd.DataFrame, dict[str, list]]:
    """One row per (run, method): the run's flattened scenario fields and its summary metrics.

    Returns
    -------
    table : pandas.DataFrame
        Columns ``run, scenario, seed, scenario_hash, method`` and the metrics present.
    fields : dict
        Each run's flattened scenario, by run folder (for the grouping fields).
    """
    rows, fields = [], {}
    for r in runs:
        try:
            m = json.loads((r / "manifest.json").read_text())
        except json.JSONDecodeError as exc:
            raise UserError(f"{r / 'manifest.json'}: not JSON ({exc.msg}, line {exc.lineno})") from None
        if not isinstance(m, dict) or not isinstance(m.get("scenario", {}), dict):
            raise UserError(f"{r / 'manifest.json'}: scenario: expected a JSON object holding a 'scenario' object")
        scen = m.get("scenario", {})
        flat = flatten(scen)
        fields[str(r)] = flat
        s = pd.read_csv(r / "summary.csv")
        if "method" not in s:
            raise UserError(f"{r / 'summary.csv'}: no method column")
        for rec in s.to_dict("records"):
            rows.append({"run": str(r), "scenario": scen.get("name") or r.name, "seed": m.get("seed", flat.get(
                "simulation.seed")), "scenario_hash": m.get("scenario_hash", ""), **rec})
    table = pd.DataFrame(rows)
    # the same run reached twice (two batch folders sharing runs): once
    if "scenario_hash" in table and table["scenario_hash"].astype(bool).all():
        table = table.drop_duplicates(["scenario_hash", "method"])
    return table, fields


def _group_keys(fields: dict[str, dict], by: Sequence[str] | None) -> list[str]:
    if by:
        for key in by:
            missing = [r for r, f in fields.items() if key not in f]
            if missing:
                known = sorted(next(iter(fields.values())))
                near = [k for k in known if key.split(".")[-1] in k][:4]
                raise UserError(f"--by {key}: not a scenario field of {missing[0]}"
                                + (f" (did you mean {', '.join(near)}?)" if near else ""))
        return list(by)
    keys = sorted({k for f in fields.values() for k in f})
    differ = []
    for k in keys:
        if k in ("simulation.seed", "name"):
            continue
        values = {json.dumps(f.get(k), sort_keys=True) for f in fields.values()}
        if len(values) > 1:
            differ.append(k)
    return differ


def _value(v):
    return json.dumps(v) if isinstance(v, (list, dict)) else v


def aggregate(table: pd.DataFrame, keys: Sequence[str], metrics: Sequence[str]) -> pd.DataFrame:
    """Mean and 95 % t-interval over runs per (scenario, keys, method) and metric (tidy).

    Returns
    -------
    pandas.DataFrame
        ``scenario, *keys, method, metric, n, mean, std, ci_low, ci_high``.
    """
    from scipy import stats

    cols = ["scenario", *keys, "method"]
    long = table.melt(id_vars=cols + ["run", "seed"], value_vars=list(metrics), var_name="metric",
                      value_name="value").dropna(subset=["value"])
    g = long.groupby(cols + ["metric"], sort=False, dropna=False)["value"]
    out = g.agg(n="count", mean="mean", std="std").reset_index()
    half = stats.t.ppf(0.975, np.maximum(out["n"] - 1, 1)) * out["std"] / np.sqrt(out["n"])
    half = np.where(out["n"] > 1, half, np.nan)
    out["ci_low"] = out["mean"] - half
    out["ci_high"] = out["mean"] + half
    order = {m: i for i, m in enumerate(metrics)}
    out["_m"] = out["metric"].map(order)
    canon = {m: i for i, m in enumerate(("mono", "bi", "coop"))}
    out["_k"] = out["method"].map(lambda m: canon.get(m, len(canon)))
    return (out.sort_values(["scenario", *keys, "_m", "_k", "method"], kind="stable").drop(columns=["_m", "_k"])
            .reset_index(drop=True))


def compare(dirs: Sequence[str | os.PathLike], *, by: Sequence[str] | None = None, out: str | os.PathLike,
            ) -> dict:
    """Write ``compare.csv`` (tidy, intervals), ``compare_runs.csv`` (per run) and ``compare.png``.

    Parameters
    ----------
    dirs : sequence of path-like
        Run folders or folders holding runs (a batch's ``--out``).
    by : sequence of str, optional
        Dotted scenario fields to group by; default those that differ between the runs.
    out : path-like
        Output folder.

    Returns
    -------
    dict
        ``runs`` (count), ``keys``, ``table`` (the aggregate), ``files``.
    """
    from harness.io.atomic import atomic_path

    runs = find_runs(dirs)
    table, fields = run_table(runs)
    keys = _group_keys(fields, by)
    for k in keys:
        table[k] = [_value(fields[r].get(k)) for r in table["run"]]
    metrics = [m for m in METRICS if m in table and pd.to_numeric(table[m], errors="coerce").notna().any()]
    if not metrics:
        raise UserError("the runs' summary.csv files hold none of " + ", ".join(METRICS))
    for m in metrics:
        table[m] = pd.to_numeric(table[m], errors="coerce")
    agg = aggregate(table, keys, metrics)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    files = []
    with atomic_path(out / "compare.csv") as tmp:
        agg.to_csv(tmp, index=False, float_format="%.9g")
    files.append(out / "compare.csv")
    per_run = table[["scenario", *keys, "seed", "method", *metrics, "run"]]
    with atomic_path(out / "compare_runs.csv") as tmp:
        per_run.to_csv(tmp, index=False, float_format="%.9g")
    files.append(out / "compare_runs.csv")
    with atomic_path(out / "compare.png") as tmp:
        plot_compare(tmp, agg, keys=keys, metrics=metrics, runs=len(runs))
    files.append(out / "compare.png")
    return {"runs": len(runs), "keys": keys, "table": agg, "files": files}


def _numeric(values) -> bool:
    try:
        np.asarray([float(v) for v in values])
    except (TypeError, ValueError):
        return False
    return True


def plot_compare(path: Path, agg: pd.DataFrame, *, keys: Sequence[str], metrics: Sequence[str], runs: int) -> None:
    """One panel per metric: mean against the swept value, 95 % interval as band and bars."""
    from harness.plots import _figure_text, _log_ticks, method_style

    key = keys[0] if keys else None
    other = list(keys[1:])
    agg = agg.copy()
    if key is None:
        agg["_x"] = "all runs"
        key = "_x"
    xs = list(dict.fromkeys(agg[key]))
    numeric = _numeric(xs)
    if not numeric:
        pos = {v: i for i, v in enumerate(xs)}
    series_cols = ["scenario", *other, "method"]
    methods = list(dict.fromkeys(agg["method"]))
    scenarios = list(dict.fromkeys(agg["scenario"]))
    ncol = min(3, len(metrics))
    nrow = int(np.ceil(len(metrics) / ncol))
    texts = [str(v) for v in agg[series_cols].astype(str).to_numpy().ravel()] + [str(v) for v in xs]
    with _figure_text(*texts) as (plt, clean):
        fig, axes = plt.subplots(nrow, ncol, figsize=(4.6 * ncol, 3.8 * nrow + 0.8), constrained_layout=True,
                                 squeeze=False)
        handles = {}
        for ax, metric in zip(axes.ravel(), metrics):
            sub = agg[agg["metric"] == metric]
            for si, (name, g) in enumerate(sub.groupby(series_cols, sort=False)):
                name = name if isinstance(name, tuple) else (name,)
                method = name[-1]
                if metric == "gain_vs_mono" and method == "mono":
                    continue  # 1 by definition
                st = method_style(method, methods)
                ls = ["-", "--", ":", "-."][scenarios.index(name[0]) % 4] if len(scenarios) > 1 else "-"
                x = g[key].astype(float).to_numpy() if numeric else g[key].map(pos).to_numpy(float)
                order = np.argsort(x)
                x, y = x[order], g["mean"].to_numpy(float)[order]
                lo, hi = g["ci_low"].to_numpy(float)[order], g["ci_high"].to_numpy(float)[order]
                label = clean(", ".join(str(v) for v in (name if len(scenarios) > 1 or other else name[-1:])))
                (line,) = ax.plot(x, y, ls=ls, lw=1.4, ms=5, label=label, **st)
                ok = np.isfinite(lo) & np.isfinite(hi)
                if ok.any():
                    ax.fill_between(x[ok], lo[ok], hi[ok], color=st["color"], alpha=0.15, lw=0)
                    ax.errorbar(x[ok], y[ok], yerr=[y[ok] - lo[ok], hi[ok] - y[ok]], fmt="none", ecolor=st["color"],
                                elinewidth=1.0, capsize=3)
                handles.setdefault(label, line)
            if metric in _LOG_METRICS and (sub["ci_low"].fillna(sub["mean"]) > 0).all() and (sub["mean"] > 0).all():
                ax.set_yscale("log")
                _log_ticks(ax.yaxis)
            if numeric:
                xv = np.asarray(xs, float)
                if (xv > 0).all() and xv.max() / xv.min() >= 8:
                    ax.set_xscale("log")
                    ax.set_xticks(sorted(xv))
                    ax.set_xticklabels([f"{v:g}" for v in sorted(xv)])
                    ax.minorticks_off()
            else:
                ax.set_xticks(range(len(xs)))
                ax.set_xticklabels([clean(str(v)) for v in xs], rotation=20)
            ax.set_xlabel(clean(key if key != "_x" else ""))
            ax.set_ylabel(METRICS[metric])
            ax.grid(True, alpha=0.3)
        for ax in axes.ravel()[len(metrics):]:
            ax.set_axis_off()
        n = agg.groupby(["scenario", *keys] if keys else ["scenario"])["n"].max() if len(agg) else pd.Series([0])
        seeds = f"{int(n.min())}" if n.min() == n.max() else f"{int(n.min())}-{int(n.max())}"
        fig.suptitle(clean(f"{runs} runs; mean over {seeds} seeds per point, 95 % t-interval (bars and band)"
                           + (f"; also grouped by {', '.join(other)}" if other else "")), fontsize=11)
        fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncols=min(len(handles), 6),
                   fontsize=8, frameon=False)
        fig.savefig(path, dpi=110)
        plt.close(fig)
