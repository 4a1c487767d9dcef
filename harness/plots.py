"""Figures. matplotlib is imported inside each function (Agg backend), never at import time."""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["paper_fig2", "paper_fig3", "binned_errors", "error_ccdf", "ccdf_points", "text_support", "length_scale",
           "method_style"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


_STYLE = {
    # filled and open markers of distinct shapes, so curves that coincide stay visible
    "mono": dict(color="tab:blue", marker="o", ms=5),
    "bi": dict(color="tab:orange", marker="s", ms=5),
    "coop-exhaustive": dict(color="tab:green", marker="^", ms=7),
    "coop-greedy": dict(color="tab:red", marker="v", ms=9, mfc="none", mew=1.4, linestyle="--"),
    "mono-nomp": dict(color="tab:purple", marker="D", ms=5),
    "coop-nomp": dict(color="tab:brown", marker="P", ms=7),
    "coop-direct": dict(color="tab:olive", marker="X", ms=7),
}
_BOUND_STYLE = {
    "crb-mono": dict(color="tab:purple", linestyle=(0, (5, 2)), lw=2.2),
    "crb-joint": dict(color="black", linestyle=(0, (5, 2)), lw=2.2),
}
_SPARE = [dict(color=c, marker=m, ms=6) for c, m in (("tab:cyan", "*"), ("tab:pink", "h"), ("gold", "d"),
                                                      ("tab:gray", "<"), ("navy", ">"))]


def _paper_style(name: str, names) -> dict:
    if name in _STYLE:
        return dict(_STYLE[name])
    if name.startswith("crb"):
        return dict(_BOUND_STYLE.get(name, dict(color="0.35", linestyle=(0, (1, 1.5)), lw=2.2)))
    extra = [n for n in names if n not in _STYLE and not n.startswith("crb")]
    return dict(_SPARE[extra.index(name) % len(_SPARE)])


def paper_fig2(path: Path, images: dict[str, np.ndarray], extent, truth, estimates: dict[str, np.ndarray], title: str,
               *, subtitle: str = "", floor_db: float = -40.0):
    """Three location images (mono, bi, cooperative) side by side in dB, true targets marked.

    Parameters
    ----------
    path : Path
        Output PNG.
    images : dict of name -> ndarray (H, W)
        Normalised amplitude images in [0, 1] (peak 1), drawn as ``20 log10`` in dB re
        the panel's peak, floored at ``floor_db`` (the side lobes show on a dB scale).
    extent : (x0, x1, y0, y1)
        Image extent in metres.
    truth : ndarray, shape (K, 2)
    estimates : dict of name -> ndarray (K, 2)
        Point estimates drawn on the matching panel.
    """
    with _figure_text(title, subtitle) as (plt, clean):
        fig, axes = plt.subplots(1, len(images), figsize=(5 * len(images), 4.9), constrained_layout=True)
        for ax, (name, img) in zip(np.atleast_1d(axes), images.items()):
            db = 20 * np.log10(np.maximum(np.asarray(img, float), 10 ** (floor_db / 20)))
            im = ax.imshow(db, origin="lower", extent=extent, cmap="viridis", vmin=floor_db, vmax=0, aspect="equal")
            ax.plot(truth[:, 0], truth[:, 1], "o", mfc="none", mec="red", ms=12, mew=1.5, label="true target")
            if name in estimates:
                e = estimates[name]
                ax.plot(e[:, 0], e[:, 1], "x", color="white", ms=8, mew=1.5, label="estimate")
            ax.plot([0, 30], [0, 0], "s", color="orange", ms=7, label="vehicles 1, 2")
            ax.set_title(name)
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
        fig.colorbar(im, ax=axes, shrink=0.8, label="matched-filter output [dB re peak]")
        np.atleast_1d(axes)[0].legend(loc="upper left", fontsize=8)
        fig.suptitle(clean(title) + (f"\n{clean(subtitle)}" if subtitle else ""), fontsize=11)
        fig.savefig(path, dpi=110)
        plt.close(fig)


def paper_fig3(path: Path, table: pd.DataFrame, title: str, caption: str, *, subtitle: str = ""):
    """MSE versus SNR_r, one panel per target, one curve per method, log MSE axis.

    ``table`` is :func:`harness.paper.mse_table`'s; where it has ``mse_se_m2`` (the standard
    error of the MSE over the trials) a band shows the 95 % interval ``mse +- 1.96 se``.
    Bounds (``crb-*``) are drawn on top as thick dashed lines; one legend serves all panels.
    """
    targets = sorted(table["target"].unique())
    names = list(dict.fromkeys(table["method"]))
    order = [n for n in names if not n.startswith("crb")] + [n for n in names if n.startswith("crb")]
    wide = table.pivot_table(index=["snr_r_db", "target"], columns="method", values="mse_m2")
    notes = []
    if {"coop-exhaustive", "coop-greedy"} <= set(wide):
        a, b = wide["coop-exhaustive"].to_numpy(), wide["coop-greedy"].to_numpy()
        same = np.isclose(a, b, rtol=1e-9, atol=0)
        if same.all():
            notes.append("coop-greedy equals coop-exhaustive at every point (open markers on the filled ones)")
        elif same.mean() > 0.5:
            notes.append(f"coop-greedy equals coop-exhaustive at {same.sum()} of {same.size} points")
    ncol = (len(targets) + 1) // 2
    with _figure_text(title, subtitle, caption, *names) as (plt, clean):
        fig, axes = plt.subplots(2, ncol, figsize=(5.6 * ncol, 8.6), sharex=True, constrained_layout=True,
                                 squeeze=False)
        handles = {}
        for ax, t in zip(axes.ravel(), targets):
            sub = table[table["target"] == t]
            for name in order:
                g = sub[sub["method"] == name].sort_values("snr_r_db")
                if not len(g):
                    continue
                st = _paper_style(name, names)
                bound = name.startswith("crb")
                (line,) = ax.plot(g["snr_r_db"], g["mse_m2"], label=name, zorder=4 if bound else 3, **st)
                handles.setdefault(name, line)
                if not bound and "mse_se_m2" in g and g["mse_se_m2"].notna().any():
                    lo = np.maximum(g["mse_m2"] - 1.96 * g["mse_se_m2"], g["mse_m2"] * 1e-3)
                    ax.fill_between(g["snr_r_db"], lo, g["mse_m2"] + 1.96 * g["mse_se_m2"], color=st["color"],
                                    alpha=0.13, lw=0, zorder=2)
            ax.set_yscale("log")
            ax.set_title(f"({'abcdefgh'[t - 1]}) target {t}")
            ax.set_xlabel("SNR$_r$ [dB]")
            ax.set_ylabel("MSE [m$^2$]")
            ax.xaxis.set_tick_params(labelbottom=True)  # the top row keeps its SNR labels
            ax.grid(True, which="major", alpha=0.35)
            ax.grid(True, which="minor", alpha=0.1)
        for ax in axes.ravel()[len(targets):]:
            ax.set_axis_off()
        fig.suptitle(clean(title) + (f"\n{clean(subtitle)}" if subtitle else ""), fontsize=11)
        # below the panels (bbox_inches="tight" takes it in), the caption below it
        ncols = min(len(handles), 4)
        fig.legend(list(handles.values()), [clean(n) for n in handles], loc="upper center", bbox_to_anchor=(0.5, 0.0),
                   ncols=ncols, fontsize=9, frameon=False)
        caption_y = -0.012 - 0.026 * int(np.ceil(len(handles) / ncols))
        import textwrap

        text = " ".join([caption, *[n + "." for n in notes]])
        fig.text(0.5, caption_y, textwrap.fill(clean(text), 150), ha="center", va="top", fontsize=8)
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)


# -- text and axes shared by every figure -------------------------------------------------

_BASE_FONT = "DejaVu Sans"  # matplotlib's bundled default: Latin, Greek, Cyrillic


@functools.lru_cache(maxsize=1)
def _charmaps() -> tuple[tuple[str, frozenset], ...]:
    """(family, code points) of every installed font, the base font first (read once)."""
    from matplotlib import font_manager, ft2font

    maps: dict[str, frozenset] = {}
    for f in font_manager.fontManager.ttflist:
        # "Last Resort" draws a placeholder box for every code point: that is not a fallback
        if f.name in maps or f.name.startswith("Last Resort") or not f.fname.lower().endswith((".ttf", ".otf", ".ttc")):
            continue
        try:
            maps[f.name] = frozenset(ft2font.FT2Font(f.fname).get_charmap())
        except (OSError, RuntimeError, ValueError):
            continue
    base = maps.pop(_BASE_FONT, frozenset(range(128)))
    return ((_BASE_FONT, base), *sorted(maps.items()))


def text_support(*texts: str) -> tuple[list[str], Callable[[str], str]]:
    """Font families that draw ``texts``, and a cleaner for what no installed font has.

    Scenario names and vehicle ids may be in any script. matplotlib falls back along the
    family list glyph by glyph, so the families are the base font plus, for characters it
    lacks, the installed fonts that have them (e.g. Noto Sans CJK where installed). A
    character no installed font has is written as ``U+XXXX`` instead of an empty box and a
    warning per glyph.

    Returns
    -------
    families : list of str
        For ``rcParams["font.family"]``.
    clean : callable
        ``str -> str``: replaces the characters no family draws.
    """
    need = {ord(c) for t in texts for c in str(t) if ord(c) > 127}
    maps = _charmaps() if need else ((_BASE_FONT, frozenset()),)
    families = [_BASE_FONT]
    missing = need - maps[0][1]
    for name, cmap in maps[1:]:
        if not missing:
            break
        if missing & cmap:
            families.append(name)
            missing -= cmap
    missing_chars = frozenset(chr(c) for c in missing)

    def clean(s: str) -> str:
        s = str(s)
        return "".join(f"U+{ord(c):04X}" if c in missing_chars else c for c in s) if missing_chars else s

    return families, clean


@contextlib.contextmanager
def _figure_text(*texts: str):
    """``(plt, clean)`` inside an rc context whose fonts draw ``texts``."""
    plt = _pyplot()
    families, clean = text_support(*texts)
    with plt.rc_context({"font.family": families, "axes.titlesize": 10, "axes.labelsize": 9,
                         "xtick.labelsize": 8, "ytick.labelsize": 8, "legend.fontsize": 8}):
        yield plt, clean


def _titles(fig, ax, title: str, subtitle: str, clean) -> None:
    import textwrap

    fig.suptitle(clean(title), fontsize=12)
    if subtitle:
        width = int(fig.get_figwidth() * 15)  # characters of 8 pt text across the figure
        ax.set_title(textwrap.fill(clean(subtitle), width), fontsize=8, color="0.3")


def _legend(ax, **kw) -> None:
    """``ax.legend(**kw)`` if the axes have labelled artists; else a note that there is no data.

    A run with no localized target has no curves: matplotlib would warn ("No artists with
    labels found") and draw an empty box.
    """
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)
    else:
        ax.text(0.5, 0.5, "no localized targets", transform=ax.transAxes, ha="center", va="center", color="0.4")


def _log_ticks(axis, *, percent: bool = False) -> None:
    """Plain decimal labels on a log axis (0.01, 0.02, 0.05, 0.1, ...; 1, 2, 5 subdivisions
    while the axis spans at most three decades), one format throughout."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    lo, hi = sorted(axis.get_view_interval())
    decades = np.log10(hi / lo) if lo > 0 and hi > 0 else 10.0
    subs = (1.0, 1.5, 2.0, 3.0, 5.0, 7.0) if decades < 1.2 else (1.0, 2.0, 5.0) if decades <= 3 else (1.0,)
    axis.set_major_locator(LogLocator(base=10, subs=subs, numticks=20))
    axis.set_minor_locator(LogLocator(base=10, subs=np.arange(2, 10) * 1.0, numticks=20))
    axis.set_minor_formatter(NullFormatter())

    def fmt(v, _):
        s = f"{v * 100:.10g}" if percent else f"{v:.10g}"
        return f"{s} %" if percent else s

    axis.set_major_formatter(FuncFormatter(fmt))


def length_scale(values) -> tuple[float, str]:
    """``(factor, unit)`` for lengths in metres: centimetres when all are below 1 m."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return (100.0, "cm") if v.size and v.max() < 1.0 else (1.0, "m")


_METHOD_STYLE = {
    "mono": dict(color="tab:blue", marker="o"),
    "bi": dict(color="tab:orange", marker="s"),
    "coop": dict(color="tab:green", marker="^"),
}
_EXTRA_COLORS = ("tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")


def method_style(method: str, order=()) -> dict:
    """Colour and marker of a run method (mono, bi, coop; others get the next free colour)."""
    if method in _METHOD_STYLE:
        return dict(_METHOD_STYLE[method])
    extra = [m for m in order if m not in _METHOD_STYLE]
    i = extra.index(method) if method in extra else len(extra)
    return dict(color=_EXTRA_COLORS[i % len(_EXTRA_COLORS)], marker="vDP*X"[i % 5])


def _methods(table: pd.DataFrame) -> list[str]:
    present = list(dict.fromkeys(table["method"]))
    return [m for m in _METHOD_STYLE if m in present] + [m for m in present if m not in _METHOD_STYLE]


# -- the run's figures ----------------------------------------------------------------------

def binned_errors(path: Path, table: pd.DataFrame, *, x: str, xlabel: str, title: str, subtitle: str = "",
                  discrete: bool = False) -> None:
    """RMSE, median error and count per bin, one curve per method (the run's binned figures).

    Parameters
    ----------
    path : Path
        Output PNG.
    table : pandas.DataFrame
        One row per (bin, method): ``method``, the bin's abscissa column ``x``, ``rmse_m``,
        ``median_m``, ``targets`` and optionally ``crb_median_m`` (median location CRB of
        the bin's targets, metres), drawn dashed as the reference of the median.
    x : str
        Abscissa column (the bin centre).
    discrete : bool
        Integer abscissa (targets per frame): markers at each value.

    The RMSE is driven by the few gross errors, the median by the typical target: both are
    shown, each in centimetres where all its values are below a metre.
    """
    methods = _methods(table)
    has_crb = "crb_median_m" in table and table["crb_median_m"].notna().any()
    with _figure_text(title, subtitle) as (plt, clean):
        fig, axes = plt.subplots(3, 1, figsize=(8.5, 8), sharex=True, constrained_layout=True,
                                 gridspec_kw=dict(height_ratios=(3, 3, 1.4)))
        panels = ((axes[0], "rmse_m", "RMSE", ()), (axes[1], "median_m", "median error",
                                                      ("crb_median_m",) if has_crb else ()))
        for ax, col, label, refs in panels:
            values = [table[col]] + [table[r] for r in refs]
            scale, unit = length_scale(pd.concat(values))
            for m in methods:
                g = table[table["method"] == m].sort_values(x)
                st = method_style(m, methods)
                ax.plot(g[x], g[col] * scale, label=m, ms=4 if not discrete else 5, lw=1.3, **st)
                for r in refs:
                    ax.plot(g[x], g[r] * scale, color=st["color"], ls="--", lw=1.0, alpha=0.9,
                            label=f"{m} CRB (median)")
            ax.set_yscale("log")
            _log_ticks(ax.yaxis)
            ax.set_ylabel(f"{label} [{unit}]")
            ax.grid(True, which="major", alpha=0.35)
            ax.grid(True, which="minor", alpha=0.1)
        _legend(axes[1], ncols=2 if has_crb else 1, loc="best")
        for m in methods:
            g = table[table["method"] == m].sort_values(x)
            st = method_style(m, methods)
            axes[2].plot(g[x], g["targets"], color=st["color"], marker=st["marker"] if discrete else "",
                         ms=3, lw=1.0, drawstyle="default" if discrete else "steps-mid")
        counts = table["targets"].to_numpy(float)
        if counts.size and counts.min() > 0 and counts.max() / counts.min() > 100:
            axes[2].set_yscale("log")
        axes[2].set_ylabel("targets per bin")
        axes[2].grid(True, alpha=0.3)
        axes[2].set_xlabel(xlabel)
        _titles(fig, axes[0], title, subtitle, clean)
        fig.savefig(path, dpi=110)
        plt.close(fig)


_CCDF_POINTS = 2000


def ccdf_points(err_m) -> tuple[np.ndarray, np.ndarray]:
    """At most ~4000 points ``(x, P(error >= x))`` of the empirical CCDF, dense in the tail.

    Ranks are taken both evenly and geometrically in the number of larger errors, so the
    last 0.1 % of an hour's million errors is drawn as finely as the body (the tail carries
    the RMSE). Errors that are not finite are dropped; the fractions are of the finite ones.
    """
    e = np.sort(np.asarray(err_m, dtype=float))
    e = e[np.isfinite(e)]
    n = e.size
    if n == 0:
        return np.empty(0), np.empty(0)
    above = np.unique(np.concatenate([np.geomspace(1, n, min(n, _CCDF_POINTS)).round(),
                                      np.linspace(1, n, min(n, _CCDF_POINTS)).round()]).astype(np.int64))
    return e[n - above][::-1], (above / n)[::-1]


def error_ccdf(path: Path, errors: dict[str, np.ndarray], *, title: str, subtitle: str = "",
               crb_median_m: dict[str, float] | None = None) -> None:
    """Complementary CDF of the location error per method, both axes logarithmic.

    Parameters
    ----------
    errors : dict of method -> ndarray (R,)
        Errors in metres (NaN: no estimate, dropped).
    crb_median_m : dict of method -> float, optional
        Median location CRB of each method's targets, drawn as a dotted vertical line.
    """
    with _figure_text(title, subtitle) as (plt, clean):
        fig, ax = plt.subplots(figsize=(7, 4.8), constrained_layout=True)
        order = list(errors)
        lo = []
        for m, e in errors.items():
            xs, ps = ccdf_points(e)
            keep = xs > 0  # exact zeros have no place on a log axis (they are in the fractions)
            if not keep.any():
                continue
            st = method_style(m, order)
            ax.plot(xs[keep], ps[keep], color=st["color"], lw=1.4,
                    label=f"{m} (n={np.isfinite(e).sum():,})")
            lo.append(np.quantile(xs[keep], 0.001))
            if crb_median_m and np.isfinite(crb_median_m.get(m, np.nan)):
                ax.axvline(crb_median_m[m], color=st["color"], ls=":", lw=1.2, label=f"{m} CRB (median)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        if lo:
            ax.set_xlim(left=min(lo) / 1.5)
        _log_ticks(ax.xaxis)
        _log_ticks(ax.yaxis, percent=True)
        ax.set_xlabel("location error x [m]")
        ax.set_ylabel("fraction of targets with error ≥ x")
        ax.grid(True, which="major", alpha=0.35)
        ax.grid(True, which="minor", alpha=0.1)
        _legend(ax, loc="lower left")
        _titles(fig, ax, title, subtitle, clean)
        fig.savefig(path, dpi=110)
        plt.close(fig)
