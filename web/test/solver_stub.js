/* A stand-in for web/src/solver.js with the same API (globalThis.ImpactLab.solver), for the
 * explorers' own tests and web/demo.html until the real port is there. It runs the paper's
 * improved analog (MODEL.md, eqs. (35)-(49)) for both method names; its numbers are not
 * the library's and nothing compares them with Python. */
(function (root) {
  "use strict";
  var IL = root.ImpactLab = root.ImpactLab || {};
  if (IL.solver && !IL.solver.isStub) return;
  var DEFAULT_T_MAX = 6000;
  var RANGES = { mu: [0, Infinity], K: [0, Infinity], zeta: [0, Infinity], V: [0, Infinity] };

  function checkParams(p) {
    ["mu", "K", "zeta", "V"].forEach(function (k) {
      var x = p[k];
      if (typeof x !== "number" || !isFinite(x) || x < 0 || (k !== "zeta" && x === 0)) {
        throw new Error(k + " must be a finite number " + (k === "zeta" ? ">= 0" : "> 0") +
                        ", got " + x);
      }
    });
    void RANGES;
    return p;
  }

  function solve(params, opts) {
    checkParams(params);
    opts = opts || {};
    var dt = opts.dt || 0.01, tMax = opts.tMax || DEFAULT_T_MAX;
    var method = opts.method || "fd-hermite";
    var M = Math.round(0.5 / dt), mu = params.mu, V = params.V;
    var Om2 = params.K * params.mu, Om = Math.sqrt(Om2), zO = params.zeta * Om;
    var nmax = Math.ceil(tMax / dt);
    var cap = Math.min(nmax + 1, 1 << 22);
    var t = new Float64Array(cap), u = new Float64Array(cap), v = new Float64Array(cap);
    var a = new Float64Array(cap), P0 = new Float64Array(cap), g = new Float64Array(cap);
    var s = new Float64Array(M + 1), w = new Float64Array(M + 1);
    var s2 = new Float64Array(M + 1), w2 = new Float64Array(M + 1);
    var every = Math.max(1, Math.ceil(cap / 3000)), rows = [], rowT = [];
    v[0] = V; a[0] = -2 * zO * V; g[0] = V;
    rows.push(Float64Array.from(s)); rowT.push(0);
    var D = Om2 * dt * dt / 6 + (zO + mu) * dt + 1, n = 0, ended = false;
    while (n < cap - 1) {
      var f = 2 * mu * (s[1] + w[1]), vn = v[n], vn1, an1;
      if (n === 0) {
        vn1 = (-Om2 * u[0] + (1 / dt + 2 * mu) * vn + f) / (Om2 * dt + 2 * zO + 1 / dt + 2 * mu);
        an1 = (vn1 - vn) / dt;
        u[1] = dt * vn1;
      } else {
        an1 = (-Om2 * u[n] - (Om2 * dt + 2 * zO) * vn - (Om2 * dt * dt / 3 + (zO + mu) * dt) * a[n] + f) / D;
        vn1 = vn + (a[n] + an1) * dt / 2;
        u[n + 1] = u[n] + vn * dt + a[n] * dt * dt / 3 + an1 * dt * dt / 6;
      }
      var dv = vn - vn1;
      s2[0] = s[1] + w[1] + dv; w2[0] = 0;
      s2[M] = 0; w2[M] = -s[M - 1] + w[M - 1] + dv;
      for (var i = 1; i < M; i++) {
        w2[i] = 0.5 * (-s[i - 1] + s[i + 1] + w[i - 1] + w[i + 1]) + dv;
        s2[i] = 0.5 * (s[i - 1] + s[i + 1] - w[i - 1] + w[i + 1]);
      }
      var tmp = s; s = s2; s2 = tmp; tmp = w; w = w2; w2 = tmp;
      n += 1;
      t[n] = n * dt; v[n] = vn1; a[n] = an1; P0[n] = -s[0]; g[n] = 2 * vn1 + s[0];
      if (n % every === 0) { rows.push(Float64Array.from(s)); rowT.push(t[n]); }
      if (u[n] <= 0) { ended = true; break; }
    }
    if (rowT[rowT.length - 1] !== t[n]) { rows.push(Float64Array.from(s)); rowT.push(t[n]); }
    var N = n + 1, tc = null;
    if (ended) tc = t[n - 1] + dt * u[n - 1] / (u[n - 1] - u[n]);
    var imin = 0, imax = 0, ia = 0;
    for (var j = 0; j < N; j++) {
      if (P0[j] < P0[imin]) imin = j;
      if (P0[j] > P0[imax]) imax = j;
      if (Math.abs(a[j]) > Math.abs(a[ia])) ia = j;
    }
    return {
      t: t.subarray(0, N), u: u.subarray(0, N), v: v.subarray(0, N), a: a.subarray(0, N),
      P0: P0.subarray(0, N), g: g.subarray(0, N), contactEnded: ended,
      contactDuration: tc, tStop: ended ? tc : t[n],
      p0Min: { t: t[imin], value: P0[imin] }, p0Max: { t: t[imax], value: P0[imax] },
      accelPeak: { t: t[ia], value: a[ia] }, nSteps: n, method: method, dt: dt,
      params: params, _rows: rows, _rowT: rowT, _M: M
    };
  }

  function fieldAt(r, x, tq) {
    if (typeof x !== "number") return Float64Array.from(x, function (xx) { return fieldAt(r, xx, tq); });
    if (x > 0.5) return -fieldAt(r, 1 - x, tq);
    var rows = r._rows, rt = r._rowT, k = 0, hi = rt.length - 1;
    if (tq <= 0) return 0;
    if (tq >= rt[hi]) k = hi - 1;
    else { var lo = 0; while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (rt[mid] <= tq) lo = mid; else hi = mid; } k = lo; }
    var th = (tq - rt[k]) / (rt[k + 1] - rt[k] || 1);
    th = Math.min(Math.max(th, 0), 1);
    var xi = x * 2 * r._M, i = Math.min(Math.floor(xi), r._M - 1), fx = xi - i;
    function at(row) { return -(row[i] * (1 - fx) + row[i + 1] * fx); }
    return at(rows[k]) * (1 - th) + at(rows[k + 1]) * th;
  }

  function rigidParts(p) {
    var om = Math.sqrt(p.K * p.mu / (1 + p.mu)), al = p.zeta / Math.sqrt(1 + p.mu);
    return { om: om, al: al };
  }
  function rigidAcceleration(p, tt) {
    if (typeof tt !== "number") return Float64Array.from(tt, function (x) { return rigidAcceleration(p, x); });
    var q = rigidParts(p), om = q.om, al = q.al, V = p.V, tau = om * tt;
    if (al < 1) {
      var be = Math.sqrt((1 - al) * (1 + al)), ph = Math.acos(al);
      return om * V * Math.exp(-al * tau) * Math.sin(be * tau - 2 * ph) / be;
    }
    if (al === 1) return om * V * (tau - 2) * Math.exp(-tau);
    var gg = Math.sqrt(al * al - 1), r1 = -1 / (al + gg), F = -Math.expm1(-2 * gg * tau) / (2 * gg);
    return om * V * Math.exp(r1 * tau) * (r1 * r1 * F - 2 * al * Math.exp(-2 * gg * tau));
  }
  function rigidContact(p) {
    var q = rigidParts(p), om = q.om, al = q.al;
    return al < 1 ? Math.PI / (om * Math.sqrt((1 - al) * (1 + al))) : null;
  }
  // the peak in closed form (impactlab.rigid.RigidBody.peak_accel's docstring)
  function rigidPeak(p) {
    var q = rigidParts(p), om = q.om, al = q.al, V = p.V;
    if (al >= 0.5) return { t: 0, value: -2 * al * om * V };
    var be = Math.sqrt(1 - al * al), tp = (3 * Math.acos(al) - Math.PI) / (om * be);
    return { t: tp, value: -om * V * Math.exp(-al * om * tp) };
  }

  IL.solver = { isStub: true, DEFAULT_T_MAX: DEFAULT_T_MAX, checkParams: checkParams,
                solve: solve, fieldAt: fieldAt, rigidAcceleration: rigidAcceleration,
                rigidContact: rigidContact, rigidPeak: rigidPeak };
})(typeof globalThis !== "undefined" ? globalThis : this);
