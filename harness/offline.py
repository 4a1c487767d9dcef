"""Localizing observation files the harness did not simulate (``harness localize``)."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from harness.io.observations import read_observation
from harness.localize.pipeline import LocalizerOptions, localize

__all__ = ["localize_files", "COLUMNS", "MAX_TARGETS"]

COLUMNS = ("file", "frame", "system", "rank", "x_m", "y_m", "delay_s", "doa_rad", "amplitude")
#: Targets per file accepted without ``max_targets=`` (``--max-targets``): the estimators'
#: time grows about as K^3 per frame.
MAX_TARGETS = 64


def _direct(obs, idx, sel, options: LocalizerOptions, k: int | None):
    """The joint estimate of frames ``idx`` (:func:`harness.localize.direct.direct_estimate`): (n, K, 2), counts (n,)."""
    from harness.localize.direct import direct_estimate

    coop = np.asarray(sel(obs.coop_xy, 2), dtype=float)
    est = direct_estimate(
        [obs.y_mono[idx], obs.y_bi[idx]], [sel(obs.code_mono, 2), sel(obs.code_bi, 2)], bandwidth_hz=obs.bandwidth_hz,
        radar_xy=sel(obs.radar_xy, 2), coop_xy=coop[..., None, :], broadside_rad=sel(obs.broadside_rad, 1),
        num_targets=k, detection="known" if k is not None else "cfar", pfa=options.pfa,
        max_targets=options.max_targets, grid=options.grid,
    )
    counts = est.count if est.count is not None else np.full(len(idx), k)
    return est.xy_m, counts


#: Frames localized per call (:func:`localize_files`): the progress bar's step. Every frame's
#: estimate is its own, whatever else is in the call, so the table does not depend on it.
CHUNK_FRAMES = 1000


def localize_files(files, *, options: LocalizerOptions = LocalizerOptions(), out: Path | None = None,
                   max_targets: int | None = MAX_TARGETS, detection: str | None = None, progress: bool = False,
                   chunk_frames: int = CHUNK_FRAMES) -> pd.DataFrame:
    """Localize each file; one CSV row per estimate (``system`` mono, bi or coop) and frame.

    ``detection`` (``--detection``): ``known`` extracts each frame's ``num_targets``,
    ``cfar`` detects them (``options.pfa``, ``options.max_targets``); None: ``known`` for a
    file with ``num_targets``, ``cfar`` for one without. ``frame`` counts a file's frames
    from 0; a frame with no detection has no rows.

    Every file is read and checked before any output is written or any estimate starts
    (its ``num_targets`` at most `max_targets`, None for no limit; the grid at least each
    file's (L, N)), so a bad file leaves no partial CSV behind. ``rank`` counts from 1 in
    each system's order (strongest first; coop rows follow the mono-static order they were
    fused in). Coop rows carry the location and empty delay/DOA/amplitude: the joint fit of
    both systems with ``options.cooperative == "direct"`` (the default; strongest first), the
    two-step fusion with ``"two_step"``. ``progress``: a bar over the frames (stderr), which
    are localized ``chunk_frames`` at a time.

    Raises
    ------
    UserError
        One line naming the file and the key (or ``--grid``, ``--max-targets``).
    """
    from harness.config import grid_cells_problem
    from harness.errors import UserError
    from harness.io.atomic import atomic_path

    observations = [(str(f), read_observation(f)) for f in files]
    for name, obs in observations:
        mode = detection or ("known" if obs.num_targets is not None else "cfar")
        if mode == "known" and obs.num_targets is None:
            raise UserError(f"{name}: num_targets: missing, and --detection known needs it (or --detection cfar)")
        k_max = int(np.max(obs.num_targets)) if mode == "known" else None
        if max_targets is not None and k_max is not None and k_max > max_targets:
            raise UserError(f"{name}: num_targets: {k_max} is above --max-targets {max_targets} (the "
                            f"estimators' time grows about as K^3); pass --max-targets {k_max} to allow it")
        (n, l), l_bi = obs.y_mono.shape[1:], obs.y_bi.shape[2]
        m_tau, m_theta = options.grid_for(max(l, l_bi), n)
        if m_tau < max(l, l_bi) or m_theta < n:
            raise UserError(f"{name}: --grid {m_tau} {m_theta} is smaller than the observation (L, N) = "
                            f"({max(l, l_bi)}, {n}); give at least --grid {max(m_tau, l, l_bi)} {max(m_theta, n)}")
        if options.grid is None and grid_cells_problem((m_tau, m_theta)):
            # the default grows with the observation; past the limit the user chooses
            raise UserError(f"{name}: the default grid for (L, N) = ({max(l, l_bi)}, {n}), {m_tau} x {m_theta}: "
                            f"{grid_cells_problem((m_tau, m_theta))} (--grid)")
    if int(chunk_frames) != chunk_frames or chunk_frames < 1:
        raise ValueError(f"chunk_frames must be a positive integer, got {chunk_frames!r}")
    from tqdm import tqdm

    tables = []
    order = {"mono": 0, "bi": 1, "coop": 2}
    bar = tqdm(total=sum(obs.num_frames for _, obs in observations), unit="frame", desc="localize",
               disable=not progress)
    for name, obs in observations:
        rows = []
        mode = detection or ("known" if obs.num_targets is not None else "cfar")
        F = obs.num_frames
        opts = replace(options, detection=mode)
        if mode == "cfar" and max_targets is not None:
            opts = replace(opts, max_targets=min(opts.max_targets, max_targets))
        ks = np.broadcast_to(np.asarray(obs.num_targets if mode == "known" else 0), (F,))
        chunks = [same_k[i:i + chunk_frames] for k in np.unique(ks)
                  for same_k in [np.flatnonzero(ks == k)] for i in range(0, same_k.size, chunk_frames)]
        for idx in chunks:
            k = ks[idx[0]]
            sel = lambda x, nd: x[idx] if np.ndim(x) == nd else x  # noqa: E731  (per-frame or shared)
            loc = localize(
                obs.y_mono[idx], obs.y_bi[idx], code_mono=sel(obs.code_mono, 2), code_bi=sel(obs.code_bi, 2),
                bandwidth_hz=obs.bandwidth_hz, radar_xy=sel(obs.radar_xy, 2), coop_xy=sel(obs.coop_xy, 2),
                broadside_rad=sel(obs.broadside_rad, 1), num_mono=int(k) if mode == "known" else None,
                num_bi=int(k) if mode == "known" else None, options=opts,
            )
            counts = {"mono": loc.mono.counts, "bi": loc.bi.counts, "coop": loc.coop_count}
            coop_xy = loc.coop_xy
            if opts.cooperative == "direct":
                coop_xy, counts["coop"] = _direct(obs, idx, sel, opts, int(k) if mode == "known" else None)
            for system, xy, est in (("mono", loc.mono_xy, loc.mono), ("bi", loc.bi_xy, loc.bi),
                                    ("coop", coop_xy, None)):
                f, r = np.nonzero(np.arange(xy.shape[1])[None, :] < counts[system][:, None])
                rows.append(pd.DataFrame({
                    "file": name, "frame": idx[f], "system": system, "rank": r + 1, "x_m": xy[f, r, 0],
                    "y_m": xy[f, r, 1], "delay_s": est.delay_s[f, r] if est else np.nan,
                    "doa_rad": est.doa_rad[f, r] if est else np.nan,
                    "amplitude": np.abs(est.amplitude[f, r]) if est else np.nan,
                }))
            bar.update(idx.size)
        part = pd.concat(rows, ignore_index=True)
        tables.append(part.assign(_s=part["system"].map(order)).sort_values(["frame", "_s", "rank"], kind="stable")
                      .drop(columns="_s"))
    bar.close()
    table = pd.concat(tables, ignore_index=True) if tables else pd.DataFrame(columns=list(COLUMNS))
    table = table[list(COLUMNS)]
    if out is None:
        table.to_csv(sys.stdout, index=False, float_format="%.9g")
    else:
        with atomic_path(out) as tmp:
            table.to_csv(tmp, index=False, float_format="%.9g")
    return table
