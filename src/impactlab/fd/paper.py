"""``fd-paper``: the paper's first-order container analog (40)-(42) on the delay line."""

from __future__ import annotations

from array import array

from ..params import Params

__all__ = ["run_paper"]

# Lists are indexed with an offset of 2M: gl[m] = g(t_{m-2M}), so the forcing of
# step n -> n+1 at its end, g(t_{n+1} - 1), is gl[n+1], and gl[0..2M] = V.


def run_paper(p: Params, M: int, nmax: int, stop: bool):
    dt = 0.5 / M
    om2, zom, mu, V = p.Omega2, p.zeta * p.Omega, p.mu, p.V
    D1 = om2 * dt + 2.0 * zom + 1.0 / dt + 2.0 * mu
    k_u, k_v, k_g = -om2 / D1, (1.0 / dt) / D1, 2.0 * mu / D1
    inv_dt = 1.0 / dt
    gl = array("d", [V]) * (2 * M + 1)  # array('d'): 8 bytes per value, not 32
    us, vs, as_ = array("d", [0.0]), array("d", [V]), array("d", [-2.0 * zom * V])
    gl_app, us_app, vs_app, as_app = gl.append, us.append, vs.append, as_.append
    u, v = 0.0, V
    for n in range(nmax):
        G = gl[n + 1]
        # (41): D1 v(n+1) = -Om^2 u(n) + (1/dt + 2mu) v(n) + 2mu [G - v(n)]
        v1 = k_u * u + k_v * v + k_g * G
        u1 = u + dt * v1  # (40)
        as_app((v1 - v) * inv_dt)  # (42)
        gl_app(2.0 * v1 - G)
        us_app(u1)
        vs_app(v1)
        u = u1
        v = v1
        if u1 <= 0.0 and stop:
            break
    return us, vs, as_, gl, None
