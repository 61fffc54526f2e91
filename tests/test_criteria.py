"""Peak g and the Head Injury Criterion (impactlab.criteria).

References are independent of the library's scan: the closed form of a constant
pulse, an analytic-integral search (grid plus scipy optimisation) for a half-sine,
an O(n^2) all-pairs search on scipy's cumulative trapezoid of the exact solution's
acceleration, the impact jump -2 zeta Omega V of the model, and the model's
linearity in V.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, optimize

from impactlab import Params, Scales, preset
from impactlab import criteria as cr
from impactlab.exact import solve_exact
from impactlab.fd import solve_fd

G = 9.80665


# ---------------------------------------------------------------------------
# closed form: a constant pulse
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("A", [20.0, 80.0])
@pytest.mark.parametrize("T", [0.004, 0.010, 0.015, 0.030, 0.050])
@pytest.mark.parametrize("W", [cr.HIC15, cr.HIC36])
def test_constant_pulse_closed_form(A, T, W):
    h = 1e-4  # 10 kHz; W and T are whole multiples
    t = np.arange(round(T / h) + 1) * h
    res = cr.hic_samples(t, np.full(t.size, A), W)
    expected = A**2.5 * min(T, W)
    assert res.value == pytest.approx(expected, rel=1e-9)
    assert res.duration == pytest.approx(min(T, W), rel=1e-9)
    assert res.peak_g == A
    assert res.resolution == pytest.approx(h, rel=1e-9)


def test_constant_deceleration_in_model_units_uses_the_magnitude():
    # u_tt = -0.1 (A/V at V = 1) for 20 time units; scales: 1 time unit = 1 ms,
    # one unit of A/V = c v0 / l = 5000 m/s^2
    sc = Scales(c=150.0, l=0.15, rho=1020.0, v0=5.0)
    t = np.linspace(0.0, 20.0, 2001)
    a = np.full(t.size, -0.1)
    a_g = 0.1 * 150.0 * 5.0 / 0.15 / G
    for W in (cr.HIC15, cr.HIC36):
        res = cr.hic((t, a), sc, W)
        assert res.value == pytest.approx(a_g**2.5 * min(0.020, W), rel=1e-9)
    # the same samples at another V are the same impact at v0 * (1/V) scaling
    res = cr.hic((t, 2 * a), sc, cr.HIC15, V=2.0)
    assert res.value == pytest.approx(a_g**2.5 * 0.015, rel=1e-9)
    assert cr.peak_g((t, a), sc) == pytest.approx((a_g, 0.0), rel=1e-12)


def test_constant_pulse_with_zero_padding():
    # the samples may extend beyond the pulse: the zeros must not help
    h = 1e-4
    t = np.arange(601) * h  # 60 ms
    a = np.where((t >= 0.0199) & (t <= 0.0301), 50.0, 0.0)  # 10 ms plateau + ramps
    res = cr.hic_samples(t, a, cr.HIC36)
    plateau = 50.0**2.5 * 0.010
    # the ramps (one sample each side) can only add a little: bounded by the pulse
    # with its full ramps, a 10.2 ms window of mean <= 50
    assert plateau <= res.value <= 50.0**2.5 * 0.0102
    assert 0.0199 - 1e-12 <= res.t1 and res.t2 <= 0.0301 + 1e-12


# ---------------------------------------------------------------------------
# half-sine: an independent search with the analytic integral
# ---------------------------------------------------------------------------
def _half_sine_reference(A, T, W):
    """max over 0 <= t1 < t2 <= T, t2 - t1 <= W, by grid then L-BFGS-B on (t1, L)."""

    def integral(t1, t2):
        return A * T / math.pi * (math.cos(math.pi * t1 / T) - math.cos(math.pi * t2 / T))

    def neg_hic(x):
        t1, L = x
        t2 = min(t1 + L, T)
        if t2 <= t1:
            return 0.0
        return -(t2 - t1) * (integral(t1, t2) / (t2 - t1)) ** 2.5

    best = (0.0, None)
    Lmax = min(W, T)
    for t1 in np.linspace(0.0, T, 201):
        for L in np.linspace(Lmax / 200, Lmax, 200):
            v = neg_hic((t1, L))
            if v < best[0]:
                best = (v, (t1, L))
    r = optimize.minimize(neg_hic, best[1], method="L-BFGS-B",
                          bounds=[(0.0, T), (1e-9, Lmax)], options={"ftol": 1e-15,
                                                                   "gtol": 1e-12})
    return -min(r.fun, best[0])


@pytest.mark.parametrize("T", [0.006, 0.012, 0.020, 0.045])
@pytest.mark.parametrize("W", [cr.HIC15, cr.HIC36])
def test_half_sine_against_brute_force(T, W):
    A, h = 80.0, 5e-6  # h divides W, so a window of exactly W is on the grid
    t = np.linspace(0.0, T, round(T / h) + 1)
    res = cr.hic_samples(t, A * np.sin(np.pi * t / T), W)
    ref = _half_sine_reference(A, T, W)
    # window ends on the grid and the trapezoid rule: both errors O((h/T)^2) < 1e-6
    assert res.value == pytest.approx(ref, rel=1e-5)
    assert res.duration <= W * (1 + 1e-9)
    # by symmetry the best window is centred on the peak
    assert 0.5 * (res.t1 + res.t2) == pytest.approx(T / 2, abs=2 * h)
    assert res.peak_g == pytest.approx(A, rel=1e-12)
    assert res.t_peak == pytest.approx(T / 2, rel=1e-12)


def test_long_half_sine_uses_the_whole_window():
    T, A = 0.100, 40.0
    t = np.linspace(0.0, T, 2001)
    a = A * np.sin(np.pi * t / T)
    h15 = cr.hic_samples(t, a, cr.HIC15)
    h36 = cr.hic_samples(t, a, cr.HIC36)
    assert h15.duration == pytest.approx(cr.HIC15, rel=1e-9)
    assert h36.duration == pytest.approx(cr.HIC36, rel=1e-9)
    assert h36.value > h15.value


def test_short_pulse_hic15_equals_hic36():
    T = 0.008
    t = np.linspace(0.0, T, 801)
    a = 60.0 * np.sin(np.pi * t / T)
    h15, h36 = cr.hic_samples(t, a, cr.HIC15), cr.hic_samples(t, a, cr.HIC36)
    assert h15.value == h36.value
    assert (h15.t1, h15.t2) == (h36.t1, h36.t2)


# ---------------------------------------------------------------------------
# invariances
# ---------------------------------------------------------------------------
def _pulse():
    t = np.linspace(0.0, 0.040, 801)
    a = 70 * np.sin(np.pi * t / 0.040) ** 3 + 25 * np.sin(7 * np.pi * t / 0.040) ** 2
    return t, a


def test_time_shift_sign_scale_and_reversal():
    t, a = _pulse()
    base = cr.hic_samples(t, a, cr.HIC15)
    shifted = cr.hic_samples(t + 0.5, a, cr.HIC15)
    assert shifted.value == pytest.approx(base.value, rel=1e-9)
    assert shifted.t1 == pytest.approx(base.t1 + 0.5, abs=1e-12)
    assert cr.hic_samples(t, -a, cr.HIC15).value == base.value
    assert cr.hic_samples(t, 2 * a, cr.HIC15).value == pytest.approx(
        2**2.5 * base.value, rel=1e-12)
    rev = cr.hic_samples(t[-1] - t[::-1], a[::-1], cr.HIC15)
    assert rev.value == pytest.approx(base.value, rel=1e-9)


def test_nonuniform_samples_reach_the_same_maximum():
    t, a = _pulse()
    base = cr.hic_samples(t, a, cr.HIC15)
    # add midpoints (linear interpolation, so the same piecewise-linear history)
    tm = 0.5 * (t[:-1] + t[1:])
    t2 = np.sort(np.r_[t, tm[::3]])
    a2 = np.interp(t2, t, a)
    res = cr.hic_samples(t2, a2, cr.HIC15)
    assert res.value >= base.value * (1 - 1e-12)  # more window ends, never lower
    assert res.value == pytest.approx(base.value, rel=1e-3)


def _all_pairs(t, a, W):
    """O(n^2) search with scipy's cumulative trapezoid (same-sign samples only)."""
    C = integrate.cumulative_trapezoid(np.abs(a), t, initial=0.0)
    span = t[None, :] - t[:, None]
    D = C[None, :] - C[:, None]
    ok = (span > 0) & (span <= W * (1 + 1e-9))
    val = np.where(ok, np.abs(D) ** 2.5 / np.where(ok, span, 1.0) ** 1.5, -1.0)
    i, j = np.unravel_index(np.argmax(val), val.shape)
    return val[i, j], t[i], t[j]


@pytest.mark.parametrize("seed", range(8))
def test_random_pulses_against_all_pairs(seed):
    rng = np.random.default_rng(seed)
    n = 700
    t = np.cumsum(rng.uniform(0.2e-4, 1.8e-4, n))  # non-uniform, about 70 ms
    x = (t - t[0]) / (t[-1] - t[0])
    # a broad pulse, a spike at a random place and noise, all >= 0
    a = (60 * np.sin(np.pi * x) ** 2 + 400 * np.exp(-(((x - rng.uniform()) / 0.004) ** 2))
         + rng.uniform(0, 15, n))
    for W in (cr.HIC15, cr.HIC36, 0.002):
        res = cr.hic_samples(t, a, W)
        ref, t1, t2 = _all_pairs(t, a, W)
        assert res.value == pytest.approx(ref, rel=1e-12)
        assert (res.t1, res.t2) == pytest.approx((t1, t2), abs=1e-15)


def test_window_shorter_than_the_samples():
    with pytest.raises(ValueError, match="shorter than every sample spacing"):
        cr.hic_samples([0.0, 0.01, 0.02], [1.0, 1.0, 1.0], 0.005)


def test_sign_change_inside_a_step_is_integrated_as_the_linear_interpolant():
    # a goes from +1 to -1 over one step of 1 ms: |a| integrates to 0.5 ms, not 0
    res = cr.hic_samples([0.0, 0.001], [1.0, -1.0], cr.HIC15)
    assert res.value == pytest.approx(0.001 * 0.5**2.5, rel=1e-12)


# ---------------------------------------------------------------------------
# the model's impacts
# ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def table1():
    return solve_exact(preset("table1"))


def test_exact_against_all_pairs_on_scipy_trapezoid(table1):
    sc = cr.paper_scales()
    h = 0.1
    res = cr.hic(table1, sc, cr.HIC15, dt=h)
    # independent: |a| on a 1000x finer grid, scipy's cumulative trapezoid, every
    # pair of the coarse grid at once
    tf = np.linspace(0.0, table1.t_end, round(table1.t_end / 1e-4) + 1)
    Cf = integrate.cumulative_trapezoid(np.abs(table1.a(tf)), tf, initial=0.0)
    tc = np.r_[np.arange(0.0, table1.t_end, h), table1.t_end]
    Cc = np.interp(tc, tf, Cf)
    ts, ag = sc.time, sc.acceleration / G
    T1, T2 = np.meshgrid(tc * ts, tc * ts, indexing="ij")
    D = (Cc[None, :] - Cc[:, None]) * ts * ag
    span = T2 - T1
    ok = (span > 0) & (span <= 0.015 * (1 + 1e-9))
    val = np.where(ok, np.abs(D) ** 2.5 / np.where(ok, span, 1.0) ** 1.5, 0.0)
    assert res.value == pytest.approx(val.max(), rel=1e-6)
    i, j = np.unravel_index(np.argmax(val), val.shape)
    assert (res.t1, res.t2) == pytest.approx((tc[i] * ts, tc[j] * ts), abs=1e-12)


def test_peak_g_is_the_impact_jump():
    # u_tt(0+) = -2 zeta Omega V (the dashpot on the container alone); for table2
    # it is the largest |u_tt| of the contact
    p = preset("table2")
    sc = cr.paper_scales(v0=4.0)
    jump_g = 2 * p.zeta * math.sqrt(p.K * p.mu) * 150.0 * 4.0 / 0.15 / G
    for sol in (solve_exact(p), solve_fd(p, method="fd-hermite", dt=0.01)):
        res = cr.hic(sol, sc, cr.HIC15)
        assert res.peak_g == pytest.approx(jump_g, rel=1e-10)
        assert res.t_peak == 0.0
        assert cr.peak_g(sol, sc) == pytest.approx((jump_g, 0.0), rel=1e-10)


def test_linearity_in_V_and_v0(table1):
    sc5 = cr.paper_scales(v0=5.0)
    base = cr.hic(table1, sc5, cr.HIC36)
    same = cr.hic(solve_exact(preset("table1", V=5.0 / 150.0)), sc5, cr.HIC36)
    assert same.value == pytest.approx(base.value, rel=1e-9)
    assert same.peak_g == pytest.approx(base.peak_g, rel=1e-9)
    double = cr.hic(table1, cr.paper_scales(v0=10.0), cr.HIC36)
    assert double.value == pytest.approx(2**2.5 * base.value, rel=1e-12)
    assert (double.t1, double.t2) == (base.t1, base.t2)


def test_fd_and_exact_agree(table1):
    sc = cr.paper_scales()
    fd = solve_fd(preset("table1"), method="fd-hermite", dt=0.01)
    for W in (cr.HIC15, cr.HIC36):
        e, f = cr.hic(table1, sc, W), cr.hic(fd, sc, W)
        assert f.value == pytest.approx(e.value, rel=1e-4)
        assert f.t1 == pytest.approx(e.t1, abs=2e-5)
        coarse = cr.hic(fd, sc, W, end_step=0.1)
        assert coarse.resolution == pytest.approx(1e-4, rel=1e-9)
        assert coarse.value <= f.value * (1 + 1e-12)
        assert coarse.value == pytest.approx(f.value, rel=1e-3)


def test_window_limits_on_the_model(table1):
    sc = cr.paper_scales()
    h15, h36 = cr.hic(table1, sc, cr.HIC15), cr.hic(table1, sc, cr.HIC36)
    assert h15.duration <= 0.015 * (1 + 1e-9)
    assert h36.duration <= 0.036 * (1 + 1e-9)
    assert h36.value >= h15.value
    assert 0.0 <= h15.t1 < h15.t2 <= table1.t_contact * sc.time * (1 + 1e-12)


def test_impact_criteria_record(table1):
    sc = cr.paper_scales()
    r = cr.impact_criteria(table1, sc)
    assert r["p0_min_kPa"] == pytest.approx(table1.p0_min.value * 1020 * 150 * 5 / 1e3,
                                            rel=1e-12)
    assert r["contact"] == pytest.approx(table1.t_contact * 1e-3, rel=1e-12)
    assert r["hic15"].window == cr.HIC15 and r["hic36"].window == cr.HIC36


def test_match_parameter_finds_equal_peak_g():
    # the peak is the jump 2 zeta sqrt(K mu) V: at mu = 5 it equals table1's
    # (mu = 0.5, K = 0.01) at K = 0.001
    sc = cr.paper_scales()
    target = cr.peak_g(solve_fd(preset("table1"), method="fd-hermite", dt=0.02), sc)[0]

    def measure(p):
        return cr.peak_g(solve_fd(p, method="fd-hermite", dt=0.02, t_end=0.02), sc)[0]

    q = cr.match_parameter(Params(mu=5.0, K=0.01, zeta=0.5), "K", (1e-4, 0.01), target,
                           measure, xtol=1e-12)
    assert q.K == pytest.approx(0.001, rel=1e-8)
    assert (q.mu, q.zeta) == (5.0, 0.5)


def test_match_parameter_simple_function():
    q = cr.match_parameter(Params(mu=1.0, K=0.01, zeta=0.1), "zeta", (0.0, 2.0), 0.25,
                           lambda p: p.zeta**2)
    assert q.zeta == pytest.approx(0.5, rel=1e-8)


# ---------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("window", [0.0, -0.015, math.nan, math.inf, 2.0, "15ms", True])
def test_bad_window(window):
    with pytest.raises(ValueError, match="window"):
        cr.hic_samples([0.0, 0.001], [1.0, 1.0], window)


@pytest.mark.parametrize("t, a, word", [
    ([0.0, 0.001, 0.002], [1.0, 1.0], "same length"),
    ([0.0, 0.002, 0.001], [1.0, 1.0, 1.0], "increasing"),
    ([0.0, 0.0, 0.001], [1.0, 1.0, 1.0], "increasing"),
    ([0.0], [1.0], "at least 2"),
    ([0.0, 0.001], [1.0, math.nan], "finite"),
    ([[0.0, 0.001]], [[1.0, 1.0]], "one-dimensional"),
])
def test_bad_samples(t, a, word):
    with pytest.raises(ValueError, match=word):
        cr.hic_samples(t, a)


def test_bad_sources_and_scales(table1):
    sc = cr.paper_scales()
    with pytest.raises(ValueError, match="scales"):
        cr.hic(table1, {"c": 150.0})
    with pytest.raises(ValueError, match="source"):
        cr.hic("table1", sc)
    with pytest.raises(ValueError, match="V"):
        cr.hic(([0.0, 1.0], [1.0, 1.0]), sc, V=0.0)
    with pytest.raises(ValueError, match="dt"):
        cr.hic(table1, sc, dt=0.0)
    fd = solve_fd(preset("table1"), method="fd-hermite", dt=0.01)
    with pytest.raises(ValueError, match="end_step"):
        cr.hic(fd, sc, end_step=0.015)
    with pytest.raises(ValueError, match="source"):
        cr.impact_criteria(([0.0, 1.0], [1.0, 1.0]), sc)


def test_unfinished_contact_is_an_error():
    sc = cr.paper_scales()
    short_fd = solve_fd(preset("table1"), method="fd-hermite", dt=0.01, max_time=5.0)
    with pytest.raises(ValueError, match="max_time"):
        cr.hic(short_fd, sc)
    short_exact = solve_exact(preset("table1"), t_max=5.0)
    with pytest.raises(ValueError, match="t_max"):
        cr.hic(short_exact, sc)


def test_match_parameter_bad_input():
    p = Params(mu=1.0, K=0.01, zeta=0.1)
    with pytest.raises(ValueError, match="vary"):
        cr.match_parameter(p, "V", (0.1, 1.0), 1.0, lambda q: q.V)
    with pytest.raises(ValueError, match="bracket"):
        cr.match_parameter(p, "zeta", (1.0, 0.5), 1.0, lambda q: q.zeta)
    with pytest.raises(ValueError, match="same sign"):
        cr.match_parameter(p, "zeta", (0.0, 0.5), 1.0, lambda q: q.zeta)


# ---------------------------------------------------------------------------
# studies
# ---------------------------------------------------------------------------
def _rec(h15, p, **kw):
    res = cr.HICResult(value=h15, t1=0.0, t2=0.01, window=cr.HIC15, peak_g=1.0, t_peak=0.0,
                       resolution=1e-4)
    return {"hic15": res, "hic36": res, "peak_g": 1.0, "p0_min_kPa": p, "ended": True, **kw}


def test_widest_pressure_pair_on_hand_made_records():
    recs = [_rec(100.0, -30.0), _rec(110.0, -90.0), _rec(300.0, -400.0),
            {"ended": False}, _rec(121.0, -10.0)]
    # pairs within 1.25: (0,1) ratio 3, (1,4) 9, (0,4) 3; 2 has no partner
    i, j, pr, hr = cr.widest_pressure_pair(recs, "hic15", factor=1.25)
    assert (i, j) == (1, 4)
    assert pr == pytest.approx(9.0) and hr == pytest.approx(1.1)
    with pytest.raises(ValueError, match="factor"):
        cr.widest_pressure_pair(recs, "hic15", factor=1.0)
    with pytest.raises(ValueError, match="no two impacts"):
        cr.widest_pressure_pair([_rec(1.0, -1.0), _rec(10.0, -2.0)], factor=1.5)
    with pytest.raises(ValueError, match="key"):
        cr.widest_pressure_pair(recs, "hic")


def test_speed_for_hic_reaches_the_target_when_solved_at_that_speed(table1):
    base = cr.hic(table1, cr.paper_scales(v0=5.0)).value
    v = cr.speed_for_hic(base, 5.0, 700.0)
    again = cr.hic(solve_exact(preset("table1", V=v / 150.0)), cr.paper_scales(v0=v))
    assert again.value == pytest.approx(700.0, rel=1e-9)
    with pytest.raises(ValueError, match="target"):
        cr.speed_for_hic(base, 5.0, 0.0)


def test_equal_hic_partner_has_the_same_hic():
    sc = cr.paper_scales()
    base = preset("table2")
    q = cr.equal_criterion_partner(base, Params(mu=0.5, K=0.01, zeta=0.5), "K", (0.01, 0.05),
                                   sc, "hic15", solver="fd-hermite", dt=0.02)
    assert 0.01 < q.K < 0.05 and (q.mu, q.zeta) == (0.5, 0.5)
    h_base = cr.hic(solve_fd(base, method="fd-hermite", dt=0.02), sc).value
    h_q = cr.hic(solve_fd(q, method="fd-hermite", dt=0.02), sc).value
    assert h_q == pytest.approx(h_base, rel=1e-6)
    with pytest.raises(ValueError, match="criterion"):
        cr.criterion_measure("HIC", sc)
    with pytest.raises(ValueError, match="solver"):
        cr.criterion_measure("hic15", sc, solver="rk4")


def test_survey_marks_unfinished_contacts():
    sc = cr.paper_scales()
    recs = cr.survey([preset("table1"), Params(mu=0.5, K=1e-4, zeta=2.0)], sc, max_time=100.0)
    assert recs[0]["ended"] and not recs[1]["ended"]
    assert set(recs[1]) == {"mu", "K", "zeta", "V", "ended"}
    assert recs[0]["hic15"].resolution == pytest.approx(2e-5, rel=1e-9)  # every step


def test_survey_end_step_keeps_whole_windows():
    sc = cr.paper_scales()
    short = solve_fd(preset("table1"), method="fd-hermite", dt=0.02)
    assert cr.survey_end_step(short, sc) == 0.02
    long = solve_fd(Params(mu=0.05, K=1e-4, zeta=0.5), method="fd-hermite", dt=0.02)
    step = cr.survey_end_step(long, sc, max_ends=4000)
    k = round(step / 0.02)
    assert k * 0.02 == pytest.approx(step, rel=1e-12)
    assert long.t_contact / step <= 4000
    assert 750 % k == 0 and 1800 % k == 0  # 15 and 36 ms are whole numbers of ends
