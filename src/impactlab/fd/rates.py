"""Convergence helpers (Langtangen, Finite Difference Computing with PDEs, sec. 1.2)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["convergence_rates", "fit_order"]


def _check_err_dt(errors, dts):
    E = np.asarray(errors, dtype=float)
    h = np.asarray(dts, dtype=float)
    if E.ndim != 1 or h.ndim != 1 or E.size != h.size or E.size < 2:
        raise ValueError("errors and dts must be 1-D sequences of the same length >= 2")
    if np.any(~np.isfinite(E)) or np.any(E <= 0) or np.any(~np.isfinite(h)) or np.any(h <= 0):
        raise ValueError("errors and dts must be finite and > 0")
    if np.any(h[1:] == h[:-1]):
        raise ValueError("successive dts must differ")
    return E, h


def convergence_rates(errors, dts) -> list[float]:
    """Observed orders between successive refinements, r_i = ln(E_i/E_{i-1}) / ln(dt_i/dt_{i-1}).

    Parameters
    ----------
    errors, dts : sequences of positive floats, same length >= 2.

    Returns
    -------
    list of float, length len(dts) - 1.
    """
    E, h = _check_err_dt(errors, dts)
    return [float(r) for r in np.log(E[1:] / E[:-1]) / np.log(h[1:] / h[:-1])]


def fit_order(errors, dts) -> tuple[float, float]:
    """Least-squares fit of ln E = ln C + r ln dt; returns (r, C)."""
    E, h = _check_err_dt(errors, dts)
    r, lnC = np.polyfit(np.log(h), np.log(E), 1)
    return float(r), float(math.exp(lnC))
