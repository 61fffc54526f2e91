r"""Dimensionless parameters of the Liu & von Rosenberg (1973) head-impact model.

::

                 v0 -->
      wall |   k             +---------------------------+
           |--/\/\/\/--+-----|  rigid container, mass m  |
           |           |     |  ~~~~~ fluid rod ~~~~~~~  |
           |---[ d ]---+     |  x=1 (coup)   x=0 (contre-|
           |                 |               coup)       |
                             +---------------------------+

A rigid container (skull) of mass ``m`` holds an elastic fluid rod (brain and
CSF) of length ``l``, area ``A``, density ``rho`` and bulk modulus ``B``. It
moves at ``v0`` toward a rigid wall and strikes it through a spring ``k`` and a
dashpot ``d`` in parallel.

The dimensionless groups are the paper's eq. (5)::

    mu = m_f / m           mass ratio, m_f = rho A l
    K  = k / k_f           stiffness ratio, k_f = B A / l
    zeta = d / (2 m w_n)   damping ratio, w_n**2 = k / m
    V  = v0 / c            velocity ratio, c = sqrt(B / rho)
    Omega**2 = K mu        (Omega = w_n l / c)

and, for the rigid-body limit, eq. (12)::

    omega**2 = Omega**2 / (1 + mu),    alpha = zeta / sqrt(1 + mu).

The equations are linear in ``V``, so with the default ``V = 1`` every output
reads directly as ``P/V`` and ``A/V``.

The time limit
--------------
:data:`DEFAULT_T_MAX` = 6000 time units (l/c) is the one default time limit of
every solver (the exact method, every finite-difference method, the command
line), for every parameter set. The rule: every contact of the slider box
(0.05 <= mu <= 10, 1e-4 <= K <= 1, 0 <= zeta <= 2) that ends by t = 5000 is
reported with its rebound (6000 leaves a 20 % margin over 5000, so a rebound
found a little late by a coarse method is still inside); a contact that lasts
longer is reported as "did not end by t = 6000". The heaviest-damped corner of
the box (mu = 0.05, K = 1e-4, zeta = 2) rebounds at t = 32,760 and is the one
reported that way. Give ``t_max`` (``--t-max``) to change it.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

__all__ = ["Params", "Scales", "check_real", "DEFAULT_T_MAX", "SUPPORTED", "SLIDER_BOX",
           "in_slider_box"]

#: The default time limit (time units l/c) of every solver; see the module docstring.
DEFAULT_T_MAX = 6000.0

#: Supported ranges of the parameters, (low, high), closed.
#: Outside them the products and squares the solvers form (Omega**2 = K mu,
#: (zeta Omega + mu)**2, V / Omega, ...) could overflow or fall into subnormal
#: numbers, where float64 loses digits (a subnormal V = 1e-320 gives P/V 0.2 % off).
SUPPORTED = {"mu": (1e-30, 1e30), "K": (1e-30, 1e30), "zeta": (0.0, 1e30), "V": (1e-100, 1e100)}

#: The slider box of the book (closed ranges): where the solvers' time and memory
#: are benchmarked (``benchmarks/bench_limits.py``) and the work limits are set.
SLIDER_BOX = {"mu": (0.05, 10.0), "K": (1e-4, 1.0), "zeta": (0.0, 2.0)}


def in_slider_box(params) -> bool:
    """True if mu, K and zeta lie in :data:`SLIDER_BOX` (any V)."""
    return all(lo <= getattr(params, name) <= hi for name, (lo, hi) in SLIDER_BOX.items())


def check_real(name: str, value, *, low=None, low_open=True, high=None, allowed: str):
    """Return ``value`` as a float, or raise ``ValueError`` naming ``name``.

    Accepts finite real numbers only: no bool, str, complex, NaN or inf.
    ``allowed`` is the human-readable range put in the message.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a finite real number ({allowed}), got {value!r}")
    try:
        x = float(value)
    except (OverflowError, ValueError):  # e.g. an int or Fraction beyond float range
        raise ValueError(f"{name} must satisfy {allowed}, got a number too large for a "
                         f"float") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be a finite real number ({allowed}), got {value!r}")
    if low is not None and (x <= low if low_open else x < low):
        raise ValueError(f"{name} must satisfy {allowed}, got {value!r}")
    if high is not None and x > high:
        raise ValueError(f"{name} must satisfy {allowed}, got {value!r}")
    return x


@dataclass(frozen=True)
class Params:
    """The dimensionless parameter set (mu, K, zeta, V) of eq. (5).

    Parameters
    ----------
    mu : float
        Mass ratio m_f/m of fluid to container, ``1e-30 <= mu <= 1e30``.
    K : float
        Stiffness ratio k/k_f of the contact spring to the fluid,
        ``1e-30 <= K <= 1e30``.
    zeta : float
        Damping ratio d/(2 m w_n) of the contact dashpot, ``0 <= zeta <= 1e30``.
    V : float, optional
        Velocity ratio v0/c, ``1e-100 <= V <= 1e100``. Default 1, so outputs
        read as P/V, A/V.

    Notes
    -----
    The supported ranges (:data:`SUPPORTED`) keep every product and square the
    solvers form inside the normal float64 range. The paper's heads lie deep
    inside them (mu ~ 0.05-10, K ~ 1e-4-1, zeta ~ 0-2, V ~ 1e-3); the sliders of
    the book cover that box. A value the class accepts either solves or fails with
    a ``ValueError`` naming the parameter (or the method's work limit) and the
    supported range.

    Raises
    ------
    ValueError
        If a value is not a finite real number in its allowed range; the
        message names the parameter and the range.
    """

    mu: float
    K: float
    zeta: float
    V: float = 1.0

    def __post_init__(self):
        for name in ("mu", "K", "zeta", "V"):
            lo, hi = SUPPORTED[name]
            allowed = f"{lo:g} <= {name} <= {hi:g}"
            x = check_real(name, getattr(self, name), low=lo, low_open=False, high=hi,
                           allowed=allowed)
            object.__setattr__(self, name, x)

    # -- derived groups -----------------------------------------------------
    @property
    def Omega2(self) -> float:
        """Omega**2 = K mu, eq. (5)."""
        return self.K * self.mu

    @property
    def Omega(self) -> float:
        """Omega = w_n l / c = sqrt(K mu), eq. (5)."""
        return math.sqrt(self.K * self.mu)

    @property
    def omega(self) -> float:
        """Rigid-body natural frequency omega = Omega / sqrt(1 + mu), eq. (12)."""
        return self.Omega / math.sqrt(1.0 + self.mu)

    @property
    def alpha(self) -> float:
        """Rigid-body damping ratio alpha = zeta / sqrt(1 + mu), eq. (12)."""
        return self.zeta / math.sqrt(1.0 + self.mu)

    @property
    def beta(self) -> float:
        """Decay rate zeta*Omega + mu of the first traversal (fluid acts as a dashpot)."""
        return self.zeta * self.Omega + self.mu

    def replace(self, **changes) -> Params:
        """Return a copy with some parameters changed (validated again)."""
        values = {"mu": self.mu, "K": self.K, "zeta": self.zeta, "V": self.V}
        unknown = set(changes) - set(values)
        if unknown:
            raise ValueError(f"unknown parameter(s) {sorted(unknown)}; use mu, K, zeta, V")
        values.update(changes)
        return Params(**values)

    def as_dict(self) -> dict:
        return {"mu": self.mu, "K": self.K, "zeta": self.zeta, "V": self.V}

    @classmethod
    def from_physical(
        cls,
        *,
        m: float,
        k: float,
        d: float,
        B: float,
        rho: float,
        A: float,
        l: float,  # noqa: E741 - the paper's symbol for the rod length
        v0: float,
        m_f: float | None = None,
    ) -> tuple[Params, Scales]:
        """Build the dimensionless set from physical quantities in SI units.

        Parameters
        ----------
        m : container (skull) mass [kg]
        k : contact spring stiffness [N/m]
        d : contact dashpot coefficient [N s/m]
        B : bulk modulus of the fluid [Pa]
        rho : fluid density [kg/m^3]
        A : cross-sectional area of the fluid rod [m^2]
        l : length of the fluid rod [m]
        v0 : impact velocity [m/s]
        m_f : fluid mass [kg]; default ``rho * A * l``. Given explicitly it sets
            ``mu = m_f/m`` (the paper estimates mu from the cranial volume, not
            from the rod).

        Returns
        -------
        params : Params
        scales : Scales
            Factors that turn dimensionless outputs back into SI units.
        """
        for name, value in [("m", m), ("k", k), ("B", B), ("rho", rho), ("A", A), ("l", l),
                            ("v0", v0)]:
            check_real(name, value, low=0.0, allowed=f"{name} > 0")
        check_real("d", d, low=0.0, low_open=False, allowed="d >= 0")
        if m_f is None:
            m_f = rho * A * l
        check_real("m_f", m_f, low=0.0, allowed="m_f > 0")
        c = math.sqrt(B / rho)
        k_f = B * A / l
        w_n = math.sqrt(k / m)
        params = cls(mu=m_f / m, K=k / k_f, zeta=d / (2.0 * m * w_n), V=v0 / c)
        return params, Scales(c=c, l=l, rho=rho, v0=v0)


@dataclass(frozen=True)
class Scales:
    """Conversion factors from dimensionless to physical (SI) quantities.

    ``t_hat = time * t``; ``p_hat = pressure * (P/V)``, the water-hammer
    pressure rho*c*v0 per unit of P/V; ``a_hat = acceleration * (A/V)``.
    """

    c: float
    l: float  # noqa: E741
    rho: float
    v0: float

    @property
    def time(self) -> float:
        """Time unit l/c [s]."""
        return self.l / self.c

    @property
    def pressure(self) -> float:
        """Pressure of one unit of P/V: rho c v0 [Pa]."""
        return self.rho * self.c * self.v0

    @property
    def acceleration(self) -> float:
        """Acceleration of one unit of A/V: c v0 / l [m/s^2]."""
        return self.c * self.v0 / self.l

    @property
    def bulk_modulus(self) -> float:
        """B = rho c^2 [Pa]: the pressure of one unit of P (not P/V)."""
        return self.rho * self.c**2

    @property
    def length(self) -> float:
        """Length unit l [m]."""
        return self.l
