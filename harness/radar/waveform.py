"""PMCW waveform parameters, spreading codes and derived resolutions.

Conventions (CONVENTIONS.md): chip duration ``T_c = 1 / bandwidth``, code length ``L``,
frequency spacing ``df = 1 / (L T_c)``, largest unambiguous delay ``1 / df = L T_c``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SPEED_OF_LIGHT_M_S", "Waveform", "random_code", "code_spectrum"]

SPEED_OF_LIGHT_M_S = 299_792_458.0


@dataclass(frozen=True)
class Waveform:
    """PMCW parameters of one radar system.

    Parameters
    ----------
    bandwidth_hz : float
        Chip rate 1 / T_c in Hz (paper: 150 MHz).
    code_length : int
        Spreading code length L (paper: 50).
    num_antennas : int
        Receive ULA elements N at half-wavelength spacing (paper: 10).
    """

    bandwidth_hz: float = 150e6
    code_length: int = 50
    num_antennas: int = 10

    def __post_init__(self) -> None:
        if not (np.isfinite(self.bandwidth_hz) and self.bandwidth_hz > 0):
            raise ValueError(f"bandwidth_hz must be positive and finite, got {self.bandwidth_hz}")
        if int(self.code_length) != self.code_length or self.code_length < 2:
            raise ValueError(f"code_length must be an integer >= 2, got {self.code_length}")
        if int(self.num_antennas) != self.num_antennas or self.num_antennas < 1:
            raise ValueError(f"num_antennas must be a positive integer, got {self.num_antennas}")

    @property
    def chip_s(self) -> float:
        """Chip duration T_c in seconds."""
        return 1.0 / self.bandwidth_hz

    @property
    def df_hz(self) -> float:
        """Frequency-bin spacing 1 / (L T_c) in Hz."""
        return self.bandwidth_hz / self.code_length

    @property
    def max_delay_s(self) -> float:
        """Largest unambiguous delay L T_c in seconds."""
        return self.code_length / self.bandwidth_hz

    @property
    def max_range_mono_m(self) -> float:
        """Largest unambiguous mono-static range c L T_c / 2 in metres."""
        return 0.5 * SPEED_OF_LIGHT_M_S * self.max_delay_s

    @property
    def range_resolution_m(self) -> float:
        """Mono-static range resolution c / (2 B) in metres."""
        return 0.5 * SPEED_OF_LIGHT_M_S / self.bandwidth_hz


def random_code(rng: np.random.Generator, length: int, *, size: tuple[int, ...] = ()) -> np.ndarray:
    """Draw i.i.d. +-1 spreading codes.

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of randomness.
    length : int
        Code length L.
    size : tuple of int, optional
        Leading shape; the result has shape ``size + (length,)``.

    Returns
    -------
    code : ndarray of float64, shape ``size + (length,)``
    """
    if int(length) != length or length < 1:
        raise ValueError(f"length must be a positive integer, got {length}")
    return rng.choice(np.array([-1.0, 1.0]), size=tuple(size) + (int(length),))


def code_spectrum(code: np.ndarray) -> np.ndarray:
    """Unitary DFT ``s = F s_tilde`` of time-domain codes along the last axis.

    Parameters
    ----------
    code : array_like, shape (..., L)
        Time-domain code (+-1 for PMCW, any complex sequence accepted).

    Returns
    -------
    s : ndarray of complex128, shape (..., L)
    """
    code = np.asarray(code)
    if code.ndim < 1 or code.shape[-1] < 1:
        raise ValueError(f"code must have a last axis of length >= 1, got shape {code.shape}")
    return np.fft.fft(code, axis=-1) / np.sqrt(code.shape[-1])
