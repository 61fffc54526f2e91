"""Every exercise's answer (impactlab.exercises) against an independent check."""

import math
import re
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp

from impactlab import Params
from impactlab import exercises as E
from impactlab.exact import solve_exact
from impactlab.fd import solve_fd
from impactlab.presets import PRESETS
from impactlab.rigid import RigidBody

ROOT = Path(__file__).resolve().parents[1]


def test_model_groups():
    r = E.paper_groups()
    # k_f = B A / l = 200 kgf/mm^2 * 200 mm^2 / 150 mm, K = 5 / k_f
    assert r["k_f_kgf_per_mm"] == pytest.approx(200 * 200 / 150, rel=1e-12)
    assert r["K"] == pytest.approx(5 / (200 * 200 / 150), rel=1e-12)
    assert r["mu"] == pytest.approx(1.53 / 3.0) and r["mu_dried_skull"] == pytest.approx(5.1)
    assert r["Omega2"] == pytest.approx(r["K"] * r["mu"])


def test_model_scales():
    r = E.physical_scales(v0=5.0)
    assert r["t_unit_ms"] == pytest.approx(1.0)  # 0.15 m / 150 m/s
    assert r["p_unit_kPa"] == pytest.approx(1020 * 150 * 5 / 1e3)
    fd = solve_fd(PRESETS["fig4"], "fd-hermite", 0.005)
    assert r["contact_ms"] == pytest.approx(fd.t_contact * 1.0, rel=1e-6)
    assert r["p0_min_kPa"] == pytest.approx(765.0 * fd.p0_min.value, rel=1e-5)


def test_rigid_limit_of_transfer():
    A_limit, A_rigid, diff = E.rigid_limit_of_transfer()
    assert diff == 0
    # A_rigid is the Laplace transform of the rigid body's y_tt: check at s = 0.7
    p = Params(mu=0.5, K=0.2, zeta=0.3)
    rb = RigidBody(p)
    S = {str(k): k for k in A_rigid.free_symbols}
    val = A_rigid.subs({S["s"]: sp.Rational(7, 10), S["mu"]: sp.Rational(1, 2),
                        S["zeta"]: sp.Rational(3, 10), S["Omega"]: sp.sqrt(sp.Rational(1, 10)),
                        S["V"]: 1})
    with mpmath.workdps(20):
        ref = mpmath.quad(lambda t: mpmath.exp(-0.7 * t) * rb.y_tt(float(t)),
                          [0, 20, 60, mpmath.inf])
    assert float(val) == pytest.approx(float(ref), rel=1e-9)


def test_best_rigid_damping():
    r = E.best_rigid_damping()
    alphas = np.linspace(0.0, 0.6, 1201)
    peaks = np.array([abs(RigidBody.from_alpha(a).peak_accel) for a in alphas])
    assert abs(alphas[np.argmin(peaks)] - r["alpha"]) <= 0.001
    assert r["peak"] == pytest.approx(abs(RigidBody.from_alpha(r["alpha"]).peak_accel), rel=1e-9)
    assert r["peak"] < min(r["peak_at_0"], r["peak_at_half"])


def test_first_traversal_transform():
    term, from_ode, diff = E.first_traversal_transform()
    assert diff == 0
    assert sp.simplify(term - from_ode) == 0


def test_slope_jumps():
    for row in E.slope_jumps("fig5", n_max=4):
        assert row["measured"] == pytest.approx(row["formula"], rel=1e-5)
        assert np.sign(row["formula"]) == (-1) ** row["n"]


def test_bug_hunt_finds_a_non_converging_scheme():
    r = E.bug_hunt()
    assert r["order_suspect"] < 0.3  # the suspect does not converge
    assert r["order_fd_paper"] > 0.8
    assert r["suspect"][-1] > 10 * r["fd-paper"][-1]
    # the suspect really differs from the paper's scheme as written
    from impactlab.fd import reference_grid

    ref = reference_grid(PRESETS["fig4"], "fd-paper", 0.05, n_steps=60)
    sus = E.suspect_solver(PRESETS["fig4"], 0.05, 3.0)
    assert np.max(np.abs(ref["P0"] - sus["P0"])) > 1e-3


def test_step_for_three_figures():
    r = E.step_for_three_figures("fig4", "fd-improved")
    dt = r["dt"]
    exact = solve_exact(PRESETS["fig4"])
    scale = abs(exact.p0_min.value)
    scale = max(scale, exact.p0_max.value)

    def err(step):
        f = solve_fd(PRESETS["fig4"], "fd-improved", step)
        keep = f.t <= min(f.t_contact, exact.t_contact)
        return np.max(np.abs(f.P0[keep] - exact.P0(f.t[keep]))) / scale

    assert err(dt) < 5e-4
    coarser = [d for d in r["errors"] if d > dt]
    assert coarser and err(min(coarser)) >= 5e-4


def test_axis_labels_are_rebound_times():
    rows = {r["figure"]: r for r in E.axis_labels_vs_rebound()}
    for name in ("fig5", "fig6", "fig7"):
        # the label is the rebound time truncated to two decimals
        assert 0 <= rows[name]["difference"] < 0.011
        fd = solve_fd(PRESETS[name], "fd-hermite", 0.005)
        assert fd.t_contact == pytest.approx(rows[name]["rebound"], abs=1e-5)
    assert abs(rows["fig8b"]["difference"]) > 1.0


def test_lower_acceleration_example():
    r = E.lower_acceleration_example("table2")
    ref = solve_fd(PRESETS["table2"], "fd-hermite", 0.005)
    new = solve_fd(r["params"], "fd-hermite", 0.005)
    assert abs(new.accel_peak.value) < abs(ref.accel_peak.value)
    assert new.p0_min.value < ref.p0_min.value


def test_softer_padding():
    rows = E.softer_padding()
    for row in rows:
        fd = solve_fd(Params(mu=0.5, K=row["K"], zeta=0.1), "fd-hermite", 0.005)
        assert fd.p0_min.value == pytest.approx(row["p0"], rel=1e-4)
        assert abs(fd.accel_peak.value) == pytest.approx(row["accel"], rel=1e-4)
    assert all(a["accel"] > b["accel"] for a, b in zip(rows, rows[1:], strict=False))


def test_consistency():
    r = E.consistency()
    B = 200 * 9.80665e6  # 200 kgf/mm^2 in Pa
    assert r["c_implied"] == pytest.approx(math.sqrt(B / 1020.0), rel=1e-12)
    assert r["m_rod"] == pytest.approx(1020 * 200e-6 * 0.15, rel=1e-12)
    assert r["ratio"] > 9 and r["mu_rod"] < 0.02


def test_cavitation_speed_uses_linearity_in_V():
    for row in E.cavitation_speed("fig4"):
        c, v0 = row["c"], row["v0"]
        sol = solve_exact(PRESETS["fig4"].replace(V=v0 / c))
        p_hat = 1020.0 * c**2 * sol.p0_min.value  # p = B P, B = rho c^2
        assert p_hat == pytest.approx(-101325.0, rel=1e-10)


# ---------------------------------------------------------------------------
# the registry and the chapters
# ---------------------------------------------------------------------------
def _chapter_exercises():
    found = {}
    for path in sorted((ROOT / "book").glob("*.md")):
        text = path.read_text()
        for label in re.findall(r"```\{exercise-start\}[^\n]*\n:label: (\S+)", text):
            found[label] = path.stem
    return found


def test_registry_matches_the_chapters():
    found = _chapter_exercises()
    reg = {row["label"]: row for row in E.exercise_table()}
    assert len(reg) >= 12
    assert found == {k: v["chapter"] for k, v in reg.items()}
    kinds = {row["kind"] for row in reg.values()}
    assert {"derive", "compute", "explore", "critique", "bug hunt"} <= kinds


def test_every_exercise_has_a_gated_folded_solution_that_calls_the_library():
    for path in sorted((ROOT / "book").glob("*.md")):
        text = path.read_text()
        labels = re.findall(r"```\{exercise-start\}[^\n]*\n:label: (\S+)", text)
        for label in labels:
            pattern = r"```\{solution-start\} " + re.escape(label) + r"\n(.*?)```\{solution-end\}"
            m = re.search(pattern, text, re.S)
            assert m, f"{path.name}: no gated solution for {label}"
            body = m.group(1)
            assert ":class: dropdown" in body, label
            assert "impactlab" in body, f"{label}: the answer must be computed by the library"
