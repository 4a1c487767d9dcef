"""Fusion of associated mono- and bi-static location estimates.

Each method maps the paired estimates of F frames to one location per pair:

- ``amplitude``: the paper's eq. (29), weights ``|alpha_k|`` and ``|beta_k|``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from harness.localize.estimate import Estimates

__all__ = ["FUSIONS", "FusionInputs", "fuse"]


@dataclass(frozen=True)
class FusionInputs:
    """Paired estimates of F frames and P pairs, with what a fusion rule may need.

    Attributes
    ----------
    xy_mono, xy_bi : ndarray, shape (F, P, 2)
        Paired location estimates, metres (world frame).
    mono, bi : Estimates
        The paired per-system estimates, arrays of shape (F, P).
    radar_xy, coop_xy : ndarray, shape (F, 2)
    broadside_rad : ndarray, shape (F,)
    spectrum_mono, spectrum_bi : ndarray, shape (F or 1, L)
        Frequency-domain codes.
    bandwidth_hz : float
    num_antennas : int
    """

    xy_mono: np.ndarray
    xy_bi: np.ndarray
    mono: Estimates
    bi: Estimates
    radar_xy: np.ndarray
    coop_xy: np.ndarray
    broadside_rad: np.ndarray
    spectrum_mono: np.ndarray
    spectrum_bi: np.ndarray
    bandwidth_hz: float
    num_antennas: int


def _amplitude(inp: FusionInputs) -> np.ndarray:
    wa = np.abs(inp.mono.amplitude)[..., None]
    wb = np.abs(inp.bi.amplitude)[..., None]
    total = wa + wb
    safe = np.where(total > 0, total, 1.0)
    return np.where(total > 0, (wa * inp.xy_mono + wb * inp.xy_bi) / safe, 0.5 * (inp.xy_mono + inp.xy_bi))


FUSIONS: dict[str, Callable[[FusionInputs], np.ndarray]] = {
    "amplitude": _amplitude,
}


def fuse(inputs: FusionInputs, *, method: str) -> np.ndarray:
    """Fuse paired estimates; returns locations of shape (F, P, 2) in metres."""
    if method not in FUSIONS:
        raise ValueError(f"unknown fusion {method!r}; known: {', '.join(FUSIONS)}")
    if inputs.xy_mono.shape != inputs.xy_bi.shape:
        raise ValueError(f"paired estimates differ in shape: {inputs.xy_mono.shape} vs {inputs.xy_bi.shape}")
    return FUSIONS[method](inputs)
