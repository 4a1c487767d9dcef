"""Pure error statistics: estimates matched to truth, MSE, RMSE, percentiles."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["match_to_truth", "summary_stats", "relative_stats", "gospa", "Gospa", "DEFAULT_GOSPA_C_M", "SetAccumulator",
           "SET_COLUMNS"]

_EXHAUSTIVE_MAX_K = 6


def match_to_truth(est_xy, true_xy) -> tuple[np.ndarray, np.ndarray]:
    """Match estimates to true targets by minimum total squared error, per frame.

    Parameters
    ----------
    est_xy : array_like, shape (F, Ke, 2)
        Estimated locations, metres; rows with NaN are ignored.
    true_xy : array_like, shape (F, Kt, 2)
        True locations, metres.

    Returns
    -------
    index : ndarray of int, shape (F, Kt)
        Estimate matched to each true target, -1 if none (Ke < Kt).
    sq_err : ndarray, shape (F, Kt)
        Squared location error in m^2 (NaN where unmatched).
    """
    est = np.asarray(est_xy, dtype=float)
    true = np.asarray(true_xy, dtype=float)
    if est.ndim != 3 or true.ndim != 3 or est.shape[0] != true.shape[0] or est.shape[-1] != 2 or true.shape[-1] != 2:
        raise ValueError(f"est_xy (F, Ke, 2) and true_xy (F, Kt, 2) expected, got {est.shape}, {true.shape}")
    F, ke, kt = est.shape[0], est.shape[1], true.shape[1]
    d2 = np.sum((true[:, :, None, :] - est[:, None, :, :]) ** 2, axis=-1)  # (F, Kt, Ke)
    d2 = np.where(np.isnan(d2), 1e300, d2)
    index = np.full((F, kt), -1)
    if ke and kt:
        if ke == kt and kt <= _EXHAUSTIVE_MAX_K:
            perms = np.array(list(itertools.permutations(range(ke))))
            total = d2[:, np.arange(kt)[None, :], perms].sum(-1)
            index = perms[np.argmin(total, axis=1)]
        else:
            for f in range(F):  # one small assignment per frame, solved in C
                r, c = linear_sum_assignment(d2[f])
                index[f, r] = c
    safe = np.where(index >= 0, index, 0)
    sq = np.take_along_axis(d2, safe[..., None], axis=2)[..., 0]
    sq = np.where((index >= 0) & (sq < 1e299), sq, np.nan)
    return index, sq


#: Default GOSPA cutoff c (``metrics.gospa_c_m``), metres: a few times the localizers' typical
#: error in the shipped scenarios, well below the spacing of vehicles in a lane.
DEFAULT_GOSPA_C_M = 2.0


@dataclass(frozen=True)
class Gospa:
    """GOSPA of F frames and its parts (alpha = 2).

    Attributes
    ----------
    gospa_m : ndarray, shape (F,)
        ``(localisation + c^p / 2 (missed + false))^(1 / p)``, metres.
    localisation : ndarray, shape (F,)
        Sum of ``d^p`` over the hits (m^p: m^2 for p = 2).
    hits, missed, false : ndarray of int, shape (F,)
        Assigned pairs closer than c; true targets and estimates left without one.
    index : ndarray of int, shape (F, Kt)
        The estimate each true target is assigned to (a hit), -1 for a miss.
    dist_m : ndarray, shape (F, Kt)
        Distance of each hit, NaN for a miss.
    ignored : ndarray of bool, shape (F, Ke)
        Estimates left without a true target but within c of a "don't care" object
        (``ignore_xy``): neither hits nor false.
    false_est : ndarray of bool, shape (F, Ke)
        The estimates counted in ``false``.
    """

    gospa_m: np.ndarray
    localisation: np.ndarray
    hits: np.ndarray
    missed: np.ndarray
    false: np.ndarray
    index: np.ndarray
    dist_m: np.ndarray
    ignored: np.ndarray
    false_est: np.ndarray


def gospa(est_xy, true_xy, *, c: float = DEFAULT_GOSPA_C_M, p: float = 2.0, ignore_xy=None) -> Gospa:
    """Generalized OSPA (Rahmathullah, Garcia-Fernandez, Svensson, FUSION 2017), alpha = 2, per frame.

    ``d = (min over assignments gamma of sum_{(i, j) in gamma} d_ij^p + c^p / 2 (|X| + |Y| -
    2 |gamma|))^(1 / p)``: an optimal assignment of ``min(d_ij, c)^p`` (Hungarian), whose
    pairs at distance >= c count as a miss plus a false estimate (the same cost).

    Parameters
    ----------
    est_xy : array_like, shape (F, Ke, 2)
        Estimates, metres; rows with NaN are absent (padding of frames with fewer).
    true_xy : array_like, shape (F, Kt, 2)
        True targets, metres; rows with NaN are absent.
    c : float
        Cutoff, metres (> 0).
    p : float
        Order (>= 1).
    ignore_xy : array_like, shape (F, Ki, 2), optional
        "Don't care" objects, metres (NaN rows absent), as in the KITTI and MOT benchmarks'
        ignore regions: an estimate the assignment leaves without a true target and closer
        than c to one of them is neither a hit nor false (``Gospa.ignored``); they are never
        missed. The assignment is the one without them: dropping estimates it left unassigned
        keeps it optimal.

    Returns
    -------
    Gospa
    """
    est = np.asarray(est_xy, dtype=float)
    true = np.asarray(true_xy, dtype=float)
    if est.ndim != 3 or true.ndim != 3 or est.shape[0] != true.shape[0] or est.shape[-1] != 2 or true.shape[-1] != 2:
        raise ValueError(f"est_xy (F, Ke, 2) and true_xy (F, Kt, 2) expected, got {est.shape}, {true.shape}")
    if not (np.isfinite(c) and c > 0):
        raise ValueError(f"c must be positive, got {c}")
    if not (np.isfinite(p) and p >= 1):
        raise ValueError(f"p must be >= 1, got {p}")
    F, kt = true.shape[:2]
    ke = est.shape[1]
    if ke == 0:  # no estimates in any frame: one empty (NaN) slot keeps the shapes
        est = np.full((F, 1, 2), np.nan)
    ok_e = np.all(np.isfinite(est), axis=-1)
    ok_t = np.all(np.isfinite(true), axis=-1)
    d = np.sqrt(np.sum((true[:, :, None, :] - est[:, None, :, :]) ** 2, axis=-1))  # (F, Kt, Ke)
    cost = np.where(ok_t[:, :, None] & ok_e[:, None, :], np.minimum(d, c) ** p, c**p)
    index = np.full((F, kt), -1)
    for f in np.flatnonzero(ok_t.any(1) & ok_e.any(1)):  # one small assignment per frame, in C
        r, col = linear_sum_assignment(cost[f])
        index[f, r] = col
    safe = np.maximum(index, 0)
    dist = np.take_along_axis(d, safe[..., None], axis=2)[..., 0]
    hit = (index >= 0) & ok_t & np.take_along_axis(ok_e, safe, axis=1) & (dist < c)
    index = np.where(hit, index, -1)
    dist = np.where(hit, dist, np.nan)
    hits = hit.sum(1)
    missed = ok_t.sum(1) - hits
    used = np.zeros(est.shape[:2], dtype=bool)
    ff, kk = np.nonzero(hit)
    used[ff, index[ff, kk]] = True
    ignored = np.zeros(est.shape[:2], dtype=bool)
    if ignore_xy is not None:
        ign = np.asarray(ignore_xy, dtype=float)
        if ign.ndim != 3 or ign.shape[0] != F or ign.shape[-1] != 2:
            raise ValueError(f"ignore_xy must have shape ({F}, Ki, 2), got {ign.shape}")
        if ign.shape[1]:
            d_ign = np.sqrt(np.sum((est[:, :, None, :] - ign[:, None, :, :]) ** 2, axis=-1))  # (F, Ke, Ki)
            with np.errstate(invalid="ignore"):
                near = np.any(d_ign < c, axis=2)  # NaN objects compare False
            ignored = ok_e & ~used & near
    false_est = ok_e & ~used & ~ignored
    false = false_est.sum(1)
    loc = np.where(hit, dist, 0.0) ** p
    loc = loc.sum(1)
    return Gospa(gospa_m=(loc + c**p / 2 * (missed + false)) ** (1 / p), localisation=loc, hits=hits,
                 missed=missed, false=false, index=index, dist_m=dist, ignored=ignored[:, :ke],
                 false_est=false_est[:, :ke])


def summary_stats(err_m) -> dict[str, float]:
    """RMSE, median, 90th and 95th percentile of location errors (metres), NaN ignored."""
    e = np.asarray(err_m, dtype=float)
    e = e[np.isfinite(e)]
    if e.size == 0:
        return {"rmse_m": np.nan, "median_m": np.nan, "p90_m": np.nan, "p95_m": np.nan}
    return {
        "rmse_m": float(np.sqrt(np.mean(e**2))),
        "median_m": float(np.median(e)),
        "p90_m": float(np.percentile(e, 90)),
        "p95_m": float(np.percentile(e, 95)),
    }


#: Columns of ``summary.csv``.
SUMMARY_COLUMNS = ["method", "frames", "targets", "rmse_m", "median_m", "p90_m", "p95_m", "gain_vs_mono",
                   "gain_vs_bi", "median_err_over_crb", "rmse_rel_m", "median_rel_m", "p95_rel_m",
                   "median_err_rel_over_crb"]


#: The single systems each method is compared with on the same targets (``gain_vs_<ref>``):
#: the methods' own RMSEs average over different targets (coop's over every target either
#: system sees, bi's over those with both legs clear), the gains over the targets both localized.
_GAIN_REFS = ("mono", "bi")


def median_ratio(err_m, crb_m) -> float:
    """Median of ``err / crb`` over the rows where both are finite (NaN if none)."""
    err, crb = np.asarray(err_m, float), np.asarray(crb_m, float)
    ok = np.isfinite(err) & np.isfinite(crb) & (crb > 0)
    return float(np.median(err[ok] / crb[ok])) if ok.any() else np.nan


def relative_stats(err_rel_m) -> dict[str, float]:
    """``rmse_rel_m, median_rel_m, p95_rel_m`` of relative errors (metres), NaN ignored."""
    s = summary_stats(err_rel_m)
    return {"rmse_rel_m": s["rmse_m"], "median_rel_m": s["median_m"], "p95_rel_m": s["p95_m"]}


class ErrorAccumulator:
    """Per-method error statistics of a run, gathered chunk by chunk as rows are written.

    Keeps three numbers per row (time, method, error), not the rows themselves, so a long
    run's summary needs neither the CSV read back nor its strings in memory. The results
    equal :func:`harness.io.results.summarize` / :func:`~harness.io.results.timeseries` of
    the written file (up to the file's 9 printed digits).

    Parameters
    ----------
    methods : sequence of str
        Method names, in table order; ``"mono"`` is the reference of ``gain_vs_mono``.
    """

    def __init__(self, methods):
        self.methods = tuple(methods)
        self._time: list[np.ndarray] = []
        self._method: list[np.ndarray] = []
        self._err: list[np.ndarray] = []
        self._ratio: list[np.ndarray] = []  # err / crb per row (NaN without a bound)
        self._err_rel: list[np.ndarray] = []
        self._ratio_rel: list[np.ndarray] = []  # err_rel / crb_rel per row
        self._frames = np.zeros(len(self.methods), dtype=np.int64)
        # the paired references of gain_vs_mono, gain_vs_bi: sum err_ref^2, sum err^2 over the targets both localized
        self._refs = [self.methods.index(name) if name in self.methods else None for name in _GAIN_REFS]
        self._pair_ss = np.zeros((len(self.methods), len(_GAIN_REFS), 2))

    def add(self, *, time_s, method, err_m, frame, slot, crb_m=None, err_rel_m=None, crb_rel_m=None) -> None:
        """Add one chunk of rows covering whole frames.

        Parameters
        ----------
        time_s, err_m : (R,) float
        method : (R,) int
            Index into ``methods``.
        frame, slot : (R,) int
            Frame and target slot of each row, unique per method within the chunk; frames
            do not continue into the next chunk.
        crb_m : (R,) float, optional
            The location CRB of each row's method (``median_err_over_crb``).
        err_rel_m : (R,) float, optional
            Relative errors (in the ego's frame, ``targets.csv`` ``err_rel_m``); default
            equal to ``err_m`` (no pose errors).
        crb_rel_m : (R,) float, optional
            The relative (ego-frame) location CRB of each row's method
            (``median_err_rel_over_crb``); default ``crb_m``.
        """
        method = np.asarray(method)
        err = np.asarray(err_m, dtype=float)
        self._time.append(np.asarray(time_s, dtype=float))
        self._method.append(method.astype(np.int8))
        self._err.append(err)
        crb = np.full(err.shape, np.nan) if crb_m is None else np.asarray(crb_m, dtype=float)
        err_rel = err if err_rel_m is None else np.asarray(err_rel_m, dtype=float)
        crb_rel = crb if crb_rel_m is None else np.asarray(crb_rel_m, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            self._ratio.append(np.where(crb > 0, err / crb, np.nan))
            self._ratio_rel.append(np.where(crb_rel > 0, err_rel / crb_rel, np.nan))
        self._err_rel.append(err_rel)
        key = np.asarray(frame, dtype=np.int64) * (int(np.max(slot, initial=0)) + 1) + np.asarray(slot)
        for m in range(len(self.methods)):
            sel = method == m
            self._frames[m] += np.unique(np.asarray(frame)[sel]).size
            for j, ref in enumerate(self._refs):
                if ref is None:
                    continue
                r = method == ref
                _, i_ref, i_m = np.intersect1d(key[r], key[sel], return_indices=True)
                e_ref, e_m = err[r][i_ref], err[sel][i_m]
                ok = np.isfinite(e_ref) & np.isfinite(e_m)
                self._pair_ss[m, j] += (np.sum(e_ref[ok] ** 2), np.sum(e_m[ok] ** 2))

    def _columns(self):
        cat = lambda xs, dt: np.concatenate(xs) if xs else np.empty(0, dt)  # noqa: E731
        return cat(self._time, float), cat(self._method, np.int8), cat(self._err, float)

    def errors(self) -> dict[str, np.ndarray]:
        """All errors per method (NaN where a target had no estimate), metres."""
        _, method, err = self._columns()
        return {name: err[method == m] for m, name in enumerate(self.methods)}

    def summary(self):
        """Columns :data:`SUMMARY_COLUMNS`: ``method, frames, targets, rmse_m, median_m, p90_m,
        p95_m, gain_vs_mono, gain_vs_bi, median_err_over_crb`` of the absolute error, then ``rmse_rel_m, median_rel_m,
        p95_rel_m, median_err_rel_over_crb`` of the relative one."""
        import pandas as pd

        rows = []
        _, method, _ = self._columns()
        ratio = np.concatenate(self._ratio) if self._ratio else np.empty(0)
        rel = np.concatenate(self._err_rel) if self._err_rel else np.empty(0)
        ratio_rel = np.concatenate(self._ratio_rel) if self._ratio_rel else np.empty(0)
        for m, (name, err) in enumerate(self.errors().items()):
            # (a reference the run lacks leaves its sums at 0: NaN)
            gains = {f"gain_vs_{ref}": np.sqrt(ss_ref / ss) if ss > 0 else np.nan
                     for ref, (ss_ref, ss) in zip(_GAIN_REFS, self._pair_ss[m])}
            rows.append({"method": name, "frames": int(self._frames[m]), "targets": int(np.isfinite(err).sum()),
                         **summary_stats(err), **gains,
                         "median_err_over_crb": median_ratio(ratio[method == m], np.ones(int(np.sum(method == m)))),
                         **relative_stats(rel[method == m]),
                         "median_err_rel_over_crb": median_ratio(ratio_rel[method == m],
                                                                 np.ones(int(np.sum(method == m))))})
        return pd.DataFrame(rows, columns=SUMMARY_COLUMNS)

    def timeseries(self, *, bin_s: float):
        """``bin_start_s, method, rmse_m, median_m, p90_m, targets`` per time bin and method.

        Rows sorted by bin, then method name (as :func:`harness.io.results.timeseries`);
        quantiles interpolate linearly between order statistics, as pandas does. Computed
        with sorted numpy arrays: a pandas groupby over an hour's three million rows held
        their method names as Python strings and took 430 MB more.
        """
        import pandas as pd

        if not bin_s > 0:
            raise ValueError(f"bin_s must be positive, got {bin_s}")
        time_s, method, err = self._columns()
        ok = np.isfinite(err)
        names = np.asarray(self.methods)
        rank = np.argsort(np.argsort(names))  # each method's place in name order
        bins, b = np.unique(np.floor(time_s[ok] / bin_s), return_inverse=True)
        key = b * len(names) + rank[method[ok]]
        order = np.lexsort((err[ok], key))
        key, e = key[order], err[ok][order]
        keys, start, count = np.unique(key, return_index=True, return_counts=True)

        def quantile(p: float) -> np.ndarray:
            pos = (count - 1) * p
            lo = np.floor(pos).astype(np.int64)
            hi = np.minimum(lo + 1, count - 1)
            return e[start + lo] + (e[start + hi] - e[start + lo]) * (pos - lo)

        rmse = np.sqrt(np.add.reduceat(e**2, start) / count) if e.size else np.empty(0)
        return pd.DataFrame({
            "bin_start_s": bins[keys // len(names)] * bin_s,
            "method": np.sort(names)[keys % len(names)],
            "rmse_m": rmse, "median_m": quantile(0.5), "p90_m": quantile(0.9), "targets": count,
        })


#: The set statistics :class:`SetAccumulator` adds to ``summary.csv`` and ``timeseries.csv``.
SET_COLUMNS = ("pd", "false_per_frame", "gospa_mean_m", "gospa_rel_mean_m")


class SetAccumulator:
    """Per-method detection and set statistics of a run, from the rows of ``gospa.csv``.

    Keeps per row (frame and method) the time, method and five numbers; the results are
    ``pd`` (hits / true targets), ``false_per_frame``, ``gospa_mean_m`` and ``gospa_rel_mean_m``
    (the GOSPA in the ego's frame, NaN with known counts) per method, over the run
    (:meth:`join_summary`) and per time bin (:meth:`join_timeseries`).
    """

    def __init__(self, methods):
        self.methods = tuple(methods)
        self._cols: list[tuple[np.ndarray, ...]] = []

    def add(self, rows: dict) -> None:
        """Add ``gospa.csv`` columns (``time_s, method, num_true, hits, false, gospa_m``...)."""
        method = np.array([self.methods.index(m) for m in rows["method"]], dtype=np.int8) if len(rows["method"]) \
            else np.empty(0, np.int8)
        g = np.asarray(rows["gospa_m"], float)
        g_rel = rows.get("gospa_rel_m")  # absent from the gospa.csv of runs before it existed
        self._cols.append((np.asarray(rows["time_s"], float), method, np.asarray(rows["num_true"], float),
                           np.asarray(rows["hits"], float), np.asarray(rows["false"], float), g,
                           np.full(g.shape, np.nan) if g_rel is None else np.asarray(g_rel, float)))

    def _table(self, key: np.ndarray | None):
        import pandas as pd

        cols = ["key", "method", *SET_COLUMNS]
        if not self._cols:
            return pd.DataFrame(columns=cols)
        t, m, nt, hits, false, g, g_rel = (np.concatenate(x) for x in zip(*self._cols))
        df = pd.DataFrame({"key": np.zeros(t.size) if key is None else np.floor(t / key) * key,
                           "method": np.asarray(self.methods)[m], "nt": nt, "hits": hits, "false": false, "g": g,
                           "g_rel": g_rel})
        agg = df.groupby(["key", "method"], sort=True).agg(nt=("nt", "sum"), hits=("hits", "sum"),
                                                           false=("false", "sum"), frames=("g", "size"),
                                                           g=("g", "mean"), g_rel=("g_rel", "mean")).reset_index()
        agg["pd"] = np.where(agg["nt"] > 0, agg["hits"] / agg["nt"].where(agg["nt"] > 0, 1), np.nan)
        agg["false_per_frame"] = agg["false"] / agg["frames"]
        return agg.rename(columns={"g": "gospa_mean_m", "g_rel": "gospa_rel_mean_m"})[cols]

    def join_summary(self, summary):
        """``summary`` (:meth:`ErrorAccumulator.summary`) with :data:`SET_COLUMNS`."""
        t = self._table(None).drop(columns="key")
        return summary.merge(t, on="method", how="left")

    def join_timeseries(self, series, *, bin_s: float):
        """``series`` (:meth:`ErrorAccumulator.timeseries`) with the same per bin and method."""
        t = self._table(float(bin_s)).rename(columns={"key": "bin_start_s"})
        out = series.merge(t, on=["bin_start_s", "method"], how="outer")
        return out.sort_values(["bin_start_s", "method"], kind="stable").reset_index(drop=True)
