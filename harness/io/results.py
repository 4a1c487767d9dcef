"""Run outputs: streamed per-target CSV with one fixed schema, summaries, manifest.

``targets.csv`` is written chunk by chunk while the simulation runs (memory does not grow
with the scenario's length) under a temporary name, and renamed only when the run is
complete. Summaries are computed from the file itself, so they describe exactly what was
written.
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd

from harness.io.atomic import atomic_path
from harness.metrics import SUMMARY_COLUMNS, median_ratio, relative_stats, summary_stats

__all__ = [
    "TARGET_COLUMNS", "FRAME_COLUMNS", "GOSPA_COLUMNS", "CsvStream", "summarize", "timeseries", "write_json",
]

#: One row per (frame, ego, target, method); world frame, metres, dB. ``err_m``: distance
#: estimate - truth on the map; ``err_rel_m``: the same in the ego's frame, the estimate as the
#: ego believes its frame (reported pose), the truth in its true frame.
TARGET_COLUMNS = (
    "time_s", "ego_id", "coop_id", "target_id", "method",
    "ego_x_m", "ego_y_m", "coop_x_m", "coop_y_m", "true_x_m", "true_y_m", "est_x_m", "est_y_m",
    "err_m", "err_rel_m", "range_m", "snr_mono_db", "snr_bi_db", "crb_mono_m", "crb_bi_m", "crb_coop_m",
    "crb_rel_mono_m", "crb_rel_bi_m", "crb_rel_coop_m", "num_coops", "outcome",
)
#: One row per (frame, ego, method): the GOSPA (alpha = 2, p = 2) of the method's estimates
#: against the targets it should see, and its parts (counts, the hits' summed squared error).
GOSPA_COLUMNS = ("time_s", "ego_id", "method", "num_true", "num_est", "hits", "missed", "false", "localisation_m2",
                 "gospa_m", "gospa_rel_m", "c_m")
#: The bound each method's ``err_m`` is compared with (``median_err_over_crb``): the absolute
#: (world-frame) location CRB with the pose uncertainty.
CRB_COLUMN = {"mono": "crb_mono_m", "bi": "crb_bi_m", "coop": "crb_coop_m"}
#: The bound each method's ``err_rel_m`` is compared with (``median_err_rel_over_crb``): the
#: relative (ego-frame) one.
CRB_REL_COLUMN = {"mono": "crb_rel_mono_m", "bi": "crb_rel_bi_m", "coop": "crb_rel_coop_m"}
#: One row per (frame, ego): what the frame held, including frames with nothing to localize.
#: ``num_occluded``: targets whose ego leg is blocked (hidden from the mono-static system);
#: ``num_occluded_bi``: targets with either leg blocked (hidden from the bi-static system).
FRAME_COLUMNS = ("time_s", "ego_id", "coop_id", "coop_ids", "status", "num_targets", "num_mono", "num_bi",
                 "num_occluded", "num_occluded_bi")


class CsvStream:
    """Append-only CSV with a fixed header, renamed into place on :meth:`close`.

    Use as a context manager; on an exception the partial file is removed.

    Parameters
    ----------
    path : Path
        Final file name.
    columns : sequence of str
        The header; every :meth:`write` must give exactly these columns.
    """

    SLICE_ROWS = 2048

    def __init__(self, path: str | os.PathLike, columns):
        self.path = Path(path)
        self.columns = tuple(columns)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = self.path.with_name(f".{self.path.name}.partial")
        self._fh = open(self.tmp, "w", newline="")
        self._writer = csv.writer(self._fh)
        self._writer.writerow(self.columns)
        self.rows = 0

    def write(self, chunk: dict) -> None:
        """Write a chunk: a mapping of column -> 1-D array (or scalar), all of one length."""
        if set(chunk) != set(self.columns):
            missing = set(self.columns) - set(chunk)
            extra = set(chunk) - set(self.columns)
            raise ValueError(f"{self.path.name}: chunk columns differ: missing {sorted(missing)}, extra {sorted(extra)}")
        n = max((np.size(v) for v in chunk.values() if np.ndim(v) > 0), default=1)
        full = []
        for c in self.columns:
            v = np.asarray(chunk[c])
            v = np.broadcast_to(v, (n,)) if v.ndim == 0 else v
            if v.shape != (n,):
                raise ValueError(f"{self.path.name}: column {c} has shape {v.shape}, expected ({n},)")
            full.append(v)
        # A slice at a time: formatting and writing are long calls into C, and a signal is
        # only acted on between them (a whole chunk took seconds on a loaded machine).
        for lo in range(0, n, self.SLICE_ROWS):
            cols = []
            for v in full:
                v = v[lo:lo + self.SLICE_ROWS]
                if v.dtype.kind == "f":
                    # fixed formatting (byte-identical files for equal runs); 9 digits keep positions
                    # to a micrometre on a kilometre-sized network
                    v = np.char.mod("%.9g", v)
                    v = np.where(v == "nan", "", v)
                cols.append(v.astype(str))
            self._writer.writerows(zip(*cols))
        self.rows += n

    def close(self) -> None:
        self._fh.close()
        os.replace(self.tmp, self.path)

    def abort(self) -> None:
        self._fh.close()
        try:
            os.unlink(self.tmp)
        except FileNotFoundError:
            pass

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close()
        else:
            self.abort()
        return False


def summarize(targets_csv: str | os.PathLike, methods=None) -> pd.DataFrame:
    """Per-method error statistics of a ``targets.csv`` (and of the ``gospa.csv`` beside it, if any).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`harness.metrics.SUMMARY_COLUMNS` (``..._rel_m``: of ``err_rel_m``);
        ``frames`` counts distinct (time, ego) pairs with at least one estimate of that
        method; ``gain_vs_mono`` is RMSE(mono) / RMSE(method) over the targets both
        localized (same time, ego and target), so > 1 means better than mono-static alone;
        ``gain_vs_bi`` the same against the (first cooperator's) bi-static system.
    """
    cols = pd.read_csv(targets_csv, nrows=0).columns
    crb_cols = [c for c in (*CRB_COLUMN.values(), *CRB_REL_COLUMN.values()) if c in cols]
    rel_cols = ["err_rel_m"] if "err_rel_m" in cols else []
    t = pd.read_csv(targets_csv, usecols=["time_s", "ego_id", "target_id", "method", "err_m", *rel_cols, *crb_cols],
                    dtype={"ego_id": str, "target_id": str})
    key = ["time_s", "ego_id", "target_id"]
    refs = {ref: t[t["method"] == ref][key + ["err_m"]] for ref in ("mono", "bi")}
    rows = []
    for method in methods or list(dict.fromkeys(t["method"])):
        g = t[t["method"] == method]
        frames = len(g[["time_s", "ego_id"]].drop_duplicates()) if len(g) else 0
        gains = {}
        for ref, other in refs.items():
            both = g[key + ["err_m"]].merge(other, on=key, suffixes=("", "_ref")).dropna()
            gains[f"gain_vs_{ref}"] = (np.sqrt(np.mean(both["err_m_ref"] ** 2)) / np.sqrt(np.mean(both["err_m"] ** 2))
                                       if len(both) and np.any(both["err_m"] > 0) else np.nan)
        crb, crb_rel = (g[col[method]].to_numpy() if col.get(method) in crb_cols else np.full(len(g), np.nan)
                        for col in (CRB_COLUMN, CRB_REL_COLUMN))
        err_rel = g["err_rel_m" if rel_cols else "err_m"].to_numpy()
        rows.append({"method": method, "frames": frames, "targets": int(g["err_m"].notna().sum()),
                     **summary_stats(g["err_m"].to_numpy()), **gains,
                     "median_err_over_crb": median_ratio(g["err_m"].to_numpy(), crb),
                     **relative_stats(err_rel), "median_err_rel_over_crb": median_ratio(err_rel, crb_rel)})
    table = pd.DataFrame(rows, columns=SUMMARY_COLUMNS)
    gospa_csv = Path(targets_csv).with_name("gospa.csv")
    if gospa_csv.is_file():  # a run's folder: Pd, false estimates and GOSPA per method too
        from harness.metrics import SetAccumulator

        acc = SetAccumulator(table["method"].tolist())
        g = pd.read_csv(gospa_csv, dtype={"ego_id": str})
        acc.add({k: g[k].to_numpy() for k in g.columns} if len(g) else {k: np.empty(0) for k in g.columns})
        table = acc.join_summary(table)
    return table


def timeseries(targets_csv: str | os.PathLike, *, bin_s: float) -> pd.DataFrame:
    """Error statistics per time bin and method.

    Returns
    -------
    pandas.DataFrame
        ``bin_start_s, method, rmse_m, median_m, p90_m, targets`` (and ``pd,
        false_per_frame, gospa_mean_m`` from the ``gospa.csv`` beside it, if any).
    """
    if not bin_s > 0:
        raise ValueError(f"bin_s must be positive, got {bin_s}")
    t = pd.read_csv(targets_csv, usecols=["time_s", "method", "err_m"])
    t = t[t["err_m"].notna()]
    t["bin_start_s"] = np.floor(t["time_s"] / bin_s) * bin_s
    g = t.groupby(["bin_start_s", "method"], sort=True)["err_m"]
    out = pd.DataFrame({
        "rmse_m": g.apply(lambda e: float(np.sqrt(np.mean(e**2)))),
        "median_m": g.median(),
        "p90_m": g.quantile(0.9),
        "targets": g.size(),
    })
    out = out.reset_index()
    gospa_csv = Path(targets_csv).with_name("gospa.csv")
    if gospa_csv.is_file():  # a run's folder: with Pd, false estimates and GOSPA per bin
        from harness.metrics import SetAccumulator

        g = pd.read_csv(gospa_csv, dtype={"ego_id": str})
        acc = SetAccumulator(sorted(set(g["method"]) | set(out["method"])))
        acc.add({k: g[k].to_numpy() for k in g.columns})
        out = acc.join_timeseries(out, bin_s=bin_s)
    return out


def write_json(path: str | os.PathLike, data) -> None:
    """Atomically write indented JSON (sorted keys: stable bytes for equal content)."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=str) + "\n")
