"""Observation files (``.npz``) of CONVENTIONS.md: reading with validation, and writing."""

from __future__ import annotations

import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.errors import UserError

__all__ = ["Observation", "read_observation", "write_observation", "target_capacity"]


@dataclass(frozen=True)
class Observation:
    """Contents of one observation file; see the table in CONVENTIONS.md.

    A file may hold one frame (``y_mono`` (N, L)) or F frames (``y_mono`` (F, N, L)); read
    back, the arrays always have the frame axis (``framed`` says whether the file had it).
    Per-frame entries may be shared by all frames (codes (L,), positions (2,), scalars).
    """

    y_mono: np.ndarray  # (F, N, L) complex, or (N, L)
    y_bi: np.ndarray  # (F, N, L_c) complex, or (N, L_c)
    code_mono: np.ndarray  # (L,) or (F, L)
    code_bi: np.ndarray  # (L_c,) or (F, L_c)
    bandwidth_hz: float
    radar_xy: np.ndarray  # (2,) or (F, 2)
    coop_xy: np.ndarray  # (2,) or (F, 2)
    num_targets: int | np.ndarray | None  # scalar, (F,), or None: unknown (detect)
    broadside_rad: float | np.ndarray = 0.0  # scalar or (F,)
    framed: bool = False

    @property
    def num_frames(self) -> int:
        return int(self.y_mono.shape[0]) if np.ndim(self.y_mono) == 3 else 1


#: Accepted range of an observation's largest magnitude, per frame (the FFT search is single precision).
Y_PEAK_RANGE = (1e-30, 1e30)

_REQUIRED = ("y_mono", "y_bi", "code_mono", "code_bi", "bandwidth_hz", "radar_xy", "coop_xy")


def target_capacity(num_antennas: int, code_length: int, code_length_bi: int | None = None) -> int:
    """Most targets an (N, L) observation can identify: 4 K + 1 <= 2 N L real unknowns.

    Each target has a delay, an angle and a complex amplitude (4 real numbers), the noise
    variance is one more, and the observation holds ``2 N L`` real samples. With a
    bi-static observation of ``code_length_bi`` chips the smaller of the two counts.
    """
    lengths = [code_length] + ([code_length_bi] if code_length_bi is not None else [])
    return min((2 * num_antennas * n - 1) // 4 for n in lengths)


def read_observation(path: str | os.PathLike) -> Observation:
    """Load and check an observation file.

    Raises
    ------
    UserError
        One line naming the file and the offending key: not an npz, missing key, wrong
        shape, non-finite values, K not a positive integer, codes not +-1.
    """
    path = Path(path)

    def bad(key: str, msg: str) -> UserError:
        return UserError(f"{path}: {key}: {msg}")

    try:
        z = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise UserError(f"{path}: no such file") from None
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise UserError(f"{path}: not a readable .npz archive ({type(exc).__name__})") from None
    if not isinstance(z, np.lib.npyio.NpzFile):
        raise UserError(f"{path}: not an .npz archive (a single .npy array?)")
    try:
        with z:
            data = {k: z[k] for k in z.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise UserError(f"{path}: not a readable .npz archive ({type(exc).__name__})") from None

    for key in _REQUIRED:
        if key not in data:
            raise bad(key, f"missing (file has: {', '.join(sorted(data)) or 'nothing'})")

    def numeric(key: str, *, complex_ok: bool = False) -> np.ndarray:
        a = data[key]
        if not (np.issubdtype(a.dtype, np.number) and (complex_ok or not np.iscomplexobj(a))):
            raise bad(key, f"must be {'numeric' if complex_ok else 'real'}, got dtype {a.dtype}")
        if not np.all(np.isfinite(a)):
            raise bad(key, "contains non-finite values")
        return a

    y_mono = numeric("y_mono", complex_ok=True)
    y_bi = numeric("y_bi", complex_ok=True)
    for key, y in (("y_mono", y_mono), ("y_bi", y_bi)):
        # real samples are not the model's (its noise is circular complex): read as complex they
        # gave amplitudes half the truth, silently
        if not np.iscomplexobj(y):
            raise bad(key, f"must be complex (frequency-domain samples, CONVENTIONS.md), got dtype {y.dtype}")
    framed = y_mono.ndim == 3
    want = "(F, N, L)" if framed else "(N, L)"
    for key, y in (("y_mono", y_mono), ("y_bi", y_bi)):
        if y.ndim != y_mono.ndim or y.ndim not in (2, 3) or min(y.shape[-2:]) < 2 or y.shape[0] < 1:
            # one antenna has no angle, one chip no delay
            raise bad(key, f"must have shape (N, L) or (F, N, L) like y_mono, with N >= 2 antennas and L >= 2 "
                           f"chips, got {y.shape}")
    if not framed:
        y_mono, y_bi = y_mono[None], y_bi[None]
    F, N = y_mono.shape[:2]
    for key, y in (("y_mono", y_mono), ("y_bi", y_bi)):
        peak = np.max(np.abs(y), axis=(1, 2))
        out = np.flatnonzero((peak < Y_PEAK_RANGE[0]) | (peak > Y_PEAK_RANGE[1]))
        if out.size:
            # the grid search runs in single precision: 1e300 overflows it, all zeros hold no target
            frame = f" (frame {out[0]})" if framed else ""
            raise bad(key, f"largest magnitude {peak[out[0]]:g}{frame} is outside {Y_PEAK_RANGE[0]:g} .. "
                           f"{Y_PEAK_RANGE[1]:g} (scale the data)")
    if y_bi.shape[:2] != (F, N):
        raise bad("y_bi", f"must have {'F = %d frames and ' % F if framed else ''}N = {N} antennas like y_mono, "
                          f"got shape {data['y_bi'].shape}")

    def per_frame(key: str, a: np.ndarray, shape: tuple, what: str) -> np.ndarray:
        """``a`` of ``shape`` (shared) or (F,) + ``shape`` (per frame, framed files only)."""
        if a.shape == shape or framed and a.shape == (F,) + shape:
            return a
        alt = f" or ({F}{', ' if shape else ',)'}{', '.join(map(str, shape))}{')' if shape else ''}" if framed else ""
        raise bad(key, f"must have shape {shape if shape else '() (a scalar)'}{alt} {what}, got {a.shape}")

    codes = {}
    for key, y in (("code_mono", y_mono), ("code_bi", y_bi)):
        c = per_frame(key, numeric(key), (y.shape[2],), "to match the observation")
        if not np.all(np.abs(c) == 1):
            raise bad(key, "must contain only +1 and -1")
        codes[key] = c.astype(float)
    bw = per_frame("bandwidth_hz", numeric("bandwidth_hz"), (), "")
    if bw.ndim or bw <= 0:
        raise bad("bandwidth_hz", f"must be a positive scalar, got {bw}")
    broadside = per_frame("broadside_rad", numeric("broadside_rad"), (), "") if "broadside_rad" in data else 0.0
    k = None
    if "num_targets" in data:
        k = per_frame("num_targets", numeric("num_targets"), (), "")
        if not (np.all(np.mod(k, 1) == 0) and np.all(k >= 1)):
            raise bad("num_targets", f"must be a positive integer, got {k if k.ndim == 0 else k[(np.mod(k, 1) != 0) | (k < 1)][0]}")
        cap = target_capacity(N, y_mono.shape[2], y_bi.shape[2])
        if np.max(k) > cap:
            raise bad("num_targets", f"{int(np.max(k))} is more than an observation of shape {y_mono.shape[1:]} (mono) "
                                     f"and {y_bi.shape[1:]} (bi) can hold: at most {cap} targets (4 real unknowns per "
                                     f"target, 2 N L real samples, minus the noise variance)")
        k = int(k) if k.ndim == 0 else k.astype(np.int64)
    xy = {key: per_frame(key, numeric(key), (2,), "").astype(float) for key in ("radar_xy", "coop_xy")}
    return Observation(
        y_mono=y_mono.astype(complex), y_bi=y_bi.astype(complex), code_mono=codes["code_mono"],
        code_bi=codes["code_bi"], bandwidth_hz=float(bw), radar_xy=xy["radar_xy"], coop_xy=xy["coop_xy"],
        num_targets=k, broadside_rad=broadside if np.ndim(broadside) else float(broadside), framed=framed,
    )


def write_observation(path: str | os.PathLike, obs: Observation) -> None:
    """Write an observation file in the CONVENTIONS.md format."""
    extra = {} if obs.num_targets is None else {"num_targets": np.asarray(obs.num_targets, dtype=np.int64)}
    np.savez(
        path, y_mono=obs.y_mono, y_bi=obs.y_bi, code_mono=obs.code_mono, code_bi=obs.code_bi,
        bandwidth_hz=np.float64(obs.bandwidth_hz), radar_xy=np.asarray(obs.radar_xy, float),
        coop_xy=np.asarray(obs.coop_xy, float), broadside_rad=np.asarray(obs.broadside_rad, dtype=float), **extra,
    )
