/* impactlab's live explorers: results.js.
 *
 * What a view computes: the solver adapters (solveLive, the rigid body), the
 * comparison's summary and verdict, preset matching and the results as data attributes.
 *
 * A classic script (no ES modules, no fetch: it works from file:// too), one of the files
 * of web/src/explorers/ loaded in the order of web/src/manifest.txt. It takes what it
 * uses from ImpactLab.explorers._lib and adds there what later files use; mount.js
 * defines the public API.
 */
(function (root) {
  "use strict";

  var IL = root.ImpactLab = root.ImpactLab || {};
  var EX = IL.explorers = IL.explorers || {};
  var LIB = EX._lib = EX._lib || {};
  if (!LIB.need) throw new Error("explorers/results.js: load explorers/format.js first (web/src/manifest.txt)");
  LIB.need("results.js", ["DT", "fmt"]);
  var DT = LIB.DT, fmt = LIB.fmt;

  // ------------------------------------------------------------------ solver adapters
  function solver() {
    var s = IL.solver;
    if (!s || typeof s.solve !== "function") {
      throw new Error("ImpactLab.solver is not loaded: load solver.js before the explorers (web/src/manifest.txt)");
    }
    return s;
  }

  /** Rigid-body contact end (eq. (15), null if it never rebounds) and peak acceleration
   * {t, value signed} over the contact (the solver's rigidPeak, as impactlab.rigid's
   * RigidBody.peak_accel). */
  function rigidInfo(params) {
    var S = solver(), dur = S.rigidContact(params);
    if (dur === undefined || dur === null || !isFinite(dur)) dur = null;
    return { duration: dur, peak: S.rigidPeak(params) };
  }

  /** Solve and reduce to what a view shows (the LiveResult of the Python widgets). */
  function solveLive(params, method, opts) {
    var S = solver();
    S.checkParams(params);
    var o = { method: method, dt: (opts && opts.dt) || DT };
    if (opts && opts.tMax) o.tMax = opts.tMax;
    var r = S.solve(params, o), V = params.V;
    var N = r.t.length;
    return {
      raw: r, params: params, method: method, dt: r.dt || o.dt, N: N,
      tStop: r.tStop, contactEnded: !!r.contactEnded,
      contactDuration: r.contactEnded ? r.contactDuration : null,
      p0Min: { t: r.p0Min.t, value: r.p0Min.value / V },
      accelPeak: { t: r.accelPeak.t, value: r.accelPeak.value / V },
      accelPeakAbs: Math.abs(r.accelPeak.value / V),
      tMax: o.tMax || S.DEFAULT_T_MAX
    };
  }

  // ------------------------------------------------------------------ comparison summary
  /** The comparison's summary (Comparison._summarise): a = [peak |A/V| of case 1, of case
   * 2], p = [most negative P(0,t)/V of case 1, of case 2]. */
  function summarise(a, p) {
    var lo = a[0] <= a[1] ? 0 : 1, hi = 1 - lo;
    return {
      accelRatio: a[1] / a[0],
      p0Ratio: p[1] / p[0],
      lowerAccel: lo,
      pressureNotLower: p[lo] <= 0.95 * p[hi]
    };
  }

  /** The verdict sentences under the comparison (Comparison._readout_html, and the
   * chapter's reading of the paper's table). */
  function verdictSentences(labels, a, p) {
    var s = summarise(a, p), lo = s.lowerAccel, hi = 1 - lo;
    var first = labels[lo] + " has the lower peak acceleration (" + fmt(a[lo] / a[hi], 3) +
      " × " + labels[hi] + "'s) and a most negative contrecoup pressure " +
      fmt(p[lo] / p[hi], 3) + " × " + labels[hi] + "'s" +
      (s.pressureNotLower ? ": lower acceleration did not buy a lower contrecoup pressure." : ".");
    var change = Math.abs(p[hi] / p[lo] - 1);
    var second = labels[hi] + " has " + fmt(a[hi] / a[lo], 3) + " times the peak acceleration of " +
      labels[lo] + ", but its most negative contrecoup pressure is " +
      (p[hi] / p[lo] >= 1 ? "more negative" : "less negative") + " by only " +
      fmt(100 * change, 2) + " percent.";
    if (change > 0.25) {
      second = labels[hi] + " has " + fmt(a[hi] / a[lo], 3) + " times the peak acceleration of " +
        labels[lo] + ", and its most negative contrecoup pressure is " + fmt(p[hi] / p[lo], 3) +
        " times " + labels[lo] + "'s.";
    }
    return { summary: s, sentences: [first, second] };
  }

  /** The preset with these mu, K, zeta (relative tolerance 1e-9), preferring ``current``;
   * "" if none. */
  function matchingPreset(presets, p, current) {
    function close(a, b) { return Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b)) + (b === 0 ? 1e-12 : 0); }
    function same(q) { return close(q.mu, p.mu) && close(q.K, p.K) && close(q.zeta, p.zeta); }
    if (current && presets[current] && same(presets[current])) return current;
    var names = Object.keys(presets || {});
    for (var i = 0; i < names.length; i++) if (same(presets[names[i]])) return names[i];
    return "";
  }

  /** The name of a preset with embedded exact data whose mu, K, zeta are ``p``'s, or "". */
  function exactFor(presets, exact, p) {
    var names = Object.keys(exact || {});
    for (var i = 0; i < names.length; i++) {
      var q = presets && presets[names[i]];
      if (q && matchingPreset(makeObj(names[i], q), p, "") === names[i]) return names[i];
    }
    return "";
  }
  function makeObj(k, v) { var o = {}; o[k] = v; return o; }

  function resultAttrs(r, suffix) {
    var o = {};
    suffix = suffix || "";
    o["contact-duration" + suffix] = r.contactDuration;
    o["contact-ended" + suffix] = r.contactEnded ? "true" : "false";
    o["t-stop" + suffix] = r.tStop;
    o["p0-min" + suffix] = r.p0Min.value;
    o["t-p0-min" + suffix] = r.p0Min.t;
    o["accel-peak" + suffix] = r.accelPeakAbs;
    o["accel-peak-signed" + suffix] = r.accelPeak.value;
    o["t-accel-peak" + suffix] = r.accelPeak.t;
    return o;
  }

  function contactText(r) {
    return r.contactEnded ? fmt(r.contactDuration) : "&gt; " + fmt(r.tStop) + " (not ended)";
  }

  function notEndedNote(r, rigid) {
    var why = rigid.duration === null ? "the rigid body would never rebound (α = ζ/√(1+μ) ≥ 1)"
      : "the rigid body's contact would last " + fmt(rigid.duration, 4);
    return "The contact has not ended by t = " + fmt(r.tStop, 4) + ", the solver's time limit; the solve and the " +
      "figure stop there (" + why + "). The readouts are over the window shown.";
  }

  LIB.add({ solver: solver, rigidInfo: rigidInfo, solveLive: solveLive, summarise: summarise,
    verdictSentences: verdictSentences, matchingPreset: matchingPreset, exactFor: exactFor,
    resultAttrs: resultAttrs, contactText: contactText, notEndedNote: notEndedNote });
})(typeof globalThis !== "undefined" ? globalThis : this);
