"""Answers: the injury-index chapter (book/injury_index.md)."""

from __future__ import annotations

from impactlab import Params
from impactlab.exact import solve_exact
from impactlab.presets import PRESETS

from ..registry import Answer, exercise


def _metrics(p: Params) -> tuple[float, float]:
    sol = solve_exact(p)
    return abs(sol.accel_peak.value), sol.p0_min.value


def lower_acceleration_example(reference: str = "table2") -> dict:
    """A parameter set with a lower peak |A/V| and a more negative contrecoup pressure
    than ``reference``, found by a small search (the most contrecoup pressure per unit
    acceleration wins)."""
    a_ref, p_ref = _metrics(PRESETS[reference])
    best = None
    for mu in (0.3, 0.7, 1.5, 3.0):
        for K in (0.003, 0.03, 0.3):
            for zeta in (0.15, 0.35, 0.7):
                p = Params(mu=mu, K=K, zeta=zeta)
                a, p0 = _metrics(p)
                if a < a_ref and p0 < p_ref and (best is None or -p0 / a > -best[2] / best[1]):
                    best = (p, a, p0)
    return {"reference": PRESETS[reference], "accel_ref": a_ref, "p0_ref": p_ref,
            "params": best[0], "accel": best[1], "p0": best[2]}


@exercise("ex-injury-lower-a")
def lower_a() -> dict:
    r = lower_acceleration_example()
    p = r["params"]
    return {
        "case": Answer(f"mu = {p.mu:g}, K = {p.K:g}, zeta = {p.zeta:g}",
                       "one such case (of many)"),
        "accel": Answer(r["accel"], r"its peak $|A/V|$", fmt=".4f"),
        "p0": Answer(r["p0"], r"its most negative $P(0,t)/V$", fmt=".4f"),
    }


PAD_MU, PAD_ZETA, PAD_KS = 0.5, 0.1, (0.01, 0.003, 0.001)


def softer_padding(mu: float = PAD_MU, zeta: float = PAD_ZETA, Ks=PAD_KS) -> list[dict]:
    """Peak |A/V|, most negative P/V and contact duration as the contact softens."""
    rows = []
    for K in Ks:
        sol = solve_exact(Params(mu=mu, K=K, zeta=zeta))
        rows.append({"K": K, "accel": abs(sol.accel_peak.value), "p0": sol.p0_min.value,
                     "contact": sol.t_contact})
    return rows


@exercise("ex-injury-padding")
def padding() -> dict:
    sols = [solve_exact(Params(mu=PAD_MU, K=K, zeta=PAD_ZETA)) for K in PAD_KS]
    a = [abs(s.accel_peak.value) for s in sols]
    p = [s.p0_min.value for s in sols]
    return {
        "accel_factor": Answer(a[0] / a[-1], "peak acceleration falls by a factor",
                               tol=0.02, fmt=".3f"),
        "p0_factor": Answer(p[0] / p[-1], "contrecoup pressure falls by a factor", tol=0.02,
                            fmt=".3f"),
        "contact_factor": Answer(sols[-1].t_contact / sols[0].t_contact,
                                 "contact lasts longer by a factor", fmt=".3f"),
    }
