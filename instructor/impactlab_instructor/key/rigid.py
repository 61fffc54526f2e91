"""Answers: the rigid-body chapter (book/rigid.md)."""

from __future__ import annotations

import math

import mpmath

from impactlab import Params
from impactlab.exact import solve_exact
from impactlab.rigid import RigidBody

from ..registry import Answer, exercise


def _peak_times_duration(alpha):
    """|y_tt|_max t_c / V of the rigid body, eqs. (15)-(16), for 0 <= alpha < 1 (mpmath)."""
    beta = mpmath.sqrt(1 - alpha * alpha)
    if alpha < 0.5:
        peak = mpmath.exp(-alpha * (3 * mpmath.acos(alpha) - mpmath.pi) / beta)
    else:
        peak = 2 * alpha
    return mpmath.pi * peak / beta


@exercise("ex-rigid-best-damping")
def best_damping_fixed_duration() -> dict:
    """The alpha that minimises the peak deceleration for a given contact duration.

    With t_c = pi/(omega sqrt(1 - alpha^2)) fixed, omega = pi/(t_c sqrt(1 - alpha^2)),
    so peak * t_c / V = pi f(alpha)/sqrt(1 - alpha^2) with f the peak in omega V.
    Below alpha = 1/2 the minimum is where the derivative vanishes (mpmath).
    """
    with mpmath.workdps(30):
        alpha = mpmath.findroot(lambda a: mpmath.diff(_peak_times_duration, a), 0.2)
        q = _peak_times_duration(alpha)
    return {
        "alpha": Answer(float(alpha), r"best $\alpha$", tol=0.002, fmt=".4f"),
        "peak_tc": Answer(float(q), r"smallest peak $|y_{tt}|\,t_c/V$", tol=0.002, fmt=".4f"),
        "at_0": Answer(math.pi, r"the same at $\alpha = 0$ ($\pi$)", fmt=".4f"),
        "saving": Answer(1 - float(q) / math.pi, r"reduction from $\alpha = 0$", fmt=".3f"),
    }


# ex-rigid-explore: where the rigid body misses the peak (zeta = 0.5: the initial jump)
RIGID_EXPLORE = Params(mu=0.5, K=0.02, zeta=0.5)


@exercise("ex-rigid-explore")
def rigid_vs_exact() -> dict:
    """Peak |A/V| and contact duration of the exact solution and of the rigid body."""
    exact, rigid = solve_exact(RIGID_EXPLORE), RigidBody(RIGID_EXPLORE)
    return {
        "peak_exact": Answer(abs(exact.accel_peak.value), r"peak $|A/V|$, exact", fmt=".4f"),
        "t_peak_exact": Answer(exact.accel_peak.t, "at $t$ =", fmt=".2f"),
        "peak_rigid": Answer(abs(rigid.peak_accel) / RIGID_EXPLORE.V,
                             r"peak $|A/V|$, rigid body", tol=0.0005, fmt=".4f"),
        "t_peak_rigid": Answer(rigid.t_peak_accel, "at $t$ =", fmt=".2f"),
        "ratio": Answer(abs(exact.accel_peak.value) / abs(rigid.peak_accel) * RIGID_EXPLORE.V,
                        "exact over rigid", tol=0.01, fmt=".3f"),
        "contact_diff_percent": Answer(
            100 * (rigid.contact_duration - exact.t_contact) / exact.t_contact,
            "contact duration, rigid over exact, difference in %", fmt=".3f"),
    }
