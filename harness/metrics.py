"""Pure error statistics: estimates matched to truth, MSE, RMSE, percentiles."""

from __future__ import annotations

import itertools

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["match_to_truth", "summary_stats"]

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
