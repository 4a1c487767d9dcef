"""Figures. matplotlib is imported inside each function (Agg backend), never at import time."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["paper_fig2", "paper_fig3"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


_STYLE = {
    "mono": dict(color="tab:blue", marker="o"),
    "bi": dict(color="tab:orange", marker="s"),
    "coop-exhaustive": dict(color="tab:green", marker="^"),
    "coop-greedy": dict(color="tab:red", marker="v", linestyle="--"),
    "mono-nomp": dict(color="tab:purple", marker="o"),
    "coop-nomp": dict(color="tab:brown", marker="^"),
    "crb-mono": dict(color="tab:purple", linestyle=":", marker=""),
    "crb-joint": dict(color="black", linestyle=":", marker=""),
}


def paper_fig2(path: Path, images: dict[str, np.ndarray], extent, truth, estimates: dict[str, np.ndarray], title: str):
    """Three location images (mono, bi, cooperative) side by side, true targets marked.

    Parameters
    ----------
    path : Path
        Output PNG.
    images : dict of name -> ndarray (H, W)
        Normalised images in [0, 1].
    extent : (x0, x1, y0, y1)
        Image extent in metres.
    truth : ndarray, shape (K, 2)
    estimates : dict of name -> ndarray (K, 2)
        Point estimates drawn on the matching panel.
    """
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(images), figsize=(5 * len(images), 4.6), constrained_layout=True)
    for ax, (name, img) in zip(np.atleast_1d(axes), images.items()):
        im = ax.imshow(img, origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=1, aspect="equal")
        ax.plot(truth[:, 0], truth[:, 1], "o", mfc="none", mec="red", ms=12, mew=1.5, label="true target")
        if name in estimates:
            e = estimates[name]
            ax.plot(e[:, 0], e[:, 1], "x", color="white", ms=8, mew=1.5, label="estimate")
        ax.plot([0, 30], [0, 0], "s", color="orange", ms=7, label="vehicles 1, 2")
        ax.set_title(name)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    fig.colorbar(im, ax=axes, shrink=0.8, label="matched-filter output / peak")
    np.atleast_1d(axes)[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def paper_fig3(path: Path, table: pd.DataFrame, title: str, caption: str):
    """MSE versus SNR_r, one panel per target, one curve per method (log scale)."""
    plt = _pyplot()
    targets = sorted(table["target"].unique())
    fig, axes = plt.subplots(2, (len(targets) + 1) // 2, figsize=(11, 8), sharex=True, constrained_layout=True)
    for ax, t in zip(axes.ravel(), targets):
        sub = table[table["target"] == t]
        for name, g in sub.groupby("method", sort=False):
            ax.semilogy(g["snr_r_db"], g["mse_m2"], label=name, **_STYLE.get(name, {}))
        ax.set_title(f"({'abcdefgh'[t - 1]}) target {t}")
        ax.set_xlabel("SNR_r [dB]")
        ax.set_ylabel("MSE [m$^2$]")
        ax.grid(True, which="both", alpha=0.3)
    axes.ravel()[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.text(0.5, -0.01, caption, ha="center", va="top", fontsize=8, wrap=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


_METHOD_COLORS = {"mono": "tab:blue", "bi": "tab:orange", "coop": "tab:green"}


def error_over_time(path: Path, series: pd.DataFrame, title: str):
    """RMSE and median error per time bin, one line per method.

    ``series`` comes from :func:`harness.io.results.timeseries`. The RMSE is driven by the
    few gross errors (unresolved targets), the median by the typical target: both are shown.
    """
    from matplotlib.ticker import LogFormatter

    plt = _pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, constrained_layout=True)
    for ax, col, label in ((axes[0], "rmse_m", "RMSE"), (axes[1], "median_m", "median error")):
        for method in [m for m in _METHOD_COLORS if m in set(series["method"])]:
            g = series[series["method"] == method]
            ax.plot(g["bin_start_s"], g[col], label=method, color=_METHOD_COLORS[method], marker=".")
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(LogFormatter(labelOnlyBase=False))
        ax.set_ylabel(f"{label} per time bin [m]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend()
    axes[1].set_xlabel("simulation time [s]")
    axes[0].set_title(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


_CDF_POINTS = 4000


def error_cdf(path: Path, errors: dict[str, np.ndarray], title: str):
    """Empirical CDF of the location error per method (log x axis)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    for method, e in errors.items():
        e = np.sort(e[np.isfinite(e)])
        if e.size:
            # A few thousand order statistics draw the same curve at this size as all of an
            # hour's million errors, for a fraction of matplotlib's memory.
            i = np.unique(np.linspace(0, e.size - 1, min(e.size, _CDF_POINTS)).round().astype(np.int64))
            ax.plot(np.maximum(e[i], 1e-6), (i + 1) / e.size, label=f"{method} (n={e.size})",
                    color=_METHOD_COLORS.get(method))
    ax.set_xscale("log")
    ax.set_xlabel("location error [m]")
    ax.set_ylabel("fraction of targets")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)
