r"""The exact solution, traversal by traversal, evaluated with mpmath.

The Laplace transform (see :mod:`impactlab.laplace` for the sympy derivation)
gives, with :math:`q = e^{-s}` and :math:`\tanh(s/2) = (1-q)/(1+q)`,

.. math::

    A(s) = -\frac{V N(s)}{E_+(s)}\Big[1 + \sum_{n\ge1} (-1)^n q^n
           \Big(\frac{E_-}{E_+}\Big)^{n-1}\frac{-4\mu s}{E_+}\Big],
    \qquad E_\pm = s^2 + 2(\zeta\Omega \pm \mu)s + \Omega^2,\ N = 2\zeta\Omega s + \Omega^2,

one rational term per traversal, switched on at :math:`t = n`. In the time
domain the same expansion is the *traversal recursion* (characteristics at the
contrecoup wall, MODEL.md): with :math:`g = u_t + P(0,t)` and :math:`g(t) = V`
for :math:`t < 0`,

.. math::

    u_{tt} + 2(\zeta\Omega+\mu)u_t + \Omega^2 u = 2\mu\, g(t-1), \qquad
    g(t) = 2u_t(t) - g(t-1),

(eq. (9) with :math:`P(0,t) + P(0,t-1) = u_t(t) - u_t(t-1)`), and the field is
:math:`P(x,t) = [g(t-x) - g(t-1+x)]/2`. On the n-th traversal the forcing is the
previous traversal's :math:`g`, so each traversal is an entire function of the
local time :math:`\tau = t - n`; the solution is continuous in :math:`u, u_t`
at every :math:`t = n` and has a kink (a jump in a derivative) there.

Evaluation
----------
The closed form of each traversal, a sum of polynomials times exponentials in
the roots of :math:`E_+`, cancels catastrophically: tens of digits by 100
traversals, and without bound near a double root of :math:`E_+`. Instead each
traversal is represented by its Taylor series in local time, i.e. by the
expansion of the traversal's Laplace-domain term in powers of :math:`1/s`
(:math:`\mathcal{L}[f] = \sum_k f^{(k)}(0)/s^{k+1}`). The unit interval is cut
into ``J`` pieces of length ``h`` with :math:`\rho h \le 2`, :math:`\rho` the
largest root modulus of :math:`E_+`, so no piece's series cancels by more than
a factor :math:`e^2`; the series on piece j of traversal n is forced by the
series of ``g`` on piece j of traversal n-1, and its coefficients follow from the
ODE by the exact recurrence

.. math::

    (k+2)(k+1)c_{k+2} = 2\mu G_k - 2(\zeta\Omega+\mu)(k+1)c_{k+1} - \Omega^2 c_k .

Nothing here depends on the roots of :math:`E_+` being distinct, so a double
root costs nothing.

Accuracy contract
-----------------
Every quantity (u, u_t, u_tt, P(0,t), P(x,t)) is returned with at least 12
correct significant digits relative to the largest magnitude that quantity
reaches during the contact (up to ``t_end``), including parameters at or near a
double root of :math:`E_+`, whatever the number of traversals, *whenever a
solution is returned*: ``error_estimate`` is checked against
:math:`10^{-12}` and a ``ValueError`` is raised instead of a solution that
could not keep the contract. The estimate has two parts:

* ``build_error``: the series are built in mpmath at a working precision
  ``dps`` with truncation below :math:`10^{-dps}`, and then built again at
  ``dps + 15`` digits with 10 more terms; the largest difference between the
  two at the piece ends (relative to each quantity's scale). If it exceeds
  :math:`10^{-14}` the precision is raised (at most to ``dps = 100``) and the
  check repeated.
* ``float_error``: the float64 evaluation. The coefficients kept come from the
  more precise build, each rounded once (P0 = v - G is subtracted before
  rounding); evaluating a piece's series by Horner's rule then errs by about
  eps times the sum of its |coefficients|, which is largest for u_tt and
  P(0,t) (up to about 1e-13 of scale for mu = 10 in the slider box). At the
  piece ends, where the high-precision u, u_t, g are known, the measured error
  counts too.

Inside the slider box (0.05 <= mu <= 10, 1e-4 <= K <= 1, 0 <= zeta <= 2) the
largest estimate measured is 1.3e-13 (mu = 10, K = 1e-4, zeta = 2; the presets
1e-14 to 1.1e-13): the contract holds there with a margin of about 8, and
wherever else the build does not refuse. Where the 12 digits cannot be
verified (the float64 error grows with the size of the coefficients relative to
the quantity's scale, e.g. for extreme K) the solution is refused, not returned.

Work and memory
---------------
Only what evaluation needs is kept: the float64 coefficients of every piece
(u, u_t, g, P(0,t); u_tt from u_t), the pieces' end values for the comparison
of the two builds (freed afterwards), and the high-precision series of the
piece where the contact ends. While building, only the previous traversal's
high-precision series of g (the forcing of the next traversal) is held. The
high-precision series of any other piece (:meth:`ExactSolution.evaluate_mp`,
:meth:`ExactSolution.P_mp`) is rebuilt on demand by replaying the build up to
it. The number of pieces grows with the number of traversals and with mu (the
arrival ringing, see :func:`impactlab.fd.hermite_mesh`); a build is limited
to :data:`MAX_PIECES` pieces (about 10 s and 300 MB on the development
machine) inside the slider box, :data:`MAX_PIECES_OUTSIDE` (about 2 s) outside
it. The work is estimated before building (the rebound time from a
coarse ``fd-improved`` solve, and the pieces per traversal) and checked while
building; a case beyond the limit raises :class:`WorkLimitError` (a
``ValueError``) at once, with the advice to use ``fd-hermite``. In the slider
box that happens only for the longest contacts (for example mu = 0.05,
K = 1e-4, zeta = 2, which rebounds at t = 32,760, past the time limit).
"""

from __future__ import annotations

import math
from array import array
from dataclasses import dataclass
from functools import cached_property

import gmpy2
import mpmath
import numpy as np

from .params import DEFAULT_T_MAX, Params, check_real, in_slider_box

__all__ = ["ExactSolution", "Extremum", "ContactNotEndedError", "WorkLimitError", "solve_exact",
           "QUANTITIES", "MAX_PIECES", "MAX_PIECES_OUTSIDE", "DPS_RANGE"]

QUANTITIES = ("u", "v", "a", "P0", "g")
_CONTRACT_DIGITS = 12
_VERIFY_TOL = 1e-14
_RHO_H = 2.0
#: The work limit of the exact method: at most this many series pieces per build.
#: A build costs about 0.2 ms and 6 kB per piece on the development machine
#: (both builds, float64 coefficients kept), so the limit bounds a solve by about
#: 10 s and 300 MB (``benchmarks/bench_limits.py``). Beyond it use ``fd-hermite``.
MAX_PIECES = 40_000
#: The work limit outside the slider box (:data:`impactlab.params.SLIDER_BOX`):
#: about 2 s, so that any accepted parameters solve or fail within 2 s.
MAX_PIECES_OUTSIDE = 5_000
#: Supported working precisions (decimal digits).
DPS_RANGE = (15, 100)
#: Factor of eps * sum|c_k| in the float64 evaluation error estimate.
FLOAT_FACTOR = 1.0


class ContactNotEndedError(RuntimeError):
    """The contact did not end before the time limit ``t_max``."""


@dataclass(frozen=True)
class Extremum:
    """A time and the value of a quantity there."""

    t: float
    value: float


def _rho(params: Params) -> float:
    """Largest modulus of a root of E+(s) = s^2 + 2(zeta Omega + mu) s + Omega^2."""
    beta, om2 = params.beta, params.Omega2
    disc = beta * beta - om2
    if disc <= 0:
        return math.sqrt(om2)
    return beta + math.sqrt(disc)


def _n_terms(rho_h: float, dps: int) -> int:
    """Smallest N with (rho h)^N / N! below 10^-(dps+2), plus a margin."""
    x = max(rho_h, 1e-3)
    log_tol = -(dps + 2) * math.log(10.0)
    n = 1
    while n * math.log(x) - math.lgamma(n + 1) > log_tol:
        n += 1
    return n + 6


def default_t_max(params: Params) -> float:
    """The default time limit, :data:`impactlab.DEFAULT_T_MAX` for every parameter set
    (the rule is in :mod:`impactlab.params`); ``params`` is accepted for the interface."""
    if not isinstance(params, Params):
        raise ValueError(f"params must be an impactlab.Params, got {type(params).__name__}")
    return DEFAULT_T_MAX


def _halves(c: list) -> tuple[list, list]:
    """Series of p(w/2) and p(1/2 + w/2) for p(z) = sum c_k z^k (a Taylor shift)."""
    n = len(c)
    left = [c[k] / 2**k for k in range(n)]
    e = list(c)
    for i in range(n - 1):
        for k in range(n - 2, i - 1, -1):
            e[k] = e[k] + e[k + 1] / 2
    right = [e[k] / 2**k for k in range(n)]
    return left, right


class WorkLimitError(ValueError):
    """The exact method would need more series pieces than :data:`MAX_PIECES`."""


class _Build:
    """One high-precision build of the piecewise Taylor series.

    Traversal n is cut into pieces; a piece whose series would need more than
    ``N`` terms, or would cancel (sum of |terms| of u_t or g above 4 V), is
    halved, and the finer cut is kept for every later traversal (the fast
    oscillation just after each t = n grows with n). The forcing of a halved
    piece is the previous traversal's series of g re-expanded on the half.
    With ``replay`` (the cuts of an earlier build) the same cut is used and no
    piece is halved. The recurrence runs in gmpy2 (MPFR) numbers, the
    arithmetic mpmath itself uses underneath, at ``dps`` decimal digits.

    Memory: only the previous traversal's series of g (the forcing of the next)
    is held in high precision while building. Each piece keeps its end values
    (u, v, g) in high precision (for the comparison of two builds) and, with
    ``keep_float``, the float64 series (in z = (t - t0)/w on [0, 1]) of u,
    v = u_t, g and P0 = v - G (G = g(t - 1) the forcing, subtracted before
    rounding); a = dv/dt follows.
    The high-precision series of a piece is kept only for the piece where the
    contact ends and for the pieces listed in ``keep_mp`` (a replay then stops
    after the last of them).

    ``cross_from``: look for the end of contact only from this piece on (a replay
    after a build that found it there, or found none).

    Work: at most ``max_pieces`` pieces; the build raises :class:`WorkLimitError`
    as soon as the pieces built so far, plus the current traversal's count for
    each traversal still to go up to ``t_work`` (moved 25 % further each time it
    is passed without an end, up to ``t_max``), exceed it.
    """

    MAX_HALVINGS = 30

    def __init__(self, params: Params, J: int, N: int, dps: int, t_max: float, end: str,
                 stop: bool, replay: list | None = None, keep_float: bool = False,
                 keep_mp=(), max_pieces: int | None = None, t_work: float | None = None,
                 cross_from: int | None = None):
        self.J, self.N, self.dps, self.end = J, N, dps, end
        self.bits = int(dps * 3.3219280948873626) + 8
        self.cuts, self.t0, self.widths, self.ends = [], [], [], []
        self.rows = {q: array("d") for q in ("u", "v", "g", "P0")} if keep_float else None
        self.mp = {}
        keep_mp = set(keep_mp)
        last_mp = max(keep_mp) if keep_mp else None
        self.t_cross = None
        with gmpy2.context(precision=self.bits):
            mpfr = gmpy2.mpfr
            mu, V = mpfr(params.mu), mpfr(params.V)
            om2 = mpfr(params.K) * mu
            zom = mpfr(params.zeta) * gmpy2.sqrt(om2)
            self._consts = (mu, zom + mu, om2, V)
            self.wall = (float(om2), float(2 * zom))
            self._fac = {}
            self.tol = mpfr(10) ** (-dps)
            H = 1.0 / J
            cut = [(j * H, H) for j in range(J)]
            g_prev = [[V] + [mpfr(0)] * (N - 1) for _ in cut]
            u0, v0 = mpfr(0), V
            n_max = int(math.ceil(t_max)) if replay is None else len(replay)
            n_work = n_max if t_work is None else min(n_max, int(math.ceil(t_work)))
            for n in range(n_max):
                work = list(zip(cut, g_prev, strict=True))[::-1]
                target = None if replay is None else replay[n][::-1]
                cut, g_prev = [], []
                while work and (target is None or target):
                    (off, w), G = work.pop()
                    if target is not None and w != target[-1][1]:
                        res = None
                    else:
                        res = self._piece(w, G, u0, v0, check=target is None)
                    if res is None:
                        if w < H / 2**self.MAX_HALVINGS:
                            raise ValueError("exact series did not converge (a piece was "
                                             "halved 30 times); use the fd-hermite method")
                        gl, gr = _halves(G)
                        work += [((off + w / 2, w / 2), gr), ((off, w / 2), gl)]
                        continue
                    if target is not None:
                        target.pop()
                    p = len(self.t0)
                    u0, v0 = gmpy2.fsum(res["u"]), gmpy2.fsum(res["v"])
                    self.t0.append(n + off)
                    self.widths.append(w)
                    self.ends.append((u0, v0, gmpy2.fsum(res["g"])))
                    if keep_float:
                        for q in ("u", "v", "g"):
                            self.rows[q].extend(map(float, res[q]))
                        # P0 = v - G: subtracted in high precision, then rounded
                        self.rows["P0"].extend(float(x - y)
                                               for x, y in zip(res["v"], G, strict=True))
                    if p in keep_mp:
                        self.mp[p] = res
                    cut.append((off, w))
                    g_prev.append(res["g"])
                    if self.t_cross is None and (cross_from is None or p >= cross_from):
                        self._check_end(p, res)
                        if self.t_cross is not None:
                            self.mp[p] = res
                            if stop and replay is None:
                                self.cuts.append(cut)
                                return
                    if last_mp is not None and p >= last_mp:
                        return
                    if max_pieces is not None and len(self.t0) > max_pieces:
                        raise WorkLimitError(n + off)
                self.cuts.append(cut)
                if max_pieces is not None:
                    if n + 1 >= n_work:  # past the estimated end: look further ahead
                        n_work = min(n_max, int(1.25 * n_work) + 5)
                    if len(self.t0) + len(cut) * (n_work - n - 1) > max_pieces:
                        raise WorkLimitError(n + 1)

    def _factors(self, w):
        f = self._fac.get(w)
        if f is None:
            mu, beta, om2, _ = self._consts
            h = gmpy2.mpfr(w)
            den = [gmpy2.mpfr((k + 2) * (k + 1)) for k in range(self.N - 2)]
            f = (
                h,
                [2 * mu * h * h / d for d in den],
                [2 * beta * h * (k + 1) / d for k, d in enumerate(den)],
                [om2 * h * h / d for d in den],
                [gmpy2.mpfr(k + 1) / h for k in range(self.N)],
            )
            self._fac[w] = f
        return f

    def _piece(self, w, G, u0, v0, check=True):
        """Series of one piece of width w forced by G from the state (u0, v0), or None
        if the piece must be halved. Scaled recurrence for C_k = c_k w^k (module doc)."""
        N = self.N
        h, f_g, f_1, f_0, kh = self._factors(w)
        V = self._consts[3]
        C = [u0, v0 * h] + [u0] * (N - 2)
        for k in range(N - 2):
            C[k + 2] = f_g[k] * G[k] - f_1[k] * C[k + 1] - f_0[k] * C[k]
        D = [kh[k] * C[k + 1] for k in range(N - 1)]
        D.append(D[0] * 0)
        g = [2 * d - gk for d, gk in zip(D, G, strict=True)]
        if check:
            tol = self.tol
            if (abs(g[-1]) + abs(g[-2]) + abs(g[-3]) > tol * V
                    or abs(C[-1]) + abs(C[-2]) > tol * (abs(u0) + V)
                    or gmpy2.fsum(map(abs, g)) > 4 * V or gmpy2.fsum(map(abs, D)) > 4 * V):
                return None
        return {"u": C, "v": D, "g": g, "G": G}

    def _check_end(self, p, piece):
        """Look for the end of contact (first sign change of u, or of the wall force)
        inside piece p. A piece whose end function f has f(0) > sum_k>=1 |f_k| cannot
        reach zero; otherwise the real roots of its series on (0, 1] are examined."""
        cu = np.array([float(c) for c in piece["u"]])
        if self.end == "wall_force":
            cv = np.array([float(c) for c in piece["v"]])
            f = self.wall[0] * cu + self.wall[1] * cv
        else:
            f = cu
        if f[0] > np.sum(np.abs(f[1:])):
            return
        # drop the high-order coefficients too small to matter on [0, 1] (they would
        # only put overflowing roots far outside it into the companion matrix)
        nz = np.nonzero(np.abs(f) > 1e-30 * np.max(np.abs(f)))[0]
        roots = []
        if nz.size > 1:
            with np.errstate(all="ignore"):
                try:
                    roots = np.polynomial.polynomial.polyroots(f[: nz[-1] + 1])
                except np.linalg.LinAlgError:  # fall back to the sample points alone
                    roots = np.linspace(0.0, 1.0, 257)[1:]
        zs = sorted(float(r.real) for r in np.atleast_1d(roots)
                    if np.isfinite(r) and abs(r.imag) < 1e-8 and 1e-12 < r.real <= 1.0 + 1e-12)
        zs.append(1.0)
        prev = 1e-12 if p == 0 else 0.0
        for z in zs:
            z = min(z, 1.0)
            for zz in (z - 1e-9, z, min(z + 1e-9, 1.0)):
                if zz > prev and np.polynomial.polynomial.polyval(zz, f) <= 0:
                    lo = prev
                    if np.polynomial.polynomial.polyval(lo, f) > 0:
                        self.t_cross = (p, lo, zz)
                        return
            prev = z

    @cached_property
    def coef(self) -> dict:
        """float64 coefficient arrays (pieces x terms) of u, v, a, P0 and g."""
        c = {q: np.frombuffer(rows, dtype=float).reshape(-1, self.N).copy()
             for q, rows in self.rows.items()}
        self.rows = None  # the lists are no longer needed
        w = np.asarray(self.widths)[:, None]
        k = np.arange(1, self.N)
        a = np.zeros_like(c["v"])
        a[:, :-1] = c["v"][:, 1:] * k / w
        return {"u": c["u"], "v": c["v"], "a": a, "P0": c["P0"], "g": c["g"]}


def _mp_series(pc: dict, width: float, bits: int, q: str) -> list:
    """A piece's series of q (u, v, a, P0, g; 'd'+q for the z-derivative) as mpf,
    from its high-precision series ``pc`` (a :class:`_Build` piece)."""
    with gmpy2.context(precision=bits):
        deriv = q.startswith("d")
        q = q[1:] if deriv else q
        if q == "a":
            w = gmpy2.mpfr(width)
            c = [(k + 1) * x / w for k, x in enumerate(pc["v"][1:])]
        elif q == "P0":
            c = [x - y for x, y in zip(pc["v"], pc["G"], strict=True)]
        else:
            c = pc[q]
        if deriv:
            c = [(k + 1) * x for k, x in enumerate(c[1:])]
        return [_to_mp(x) for x in c]


def _horner(c, idx, z):
    acc = c[idx, -1].copy()
    for k in range(c.shape[1] - 2, -1, -1):
        acc = acc * z + c[idx, k]
    return acc


def _to_mp(x) -> mpmath.mpf:
    man, exp = x.as_mantissa_exp()
    return mpmath.mpf((int(man), int(exp)))


class ExactSolution:
    """The exact solution of eqs (6)-(9) through the end of contact.

    Parameters
    ----------
    params : Params or str
        The dimensionless parameter set, or a preset name (``"fig4"``).
    t_max : float, optional
        Time limit, ``0 < t_max <= 1e5``. Default :data:`impactlab.DEFAULT_T_MAX`
        (6000, the same for every method). If the contact has not ended by
        then, ``contact_ended`` is False and ``t_end = t_max``.
    end : {"rebound", "wall_force"}
        The end-of-contact criterion: ``"rebound"`` (the paper's: u returns to
        0) or ``"wall_force"`` (k u + d u_t, i.e. Omega^2 u + 2 zeta Omega u_t,
        falls to 0).
    stop_at_end : bool
        Stop building at the end of contact (default). With False the solution
        is continued (as mathematics, not physics) to ``t_max``.
    dps : int, optional
        Starting working precision in decimal digits, an integer
        ``15 <= dps <= 100`` (default 20); raised automatically (up to 100)
        until the build is verified.

    Notes
    -----
    See the module docstring for the method and the accuracy contract.
    ``error_estimate`` is the larger of ``build_error``, the measured
    disagreement between two builds at different precision, and
    ``float_error``, the estimated error of the float64 evaluation, both
    relative to each quantity's largest magnitude (module docstring). The
    extremes (``p0_min``, ``accel_peak``, ``summary()``) are over the contact,
    also when it is continued past its end.

    Raises
    ------
    ValueError
        For a bad option; :class:`WorkLimitError` (a ValueError) when the case
        needs more than :data:`MAX_PIECES` series pieces; a ValueError when the
        contract cannot be verified.
    """

    def __init__(self, params: Params, *, t_max=None, end="rebound", stop_at_end=True, dps=None):
        if isinstance(params, str):
            from .presets import preset

            params = preset(params)
        if not isinstance(params, Params):
            raise ValueError("params must be an impactlab.Params or a preset name, got "
                             f"{type(params).__name__}")
        if end not in ("rebound", "wall_force"):
            raise ValueError(f"end must be 'rebound' or 'wall_force', got {end!r}")
        if stop_at_end not in (True, False):
            raise ValueError(f"stop_at_end must be True or False, got {stop_at_end!r}")
        if t_max is None:
            t_max = default_t_max(params)
        t_max = check_real("t_max", t_max, low=0.0, high=1e5, allowed="0 < t_max <= 1e5")
        allowed = f"an integer, {DPS_RANGE[0]} <= dps <= {DPS_RANGE[1]}"
        if dps is None:
            dps = 20
        else:
            x = check_real("dps", dps, low=DPS_RANGE[0], low_open=False, high=DPS_RANGE[1],
                           allowed=allowed)
            if x != int(x):
                raise ValueError(f"dps must be {allowed}, got {dps!r}")
            dps = int(x)
        self.params, self.end, self.t_max = params, end, t_max
        rho = _rho(params)
        J = max(1, math.ceil(rho / _RHO_H))
        t_work = t_max
        if stop_at_end:
            from .fd.solve import estimate_end

            t_est = estimate_end(params, t_max)
            if t_est is not None:
                t_work = min(t_max, 1.02 * t_est + 2.0)
        self.max_pieces = MAX_PIECES if in_slider_box(params) else MAX_PIECES_OUTSIDE
        if J * math.ceil(t_work) > self.max_pieces:
            raise self._work_error(J * math.ceil(t_work), t_work, None)
        while True:
            N = _n_terms(rho / J, dps)
            try:
                lo = _Build(params, J, N, dps, t_max, end, stop_at_end,
                            max_pieces=self.max_pieces, t_work=t_work)
            except WorkLimitError as exc:
                raise self._work_error(None, t_work, float(exc.args[0])) from None
            # the end of contact was found by the first build: look for it from there
            cross_from = len(lo.t0) if lo.t_cross is None else lo.t_cross[0]
            hi = _Build(params, J, N + 10, dps + 15, t_max, end, stop_at_end, replay=lo.cuts,
                        keep_float=True, cross_from=cross_from)
            err = self._compare(lo, hi)
            if err <= _VERIFY_TOL or dps + 15 > DPS_RANGE[1]:
                break
            dps += 15
        if err > _VERIFY_TOL:
            raise ValueError(f"exact solution did not verify at dps = {dps} (the most is "
                             f"{DPS_RANGE[1]}): error estimate {err:.2e}; use the fd-hermite "
                             f"method")
        self.build_error = err
        self.dps = hi.dps
        self._build = hi
        self._replay = (params, J, hi.N, hi.dps, t_max, end, stop_at_end, lo.cuts)
        self._mp_cache = {}
        del lo
        self.J, self.N = J, hi.N
        self._finish(hi, stop_at_end)
        self.float_error = self._float_error()
        self.error_estimate = max(self.build_error, self.float_error)
        if self.error_estimate > 10.0 ** -_CONTRACT_DIGITS:
            raise ValueError(
                f"exact solution: the error estimate {self.error_estimate:.1e} exceeds "
                f"1e-{_CONTRACT_DIGITS} of scale, so the {_CONTRACT_DIGITS}-digit contract would "
                f"not hold for mu={params.mu:g}, K={params.K:g}, zeta={params.zeta:g}; use the "
                f"fd-hermite method"
            )

    def _work_error(self, needed, t_work, t_reached) -> WorkLimitError:
        p = self.params
        lim = self.max_pieces
        if needed is None:
            what = f"more than {lim:,} series pieces (reached by t = {t_reached:.6g})"
        else:
            amount = f"{needed:,}" if needed < 1e7 else f"{needed:.3g}"
            what = f"about {amount} series pieces"
        where = ("about 10 s, 300 MB" if lim == MAX_PIECES
                 else "about 2 s outside the slider box 0.05 <= mu <= 10, 1e-4 <= K <= 1, "
                 "0 <= zeta <= 2")
        return WorkLimitError(
            f"exact method: mu={p.mu:g}, K={p.K:g}, zeta={p.zeta:g} need {what} to reach "
            f"t = {t_work:.6g}; its work limit is {lim:,} pieces ({where}): use the "
            f"fd-hermite method, or a shorter time limit"
        )

    @staticmethod
    def _compare(lo: _Build, hi: _Build) -> float:
        """Largest difference of u, v and g at the piece ends between two builds on
        the same cut, relative to each quantity's largest magnitude there."""
        if len(lo.ends) != len(hi.ends):
            return math.inf
        err = 0.0
        with gmpy2.context(precision=hi.bits):
            for i in range(3):
                y = [e[i] for e in hi.ends]
                scale = max(abs(c) for c in y)
                diff = max(abs(e[i] - c) for e, c in zip(lo.ends, y, strict=True))
                err = max(err, float(diff / scale))
        return err

    def _float_error(self) -> float:
        """Estimated error of the float64 evaluation, relative to each quantity's scale.

        Per quantity and piece, ``FLOAT_FACTOR * eps * sum_k |c_k|``: the rounding of
        the coefficients to float64 (at most eps/2 each) and the roundings of
        Horner's rule on z in [0, 1], whose sum is bounded by the same sum of
        |c_k| times a factor that grows with the number of terms
        (``tests/test_exact.py`` checks the estimate against mpmath evaluations).
        The scale is the largest |value| at a piece start. At the piece ends, where
        the high-precision values are known, the measured error of u, v and g is
        taken too if larger.
        """
        eps = np.finfo(float).eps
        err = 0.0
        last = int(np.searchsorted(self._t0, self.t_end, side="right"))
        ends = self._build.ends
        for q, c in self._coef.items():
            c = c[:last]
            scale = np.max(np.abs(c[:, 0]))
            if q in ("u", "v", "g"):
                i = ("u", "v", "g").index(q)
                exact_end = np.array([float(e[i]) for e in ends[:last]])
                scale = max(scale, np.max(np.abs(exact_end)))
                measured = np.max(np.abs(_horner(c, np.arange(last), np.ones(last)) - exact_end))
                err = max(err, measured / scale)
            if scale > 0:
                err = max(err, FLOAT_FACTOR * eps * float(np.max(np.sum(np.abs(c), axis=1)))
                          / scale)
        self._build.ends = None  # not needed any more
        return float(err)

    def _finish(self, b: _Build, stop_at_end: bool):
        self._t0 = np.array(b.t0)
        self._w = np.array(b.widths)
        self._coef = b.coef
        t_built = float(self._t0[-1] + self._w[-1])
        if b.t_cross is not None:
            p, z0, z1 = b.t_cross
            f = self._mp_function(p, "u" if b.end == "rebound" else "wall")
            with mpmath.workdps(self.dps):
                z = mpmath.findroot(f, (mpmath.mpf(z0), mpmath.mpf(z1)), solver="anderson")
                self.t_contact = float(mpmath.mpf(self._t0[p]) + z * mpmath.mpf(self._w[p]))
            self.contact_ended = True
        else:
            self.t_contact = None
            self.contact_ended = False
        if self.contact_ended and stop_at_end:
            self.t_end = self.t_contact
        else:
            self.t_end = min(t_built, self.t_max)

    def _series_mp(self, pieces) -> dict:
        """The high-precision series of the given pieces: kept (the piece where the
        contact ends), cached, or rebuilt by replaying the build up to the last one."""
        want = [p for p in pieces if p not in self._build.mp and p not in self._mp_cache]
        if want:
            params, J, N, dps, t_max, end, stop, cuts = self._replay
            b = _Build(params, J, N, dps, t_max, end, stop, replay=cuts, keep_mp=want)
            if len(self._mp_cache) > 64:
                self._mp_cache.clear()
            self._mp_cache.update(b.mp)
        return {p: self._build.mp.get(p) or self._mp_cache[p] for p in pieces}

    def _mp_function(self, p, q):
        """Piece p's series of q (or 'wall', the wall force) as an mpmath function of z."""
        pc = self._series_mp([p])[p]
        bits, w = self._build.bits, float(self._w[p])
        if q == "wall":
            om2, wc = (mpmath.mpf(x) for x in self._build.wall)
            cu = _mp_series(pc, w, bits, "u")[::-1]
            cv = _mp_series(pc, w, bits, "v")[::-1]

            def f(z):
                return om2 * mpmath.polyval(cu, z) + wc * mpmath.polyval(cv, z)

            return f
        c = _mp_series(pc, w, bits, q)[::-1]

        def f(z):
            return mpmath.polyval(c, z)

        return f

    # -- evaluation -------------------------------------------------------
    def _locate(self, t):
        t = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(t)):
            raise ValueError("t must be finite")
        tol = 1e-12 * max(1.0, self.t_end)
        if np.any(t < -tol) or np.any(t > self.t_end + tol):
            raise ValueError(
                f"t must lie in the contact, 0 <= t <= {self.t_end:.10g}; got "
                f"{np.min(t):.10g}..{np.max(t):.10g}"
            )
        idx = np.clip(np.searchsorted(self._t0, t, side="right") - 1, 0, len(self._t0) - 1)
        z = (t - self._t0[idx]) / self._w[idx]
        return t, idx, z

    def _eval(self, q, idx, z):
        return _horner(self._coef[q], idx, z)

    def _quantity(self, q, t):
        t_arr, idx, z = self._locate(t)
        out = self._eval(q, idx, z)
        return float(out) if np.ndim(t_arr) == 0 else out

    def u(self, t):
        """Container displacement u(t) (over l)."""
        return self._quantity("u", t)

    def v(self, t):
        """Container velocity u_t(t) (over c)."""
        return self._quantity("v", t)

    def a(self, t):
        """Container acceleration u_tt(t) (A/V for V = 1); a(0) is the limit at 0+."""
        return self._quantity("a", t)

    def P0(self, t):
        """Contrecoup pressure P(0,t) (over B; P/V for V = 1)."""
        return self._quantity("P0", t)

    def g(self, t):
        """The incoming characteristic g = u_t + P(0,t), with g = V for t < 0."""
        t = np.asarray(t, dtype=float)
        out = np.full(t.shape, self.params.V)
        pos = t >= 0
        if np.any(pos):
            _, idx, z = self._locate(t[pos])
            out[pos] = self._eval("g", idx, z)
        return float(out) if out.ndim == 0 else out

    def P(self, x, t):
        """Pressure field P(x,t) = [g(t-x) - g(t-1+x)]/2 on 0 <= x <= 1 (broadcast)."""
        x = np.asarray(x, dtype=float)
        t = np.asarray(t, dtype=float)
        if np.any(~np.isfinite(x)) or np.any(x < 0) or np.any(x > 1):
            raise ValueError("x must lie in 0 <= x <= 1")
        self._locate(t)
        x, t = np.broadcast_arrays(x, t)
        out = 0.5 * (self.g(t - x) - self.g(t - 1.0 + x))
        return float(out) if np.ndim(out) == 0 else out

    def evaluate(self, t) -> dict:
        """u, v = u_t, a = u_tt and P0 = P(0,t) at the times t, as float arrays."""
        t_arr, idx, z = self._locate(np.atleast_1d(t))
        return {"t": t_arr, **{q: self._eval(q, idx, z) for q in ("u", "v", "a", "P0")}}

    def evaluate_mp(self, t, quantity="P0"):
        """One quantity at one time (or a list of them for a sequence of times), in
        mpmath at the solution's working precision.

        Only the float64 series are kept after the build; the high-precision
        series of the pieces containing the times are rebuilt (by one replay of
        the build up to the last of them, at most one build's time) and cached.
        """
        if quantity not in QUANTITIES:
            raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
        if np.ndim(t) > 0:  # several times: rebuild their pieces in one replay
            _, idx, _ = self._locate(np.asarray(t, dtype=float))
            self._series_mp(sorted({int(i) for i in idx}))
            return [self.evaluate_mp(tt, quantity) for tt in t]
        _, idx, _ = self._locate(float(t))
        p = int(idx)
        f = self._mp_function(p, quantity)
        with mpmath.workdps(self.dps):
            z = (mpmath.mpf(t) - mpmath.mpf(self._t0[p])) / mpmath.mpf(self._w[p])
            return f(z)

    def P_mp(self, x, t):
        """The field P(x,t) = [g(t-x) - g(t-1+x)]/2 at one point, in mpmath."""
        x = check_real("x", x, low=0.0, low_open=False, high=1.0, allowed="0 <= x <= 1")
        self._locate(float(t))
        with mpmath.workdps(self.dps):
            x, t = mpmath.mpf(x), mpmath.mpf(t)
            taus = [tau for tau in (t - x, t - 1 + x) if tau >= 0]
            if taus:  # rebuild both pieces in one replay
                self._series_mp([int(self._locate(float(tau))[1]) for tau in taus])

            def g(tau):
                return mpmath.mpf(self.params.V) if tau < 0 else self.evaluate_mp(tau, "g")

            return (g(t - x) - g(t - 1 + x)) / 2

    # -- extremes --------------------------------------------------------
    @cached_property
    def _dcoef(self) -> dict:
        """Per piece, the coefficients of dq/dt in z (the z-derivative over the width)."""
        out = {}
        for q, c in self._coef.items():
            d = np.zeros_like(c)
            d[:, :-1] = c[:, 1:] * np.arange(1, c.shape[1]) / self._w[:, None]
            out[q] = d
        return out

    def derivative(self, quantity, t):
        """The exact time derivative of u, v, a, P0 or g at t: the derivative of the
        series of the piece containing t (no finite differences).

        At a kink t = n the value is the right-hand one (the piece that starts
        there); the derivative of g is 0 for t < 0.
        """
        if quantity not in QUANTITIES:
            raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
        t = np.asarray(t, dtype=float)
        if quantity != "g":
            _, idx, z = self._locate(t)
            out = _horner(self._dcoef[quantity], idx, z)
        else:
            out = np.zeros(t.shape)
            pos = t >= 0
            if np.any(pos):
                _, idx, z = self._locate(t[pos])
                out[pos] = _horner(self._dcoef["g"], idx, z)
        return float(out) if np.ndim(t) == 0 else out

    def critical_points(self, quantity, t_lo=0.0, t_hi=None):
        """Zeros of d(quantity)/dt inside the series pieces on [t_lo, t_hi].

        Bracketed by a sign change on 17 samples per piece (pieces are short
        enough that their series barely cancel, so this resolves the fastest
        ringing), narrowed by vectorised bisection to float precision. Pieces never
        straddle t = n, so kinks are not returned (they are piece ends).

        Returns
        -------
        t : ndarray
            The critical times, in increasing order.
        rising : ndarray of bool
            True where the quantity rises before the critical time (a maximum).
        piece : ndarray of int
            The piece of each critical time.
        """
        if quantity not in QUANTITIES:
            raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
        t_hi = self.t_end if t_hi is None else min(float(t_hi), self.t_end)
        first = max(int(np.searchsorted(self._t0, t_lo, side="right")) - 1, 0)
        last = int(np.searchsorted(self._t0, t_hi, side="right")) - 1
        dc = self._dcoef[quantity][first : last + 1]
        zs = np.linspace(0.0, 1.0, 17)
        dvals = dc @ (zs[:, None] ** np.arange(dc.shape[1])[None, :]).T
        rows, cols = np.nonzero(np.sign(dvals[:, :-1]) * np.sign(dvals[:, 1:]) < 0)
        lo, hi = zs[cols], zs[cols + 1]
        f_lo = dvals[rows, cols]
        for _ in range(52):
            mid = 0.5 * (lo + hi)
            f_mid = _horner(dc, rows, mid)
            same = np.sign(f_mid) == np.sign(f_lo)
            lo, f_lo = np.where(same, mid, lo), np.where(same, f_mid, f_lo)
            hi = np.where(same, hi, mid)
        piece = rows + first
        t = self._t0[piece] + 0.5 * (lo + hi) * self._w[piece]
        keep = (t >= t_lo) & (t <= t_hi)
        return t[keep], dvals[rows, cols][keep] > 0, piece[keep]

    def _extremum(self, q, sign):
        """Extremum of sign*q over the contact: [0, t_contact] if it ended (also when
        the solution is continued past it, ``stop_at_end=False``), else [0, t_end].

        Candidates: t = 0, t_end, every piece end (the kinks at t = n are piece
        ends) and every critical point (:meth:`critical_points`); an interior
        winner is polished by Newton steps on its float64 series (the value at an
        extremum is insensitive to the time to first order, so the float series,
        within :attr:`error_estimate` of scale, give it to the contract).
        """
        t_hi = self.t_contact if self.contact_ended else self.t_end
        last = int(np.searchsorted(self._t0, t_hi, side="right")) - 1
        t_crit, _, piece = self.critical_points(q, 0.0, t_hi)
        ts = np.concatenate([[0.0, t_hi], self._t0[1 : last + 1], t_crit])
        ts = ts[(ts >= 0.0) & (ts <= t_hi)]
        vals = self._quantity(q, ts)
        i = int(np.argmax(sign * vals))
        t_best = float(ts[i])
        j = np.nonzero(t_crit == t_best)[0]
        if j.size:  # an interior critical point: polish it by Newton on the float series
            p = int(piece[j[0]])
            c = self._coef[q][p]
            dc = np.arange(1, c.size) * c[1:]
            ddc = np.arange(1, dc.size) * dc[1:]
            z = (t_best - self._t0[p]) / self._w[p]
            for _ in range(3):
                d2 = np.polynomial.polynomial.polyval(z, ddc)
                if d2 == 0:
                    break
                z_new = z - np.polynomial.polynomial.polyval(z, dc) / d2
                if not 0.0 <= z_new <= 1.0:
                    break
                z = z_new
            value = float(np.polynomial.polynomial.polyval(z, c))
            if sign * value >= sign * vals[i]:
                return Extremum(float(self._t0[p] + z * self._w[p]), value)
        return Extremum(t_best, float(vals[i]))

    @cached_property
    def p0_min(self) -> Extremum:
        """The most negative contrecoup pressure P(0,t) over the contact."""
        return self._extremum("P0", -1.0)

    @cached_property
    def p0_max(self) -> Extremum:
        """The largest contrecoup pressure P(0,t) over the contact."""
        return self._extremum("P0", +1.0)

    @cached_property
    def accel_peak(self) -> Extremum:
        """The peak |u_tt| over the contact (signed value), including t = 0+."""
        lo, hi = self._extremum("a", -1.0), self._extremum("a", +1.0)
        return lo if abs(lo.value) >= abs(hi.value) else hi

    @property
    def n_pieces(self) -> int:
        """Number of series pieces the traversals were cut into."""
        return len(self._t0)

    @property
    def pieces(self) -> tuple[np.ndarray, np.ndarray]:
        """Start times and widths of the series pieces (float arrays, copies)."""
        return self._t0.copy(), self._w.copy()

    @property
    def contact_duration(self):
        """End of contact time, or None if it did not end by ``t_max``."""
        return self.t_contact

    def summary(self) -> dict:
        """The headline numbers, as plain floats."""
        return {
            "contact_duration": self.t_contact,
            "contact_ended": self.contact_ended,
            "t_end": self.t_end,
            "p0_min": self.p0_min.value,
            "t_p0_min": self.p0_min.t,
            "accel_peak": abs(self.accel_peak.value),
            "accel_peak_signed": self.accel_peak.value,
            "t_accel_peak": self.accel_peak.t,
        }


def solve_exact(params: Params, **kwargs) -> ExactSolution:
    """Build the exact solution; see :class:`ExactSolution` for the options."""
    return ExactSolution(params, **kwargs)
