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


# ex-injury-hic-limit and ex-injury-hic36-partner (helper F's exercises)
HIC_LIMIT = 700.0


@exercise("ex-injury-hic-limit")
def hic_limit() -> dict:
    """Impact speed at which each table item reaches HIC15 = 700 (HIC ~ v0^2.5)."""
    from impactlab import criteria

    scales5 = criteria.paper_scales(v0=5.0)
    v = {}
    for name in ("table1", "table2"):
        h = criteria.hic(solve_exact(PRESETS[name]), scales5)
        v[name] = 5.0 * (HIC_LIMIT / h.value) ** 0.4
    at = criteria.impact_criteria(solve_exact(PRESETS["table2"]),
                                  criteria.paper_scales(v0=v["table2"]))
    return {
        "v_item1": Answer(v["table1"], "item 1 reaches HIC15 = 700 at (m/s)", tol=0.1, fmt=".2f"),
        "v_item2": Answer(v["table2"], "item 2 reaches HIC15 = 700 at (m/s)", tol=0.1, fmt=".2f"),
        "g_item2": Answer(at["peak_g"], "item 2's peak acceleration there (g)", fmt=".1f"),
        "p_item2": Answer(at["p0_min_kPa"], "item 2's most negative contrecoup pressure (kPa)",
                          fmt=".1f"),
    }


@exercise("ex-injury-hic36-partner")
def hic36_partner() -> dict:
    """K of the living head (mu 0.5, zeta 0.5) with item 2's HIC36, and the pressure ratio."""
    from impactlab import criteria

    scales = criteria.paper_scales(v0=5.0)
    head = Params(mu=0.5, K=0.01, zeta=0.5)
    partner = criteria.equal_criterion_partner(PRESETS["table2"], head, "K", (0.01, 0.05),
                                               scales, "hic36")
    rec = criteria.impact_criteria(solve_exact(partner), scales)  # its HIC36 is item 2's
    item2 = criteria.impact_criteria(solve_exact(PRESETS["table2"]), scales)
    return {
        "K": Answer(partner.K, "$K$ of the partner", tol=2e-4, fmt=".5f"),
        "ratio36": Answer(rec["p0_min_kPa"] / item2["p0_min_kPa"],
                          "its contrecoup tension over item 2's", tol=0.01, fmt=".3f"),
    }
