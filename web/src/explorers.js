/* impactlab's live explorers in the browser: the explorer, the comparison of two heads and
 * the pressure-field view of book/explore.md, computing with ImpactLab.solver
 * (web/src/solver.js, the port of fd-hermite and fd-improved) and drawing with uPlot 1.6
 * (vendored by the Makefile into _vendor/uplot/).
 *
 * A classic script (no ES modules, no fetch): it works from file:// too. Load uPlot, the
 * solver and this file, then
 *
 *     var handle = ImpactLab.explorers.mount(el, "explorer", {params: {...}, presets: {...}});
 *
 * kind is "explorer", "comparison" or "field"; see mount() below for the options. The pure
 * helpers (number formatting, the URL hash, decimation, the comparison's verdict) are on
 * ImpactLab.explorers._internals and are tested by web/test/explorers.test.js with node.
 *
 * What each explorer shows mirrors the ipywidgets versions (src/impactlab/widgets/):
 * the same controls, readouts and curves.
 */
(function (root) {
  "use strict";

  var IL = root.ImpactLab = root.ImpactLab || {};

  // ------------------------------------------------------------------ constants
  /** Slider ranges of the Python widgets (impactlab.widgets._core: MU_RANGE ...). */
  var DEFAULT_SPEC = {
    mu: { lo: 0.05, hi: 10, log: true, label: "mass ratio μ" },
    K: { lo: 1e-4, hi: 1, log: true, label: "stiffness ratio K" },
    zeta: { lo: 0, hi: 2, step: 0.01, label: "damping ratio ζ" },
    V: { lo: 0.005, hi: 0.1, step: 0.001, label: "speed V = v<sub>0</sub>/c" }
  };
  /** Positions of a log slider over its range. */
  var LOG_STEPS = 1000;
  /** The paper's estimates (impactlab.widgets._core.PAPER_PHYSICAL) and standard gravity. */
  var PAPER_PHYSICAL = { c: 150.0, l: 0.150, rho: 1020.0 };
  var G0 = 9.80665;
  var DT = 0.01;
  var METHODS = ["fd-hermite", "fd-improved"];
  var COLORS = { fd: "#1f77b4", exact: "#000000", rigid: "#8c8c8c", mark: "#d62728",
                 case1: "#1f77b4", case2: "#ff7f0e", path: "#737373", grid: "rgba(0,0,0,0.09)" };
  /** Cases on the comparison's path between its two cases (Comparison(path_points=7)). */
  var PATH_POINTS = 7;
  /** Positions of the field view's time slider, and rows of the heat map at most. */
  var FRAMES = 201, MAX_ROWS = 700;
  /** Milliseconds per frame step while the field view plays (201 frames: about 10 s). */
  var PLAY_MS = 50;

  // ------------------------------------------------------------------ formatting
  /** x as a plain decimal (never exponent notation) with ``sig`` significant digits
   * (default 15); "" for null, undefined, NaN and infinities. */
  function plainDecimal(x, sig) {
    if (x === null || x === undefined || typeof x !== "number" || !isFinite(x)) return "";
    sig = sig || 15;
    if (x === 0) return "0";
    var s = x.toPrecision(sig);
    var m = /^(-?)(\d)(?:\.(\d+))?e([+-]\d+)$/.exec(s);
    if (!m) return s;
    var sign = m[1], digits = m[2] + (m[3] || ""), e = parseInt(m[4], 10);
    if (e < 0) return sign + "0." + new Array(-e).join("0") + digits;
    if (e + 1 >= digits.length) return sign + digits + new Array(e + 2 - digits.length).join("0");
    return sign + digits.slice(0, e + 1) + "." + digits.slice(e + 1);
  }

  /** Python's ``f"{x:.{digits}g}"`` with a true minus sign (impactlab.widgets._core.fmt);
   * "–" for null. */
  function fmt(x, digits) {
    if (x === null || x === undefined) return "–";
    digits = digits || 4;
    if (typeof x !== "number" || isNaN(x)) return "nan";
    if (!isFinite(x)) return x > 0 ? "inf" : "−inf";
    var out;
    if (x === 0) {
      out = Object.is(x, -0) ? "-0" : "0";
    } else {
      var s = x.toExponential(digits - 1);
      var e = parseInt(s.slice(s.indexOf("e") + 1), 10);
      if (e < -4 || e >= digits) {
        var mant = s.slice(0, s.indexOf("e"));
        if (mant.indexOf(".") >= 0) mant = mant.replace(/0+$/, "").replace(/\.$/, "");
        out = mant + "e" + (e < 0 ? "-" : "+") + (Math.abs(e) < 10 ? "0" : "") + Math.abs(e);
      } else {
        out = x.toFixed(Math.max(0, digits - 1 - e));
        if (out.indexOf(".") >= 0) out = out.replace(/0+$/, "").replace(/\.$/, "");
      }
    }
    return out.replace(/-/g, "−");
  }

  /** A parameter value for the URL and the number boxes: the shortest form that reads back
   * as the same double (JavaScript's own), e.g. 0.2, 0.002, 1e-7. */
  function shortNumber(x) {
    return String(x);
  }

  // ------------------------------------------------------------------ parameter checks
  function specFor(overrides) {
    var out = {};
    Object.keys(DEFAULT_SPEC).forEach(function (k) {
      var d = DEFAULT_SPEC[k], o = (overrides && overrides[k]) || {};
      out[k] = {};
      Object.keys(d).forEach(function (f) { out[k][f] = d[f]; });
      Object.keys(o).forEach(function (f) { out[k][f] = o[f]; });
    });
    return out;
  }

  function rangeText(sp) {
    return "between " + fmt(sp.lo, 6) + " and " + fmt(sp.hi, 6);
  }

  var NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

  /** Read one parameter value (a number, or a string such as "0.2" or "1e-3"): returns
   * the number, or throws an Error naming the parameter and its allowed range. */
  function checkValue(name, raw, sp) {
    var x = raw;
    if (typeof raw === "string") {
      var s = raw.trim();
      if (!NUMBER_RE.test(s)) {
        throw new Error(name + " must be a number " + rangeText(sp) + ", got '" + raw + "'");
      }
      x = Number(s);
    }
    if (typeof x !== "number" || !isFinite(x)) {
      throw new Error(name + " must be a finite number " + rangeText(sp) + ", got " + String(raw));
    }
    if (x < sp.lo || x > sp.hi) {
      throw new Error(name + " must lie " + rangeText(sp) + " (the slider's range), got " + shortNumber(x));
    }
    return x;
  }

  // ------------------------------------------------------------------ the URL hash
  /** The fields of a location hash ("#a=1&b=2", with or without "#") as [key, value]
   * pairs, decoded, in order. */
  function hashFields(hash) {
    var s = String(hash || "");
    if (s.charAt(0) === "#") s = s.slice(1);
    var out = [];
    s.split("&").forEach(function (part) {
      if (!part) return;
      var i = part.indexOf("="), k = i < 0 ? part : part.slice(0, i), v = i < 0 ? "" : part.slice(i + 1);
      try {
        k = decodeURIComponent(k.replace(/\+/g, " "));
        v = decodeURIComponent(v.replace(/\+/g, " "));
      } catch (err) {
        out.push([k, null]);
        return;
      }
      out.push([k, v]);
    });
    return out;
  }

  /** Parse the parameters ``keys`` (an object name -> {spec, param}) from ``hash``.
   *
   * Returns {values: {name: number}, errors: [message], found: bool}. Keys not listed
   * are left alone (they belong to another explorer on the page); a bad value is left
   * out of ``values`` and reported in ``errors``, never clamped. The last occurrence of a
   * repeated key counts. */
  function parseHash(hash, keys) {
    var values = {}, errors = [], found = false, seen = {};
    hashFields(hash).forEach(function (kv) {
      var k = kv[0];
      if (!Object.prototype.hasOwnProperty.call(keys, k)) return;
      found = true;
      seen[k] = kv[1];
    });
    Object.keys(seen).forEach(function (k) {
      var raw = seen[k], key = keys[k];
      if (key.choices) {
        if (key.choices.indexOf(raw) < 0) {
          errors.push("The link's " + k + "=" + raw + " is not one of " + key.choices.join(", ") + "; ignored.");
        } else {
          values[k] = raw;
        }
        return;
      }
      if (raw === null) {
        errors.push("The link's value of " + k + " is not valid URL encoding; ignored.");
        return;
      }
      try {
        values[k] = checkValue(k, raw, key.spec);
      } catch (err) {
        errors.push("The link's " + k + "=" + raw + " cannot be used: " + err.message + ". It was ignored.");
      }
    });
    return { values: values, errors: errors, found: found };
  }

  /** ``hash`` with the fields of ``values`` (name -> number or string) set, in the order
   * given, after the fields of other names it already had; returns "#...". */
  function formatHash(hash, values) {
    var names = Object.keys(values);
    var kept = hashFields(hash).filter(function (kv) { return names.indexOf(kv[0]) < 0 && kv[1] !== null; });
    var parts = kept.map(function (kv) { return encodeURIComponent(kv[0]) + "=" + encodeURIComponent(kv[1]); });
    names.forEach(function (k) {
      var v = values[k];
      parts.push(encodeURIComponent(k) + "=" + encodeURIComponent(typeof v === "number" ? shortNumber(v) : v));
    });
    return "#" + parts.join("&");
  }

  // ------------------------------------------------------------------ decimation
  /** Decimate (x[i], y[i]) for i0 <= i < i1 to at most 2 points per bucket: the minimum
   * and the maximum of y in each of ``buckets`` equal runs of indices, in index order, so
   * peaks stay visible. The first and last points are always kept. Returns {x, y, index}
   * (Float64Array, Float64Array, Int32Array); the input itself, copied, when it is short. */
  function decimate(x, y, i0, i1, buckets) {
    i0 = Math.max(0, i0 | 0);
    i1 = Math.min(x.length, y.length, i1 === undefined ? x.length : i1 | 0);
    var n = i1 - i0;
    buckets = Math.max(1, Math.floor(buckets));
    var idx = [];
    if (n <= 0) return { x: new Float64Array(0), y: new Float64Array(0), index: new Int32Array(0) };
    if (n <= 2 * buckets + 2) {
      for (var k = i0; k < i1; k++) idx.push(k);
    } else {
      idx.push(i0);
      var last = i0;
      for (var b = 0; b < buckets; b++) {
        var a0 = i0 + 1 + Math.floor(b * (n - 2) / buckets);
        var a1 = i0 + 1 + Math.floor((b + 1) * (n - 2) / buckets);
        if (a1 <= a0) continue;
        var jmin = a0, jmax = a0, ymin = y[a0], ymax = y[a0];
        for (var j = a0 + 1; j < a1; j++) {
          var yj = y[j];
          if (yj < ymin) { ymin = yj; jmin = j; }
          if (yj > ymax) { ymax = yj; jmax = j; }
        }
        var lo = Math.min(jmin, jmax), hi = Math.max(jmin, jmax);
        if (lo > last) { idx.push(lo); last = lo; }
        if (hi > last) { idx.push(hi); last = hi; }
      }
      if (i1 - 1 > last) idx.push(i1 - 1);
    }
    var m = idx.length, ox = new Float64Array(m), oy = new Float64Array(m), oi = new Int32Array(m);
    for (var q = 0; q < m; q++) { oi[q] = idx[q]; ox[q] = x[idx[q]]; oy[q] = y[idx[q]]; }
    return { x: ox, y: oy, index: oi };
  }

  /** Put several series {x, y} (each with x ascending) on one x axis, as uPlot wants:
   * returns [X, Y1, Y2, ...] with X the sorted union of the x values and null where a
   * series has no point. ``scale`` multiplies every y (e.g. 1/V). */
  function joinSeries(list) {
    var total = 0;
    list.forEach(function (s) { total += s.x.length; });
    var all = new Float64Array(total), p = 0;
    list.forEach(function (s) { for (var i = 0; i < s.x.length; i++) all[p++] = s.x[i]; });
    all.sort();
    var X = [];
    for (var i = 0; i < all.length; i++) if (i === 0 || all[i] !== all[i - 1]) X.push(all[i]);
    var out = [X];
    list.forEach(function (s) {
      var Y = new Array(X.length), j = 0, sc = s.scale === undefined ? 1 : s.scale;
      for (var q = 0; q < X.length; q++) {
        var v = null;
        while (j < s.x.length && s.x[j] === X[q]) { v = s.y[j] * sc; j++; }
        Y[q] = v;
      }
      out.push(Y);
    });
    return out;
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

  /** Slider position (an integer 0..n) <-> value, for a parameter's spec. */
  function sliderScale(sp) {
    if (sp.log) {
      var a = Math.log10(sp.lo), b = Math.log10(sp.hi), n = sp.steps || LOG_STEPS;
      return {
        n: n,
        toValue: function (k) {
          if (k <= 0) return sp.lo;
          if (k >= n) return sp.hi;
          return Number(Math.pow(10, a + (b - a) * k / n).toPrecision(3));
        },
        toPos: function (x) { return Math.round((Math.log10(x) - a) / (b - a) * n); }
      };
    }
    var step = sp.step, m = Math.round((sp.hi - sp.lo) / step);
    var dec = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    return {
      n: m,
      toValue: function (k) {
        if (k <= 0) return sp.lo;
        if (k >= m) return sp.hi;
        return Number((sp.lo + k * step).toFixed(dec));
      },
      toPos: function (x) { return Math.round((x - sp.lo) / step); }
    };
  }

  // ------------------------------------------------------------------ solver adapters
  function solver() {
    var s = IL.solver;
    if (!s || typeof s.solve !== "function") {
      throw new Error("ImpactLab.solver is not loaded: include solver.js before explorers.js");
    }
    return s;
  }

  /** Rigid-body contact end (eq. (15), null if it never rebounds, from the solver's
   * rigidContact) and peak acceleration {t, value signed} over the contact, found as
   * impactlab.rigid.RigidBody._peak does: the largest |y_tt| among t = 0, the first
   * stationary point of y_tt (eq. (16)) if it lies in the contact, and the end of contact. */
  function rigidInfo(params) {
    var S = solver(), dur = S.rigidContact(params);
    if (dur !== null && typeof dur === "object") dur = dur.contactDuration;
    if (dur === undefined || dur === null || !isFinite(dur)) dur = null;
    var al = params.zeta / Math.sqrt(1 + params.mu), om = Math.sqrt(params.K * params.mu / (1 + params.mu)), tE;
    if (al < 0.5) {
      var be = Math.sqrt((1 - al) * (1 + al));
      tE = (3 * Math.atan2(be, al) - Math.PI) / (be * om);
    } else {
      var hh;
      if (al < 1) hh = Math.acos(al) / Math.sqrt((1 - al) * (1 + al));
      else if (al === 1) hh = 1;
      else { var g = Math.sqrt((al - 1) * (al + 1)); hh = Math.asinh(g) / g; }
      tE = 3 * hh / om;
    }
    var cands = [0];
    if (dur === null || tE <= dur) cands.push(tE);
    if (dur !== null) cands.push(dur);
    var vals = S.rigidAcceleration(params, cands), best = 0;
    for (var i = 1; i < cands.length; i++) if (Math.abs(vals[i]) > Math.abs(vals[best])) best = i;
    return { duration: dur, peak: { t: cands[best], value: vals[best] } };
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

  // ------------------------------------------------------------------ DOM helpers
  function h(tag, attrs, children) {
    var e = document.createElement(tag);
    if (attrs) {
      Object.keys(attrs).forEach(function (k) {
        var v = attrs[k];
        if (v === null || v === undefined || v === false) return;
        if (k === "class") e.className = v;
        else if (k === "html") e.innerHTML = v;
        else if (k === "text") e.textContent = v;
        else if (k.slice(0, 2) === "on") e.addEventListener(k.slice(2), v);
        else e.setAttribute(k, v === true ? "" : v);
      });
    }
    (children || []).forEach(function (c) {
      if (c === null || c === undefined) return;
      e.appendChild(typeof c === "string" ? document.createTextNode(c) : c);
    });
    return e;
  }

  var uid = 0;
  function nextId(prefix) { uid += 1; return "il-" + prefix + "-" + uid; }

  /** A row: label, range slider and a number box for parameter ``key``. ``onInput(value)``
   * runs when the slider moves or a valid number is entered; a bad entry shows a message
   * under the row and is not applied. */
  function paramRow(key, sp, value, onInput, suffix) {
    var sc = sliderScale(sp), id = nextId(key);
    var range = h("input", { type: "range", id: id, min: "0", max: String(sc.n), step: "1",
                             "data-param": key + (suffix || ""), "aria-label": sp.label.replace(/<[^>]+>/g, "") });
    var box = h("input", { type: "text", inputmode: "decimal", class: "il-num", "data-param-box": key + (suffix || ""),
                           "aria-label": sp.label.replace(/<[^>]+>/g, "") + " value" });
    var err = h("div", { class: "il-field-error", role: "alert" });
    var row = h("div", { class: "il-row" }, [
      h("label", { for: id, class: "il-label", html: sp.label }),
      h("div", { class: "il-inputs" }, [range, box]), err
    ]);
    var current = value;
    function show(x) {
      current = x;
      range.value = String(sc.toPos(x));
      box.value = shortNumber(x);
      err.textContent = "";
      row.classList.remove("il-bad");
    }
    range.addEventListener("input", function () {
      var x = sc.toValue(parseInt(range.value, 10));
      current = x;
      box.value = shortNumber(x);
      err.textContent = "";
      row.classList.remove("il-bad");
      onInput(x);
    });
    box.addEventListener("change", function () {
      var x;
      try {
        x = checkValue(key, box.value, sp);
      } catch (e) {
        err.textContent = e.message + "; the value stays " + shortNumber(current) + ".";
        row.classList.add("il-bad");
        return;
      }
      show(x);
      onInput(x);
    });
    show(value);
    return { row: row, set: show, get: function () { return current; }, range: range, box: box };
  }

  function presetSelect(presets, value, onPick) {
    var sel = h("select", { class: "il-select", "data-control": "preset", "aria-label": "paper's case" });
    sel.appendChild(h("option", { value: "", text: "custom" }));
    Object.keys(presets || {}).forEach(function (name) {
      var p = presets[name];
      sel.appendChild(h("option", { value: name, text: name + ": μ=" + fmt(p.mu, 6) + ", K=" + fmt(p.K, 6) + ", ζ=" + fmt(p.zeta, 6) }));
    });
    sel.value = value || "";
    sel.addEventListener("change", function () { if (sel.value) onPick(sel.value); });
    return sel;
  }

  function controlRow(labelText, control) {
    var id = nextId("c");
    control.id = id;
    return h("div", { class: "il-row" }, [h("label", { for: id, class: "il-label", html: labelText }),
                                          h("div", { class: "il-inputs" }, [control])]);
  }

  /** The controls panel: full-width rows, then columns side by side where there is room. */
  function controls(rows, cols) {
    return h("div", { class: "il-controls" }, rows.concat([h("div", { class: "il-cols" }, cols)]));
  }
  /** A control row across all the columns of the controls. */
  function wide(row) { row.classList.add("il-wide"); return row; }
  /** A control row with its label above the control. */
  function stacked(row) { row.classList.add("il-stack"); return row; }

  // ------------------------------------------------------------------ charts (uPlot)
  function uplot() {
    var U = root.uPlot;
    if (typeof U !== "function") {
      throw new Error("uPlot is not loaded: include _vendor/uplot/uPlot.iife.min.js before explorers.js");
    }
    return U;
  }

  function widthOf(box) {
    var w = box.clientWidth || (box.getBoundingClientRect && box.getBoundingClientRect().width) || 0;
    return Math.max(200, Math.floor(w));
  }

  /** A uPlot chart in ``box`` that follows the box's width (ResizeObserver). cfg: {height,
   * series: [{label, stroke, width, dash}], xLabel, yLabel, xRange(): [min, max],
   * yRange(u, min, max) or null, draw(u) (extra drawing on top), hideXTicks}. */
  function Chart(box, cfg) {
    var U = uplot(), self = this;
    this.box = box;
    this.cfg = cfg;
    var axisFont = "12px system-ui, sans-serif", labelFont = "12px system-ui, sans-serif";
    var series = [{}].concat(cfg.series.map(function (s) {
      return { label: s.label, stroke: s.stroke, width: s.width || 1.5, dash: s.dash, spanGaps: true,
               points: { show: false } };
    }));
    var opts = {
      width: widthOf(box), height: heightOf(cfg, widthOf(box)),
      legend: { show: false },
      cursor: cfg.cursor === false ? { show: false } : { sync: cfg.sync ? { key: cfg.sync } : undefined, points: { show: false }, drag: { x: false, y: false } },
      scales: {
        x: { time: false, range: function (u, lo, hi) { return cfg.xRange ? cfg.xRange() : [lo, hi]; } },
        y: { range: function (u, lo, hi) {
          if (cfg.yRange) return cfg.yRange(u, lo, hi);
          if (lo === null || hi === null || !isFinite(lo) || !isFinite(hi)) return [-1, 1];
          if (lo === hi) { var d = Math.abs(lo) || 1; return [lo - 0.1 * d, hi + 0.1 * d]; }
          var pad = 0.06 * (hi - lo);
          return [lo - pad, hi + pad];
        } }
      },
      axes: [
        { label: cfg.xLabel, labelFont: labelFont, font: axisFont, grid: { stroke: COLORS.grid, width: 1 },
          ticks: { stroke: COLORS.grid }, labelSize: cfg.xLabel ? 22 : 0, size: cfg.hideXTicks ? 8 : 34,
          values: cfg.hideXTicks ? function () { return []; } : axisValues },
        { label: cfg.yLabel, labelFont: labelFont, font: axisFont, grid: { stroke: COLORS.grid, width: 1 },
          ticks: { stroke: COLORS.grid }, size: 56, labelSize: 20, values: axisValues }
      ],
      series: series,
      hooks: {
        draw: [function (u) { if (cfg.draw) cfg.draw(u); }]
      }
    };
    var empty = [[0, 1]];
    cfg.series.forEach(function () { empty.push([null, null]); });
    this.u = new U(opts, empty, box);
    this.ro = null;
    if (typeof ResizeObserver === "function") {
      var lastW = widthOf(box);
      this.ro = new ResizeObserver(function () {
        var w = widthOf(box);
        if (w !== lastW) {
          lastW = w;
          self.u.setSize({ width: w, height: heightOf(cfg, w) });
          if (cfg.onResize) cfg.onResize(w);
        }
      });
      this.ro.observe(box);
    }
  }
  Chart.prototype.setData = function (data) {
    var u = this.u;
    u.batch(function () { u.setData(data, true); });
  };
  Chart.prototype.redraw = function () {
    var u = this.u;
    u.batch(function () { u.redraw(false, true); });
  };
  Chart.prototype.plotWidth = function () { return Math.max(100, this.u.bbox.width / (root.devicePixelRatio || 1)); };
  Chart.prototype.destroy = function () {
    if (this.ro) this.ro.disconnect();
    this.u.destroy();
  };

  function heightOf(cfg, w) {
    return cfg.heightFor ? cfg.heightFor(w) : (cfg.height || 220);
  }

  function axisValues(u, splits) {
    return splits.map(function (v) { return fmt(Math.abs(v) < 1e-13 ? 0 : v, 4); });
  }

  /** Drawing helpers for the charts' draw hooks (canvas pixels). */
  function px(u, x, y) {
    return [u.valToPos(x, "x", true), u.valToPos(y, "y", true)];
  }
  function withClip(u, fn) {
    var ctx = u.ctx;
    ctx.save();
    ctx.beginPath();
    ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    ctx.clip();
    fn(ctx, root.devicePixelRatio || 1);
    ctx.restore();
  }
  function vLine(u, x, color, dash) {
    withClip(u, function (ctx, r) {
      var X = u.valToPos(x, "x", true);
      ctx.strokeStyle = color;
      ctx.lineWidth = 1.2 * r;
      ctx.setLineDash((dash || []).map(function (d) { return d * r; }));
      ctx.beginPath();
      ctx.moveTo(X, u.bbox.top);
      ctx.lineTo(X, u.bbox.top + u.bbox.height);
      ctx.stroke();
    });
  }
  function hLine(u, y, color, dash, width) {
    withClip(u, function (ctx, r) {
      var Y = u.valToPos(y, "y", true);
      ctx.strokeStyle = color;
      ctx.lineWidth = (width || 1) * r;
      ctx.setLineDash((dash || []).map(function (d) { return d * r; }));
      ctx.beginPath();
      ctx.moveTo(u.bbox.left, Y);
      ctx.lineTo(u.bbox.left + u.bbox.width, Y);
      ctx.stroke();
    });
  }
  function marker(u, x, y, shape, fill, size, edge) {
    var ctx = u.ctx, r = root.devicePixelRatio || 1, p = px(u, x, y), s = (size || 8) * r;
    ctx.save();
    ctx.setLineDash([]);
    ctx.fillStyle = fill;
    ctx.strokeStyle = edge || "#000";
    ctx.lineWidth = 1 * r;
    ctx.beginPath();
    if (shape === "square") ctx.rect(p[0] - s / 2, p[1] - s / 2, s, s);
    else ctx.arc(p[0], p[1], s / 2, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  function legend(items) {
    return h("div", { class: "il-legend" }, items.map(function (it) {
      var sw;
      if (it.marker) {
        sw = h("span", { class: "il-swatch-mark il-" + it.marker, style: "background:" + it.color });
      } else {
        sw = h("span", { class: "il-swatch", style: "border-top: 2px " + (it.dash || "solid") + " " + it.color });
      }
      return h("span", { class: "il-legend-item" + (it.cls ? " " + it.cls : "") }, [sw, h("span", { html: it.label })]);
    }));
  }

  function messageBox() {
    return h("div", { class: "il-messages", role: "status", "aria-live": "polite" });
  }
  function setMessages(box, list) {
    box.innerHTML = "";
    list.forEach(function (m) {
      box.appendChild(h("div", { class: "il-msg il-msg-" + (m.kind || "note"), html: m.html }));
    });
    box.style.display = list.length ? "" : "none";
  }
  function esc(s) {
    return String(s).replace(/[&<>"]/g, function (c) { return { "&": "&amp;", "<": "&lt;", ">": "&gt;", "\"": "&quot;" }[c]; });
  }

  /** The "copy link" control: a button and a read-only box showing the link. */
  function copyLinkControl(getHashValues, view) {
    var out = h("input", { type: "text", readonly: true, class: "il-link", "aria-label": "link to this state" });
    var status = h("span", { class: "il-copy-status", role: "status" });
    var btn = h("button", { type: "button", class: "il-button", "data-control": "copy-link" }, ["copy link"]);
    btn.addEventListener("click", function () {
      var hash = formatHash(root.location ? root.location.hash : "", getHashValues());
      var base = root.location ? String(root.location.href).split("#")[0] : "";
      var url = base + hash;
      view.writingHash = true;
      try {
        if (root.history && root.history.replaceState) root.history.replaceState(null, "", hash);
        else root.location.hash = hash;
      } catch (err) {
        try { root.location.hash = hash; } catch (err2) { /* the box below still shows it */ }
      }
      view.writingHash = false;
      out.value = url;
      out.style.display = "";
      var done = function () { status.textContent = "link copied"; };
      var manual = function () { out.select(); status.textContent = "copy the link from the box"; };
      try {
        if (root.navigator && root.navigator.clipboard && root.navigator.clipboard.writeText) {
          root.navigator.clipboard.writeText(url).then(done, manual);
        } else {
          manual();
        }
      } catch (err) {
        manual();
      }
    });
    out.style.display = "none";
    view.linkBox = { reset: function () { if (out.style.display !== "none") { out.style.display = "none"; status.textContent = ""; } } };
    return h("div", { class: "il-actions" }, [btn, status, out]);
  }

  function setData(el, attrs) {
    Object.keys(attrs).forEach(function (k) {
      var v = attrs[k];
      el.setAttribute("data-" + k, typeof v === "number" ? plainDecimal(v) : (v === null || v === undefined ? "" : String(v)));
    });
  }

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

  /** Solve and draw at most about once per animation frame: a change after a quiet frame
   * is drawn at once (so it shows in the next frame), changes that come faster (a slider
   * being dragged) are coalesced into one recompute in the next animation frame. */
  var FRAME_MS = 1000 / 60;
  function Scheduler(run) {
    var pending = 0, lastEnd = -Infinity;
    var raf = root.requestAnimationFrame ? root.requestAnimationFrame.bind(root) : function (f) { return setTimeout(f, 0); };
    var caf = root.cancelAnimationFrame ? root.cancelAnimationFrame.bind(root) : clearTimeout;
    var clock = root.performance || Date;
    function go() { pending = 0; run(); lastEnd = clock.now(); }
    return {
      request: function () {
        if (pending) return;
        if (clock.now() - lastEnd >= FRAME_MS) go();
        else pending = raf(go);
      },
      now: function () { if (pending) { caf(pending); pending = 0; } go(); },
      cancel: function () { if (pending) caf(pending); pending = 0; }
    };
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

  // ------------------------------------------------------------------ base view
  function BaseView(el, kind, options) {
    this.el = el;
    this.kind = kind;
    this.options = options || {};
    this.presets = this.options.presets || {};
    this.exact = this.options.exact || {};
    this.spec = specFor(this.options.spec);
    this.onChange = typeof this.options.onChange === "function" ? this.options.onChange : null;
    this.charts = [];
    this.cleanups = [];
    this.writingHash = false;
    this.lastMs = 0;
    el.classList.add("il-explorer", "il-" + kind);
    el.setAttribute("data-impactlab-explorer", kind);
    el.setAttribute("data-ready", "false");
    el.innerHTML = "";
    var self = this;
    this.scheduler = Scheduler(function () { self.recompute(); });
  }
  BaseView.prototype.listen = function (target, type, fn) {
    target.addEventListener(type, fn);
    this.cleanups.push(function () { target.removeEventListener(type, fn); });
  };
  BaseView.prototype.changed = function () {
    this.el.setAttribute("data-ready", "false");
    this.scheduler.request();
  };
  BaseView.prototype.recompute = function () {
    var t0 = (root.performance || Date).now();
    this.el.setAttribute("data-ready", "false");
    if (this.linkBox && this.kind !== "field") this.linkBox.reset();
    try {
      this.compute();
      this.draw();
      this.el.removeAttribute("data-error");
    } catch (err) {
      this.el.setAttribute("data-error", err.message);
      this.showError(err);
    }
    this.lastMs = (root.performance || Date).now() - t0;
    this.el.setAttribute("data-update-ms", this.lastMs.toFixed(3));
    this.el.setAttribute("data-ready", "true");
    if (this.onChange) {
      try { this.onChange(this.getState()); } catch (err) { /* the caller's problem */ }
    }
  };
  BaseView.prototype.showError = function (err) {
    setMessages(this.msgs, (this.hashErrors || []).map(function (m) { return { kind: "error", html: esc(m) }; })
      .concat([{ kind: "error", html: "Could not compute these parameters: " + esc(err.message) }]));
  };
  BaseView.prototype.readHash = function () {
    if (!this.options.useHash || !root.location) return { values: {}, errors: [], found: false };
    return parseHash(root.location.hash, this.hashKeys());
  };
  BaseView.prototype.watchHash = function () {
    if (!this.options.useHash || !root.addEventListener) return;
    var self = this;
    this.listen(root, "hashchange", function () {
      if (self.writingHash) return;
      var hv = self.readHash();
      if (!hv.found) return;
      self.hashErrors = hv.errors;
      self.applyHash(hv.values);
      self.scheduler.now();
    });
  };
  BaseView.prototype.destroy = function () {
    this.scheduler.cancel();
    if (this.stopPlay) this.stopPlay();
    this.cleanups.forEach(function (f) { f(); });
    this.charts.forEach(function (c) { c.destroy(); });
    this.charts = [];
    this.el.innerHTML = "";
    var el = this.el;
    Array.prototype.slice.call(el.attributes).forEach(function (a) {
      if (a.name.slice(0, 5) === "data-") el.removeAttribute(a.name);
    });
    el.classList.remove("il-explorer", "il-" + this.kind);
  };

  function checkedParams(view, obj, allowed) {
    var out = {};
    Object.keys(obj).forEach(function (k) {
      if (allowed.indexOf(k) < 0) {
        throw new Error("unknown parameter " + k + "; use " + allowed.join(", "));
      }
      var base = k.replace(/[12]$/, "");
      out[k] = checkValue(k, obj[k], view.spec[base]);
    });
    return out;
  }

  function initialParams(view, defaults, names, given) {
    var p = {};
    names.forEach(function (k) { p[k] = defaults[k]; });
    var errs = [];
    Object.keys(given || {}).forEach(function (k) {
      if (names.indexOf(k) < 0) return;
      try { p[k] = checkValue(k, given[k], view.spec[k.replace(/[12]$/, "")]); } catch (e) { errs.push(e.message); }
    });
    return { params: p, errors: errs };
  }

  // ================================================================== the explorer
  function ExplorerView(el, options) {
    BaseView.call(this, el, "explorer", options);
    var self = this, o = this.options, presets = this.presets;
    var start = o.preset && presets[o.preset] ? presets[o.preset] : (presets.fig6 || { mu: 0.5, K: 0.01, zeta: 0.5 });
    var init = initialParams(this, { mu: start.mu, K: start.K, zeta: start.zeta, V: 0.03 }, ["mu", "K", "zeta", "V"], o.params);
    this.p = init.params;
    this.method = METHODS.indexOf(o.method) >= 0 ? o.method : "fd-hermite";
    this.exactOn = o.exactOn !== false;
    var hv = this.readHash();
    this.hashErrors = init.errors.concat(hv.errors);
    this.applyHash(hv.values, true);

    this.rows = {};
    ["mu", "K", "zeta", "V"].forEach(function (k) {
      self.rows[k] = paramRow(k, self.spec[k], self.p[k], function (x) { self.p[k] = x; self.syncPreset(); self.changed(); });
    });
    this.preset = presetSelect(presets, matchingPreset(presets, this.p, o.preset), function (name) {
      var q = presets[name];
      ["mu", "K", "zeta"].forEach(function (k) { self.p[k] = q[k]; self.rows[k].set(q[k]); });
      self.changed();
    });
    this.methodSel = h("select", { class: "il-select", "data-control": "method" },
      METHODS.map(function (m) { return h("option", { value: m, text: m }); }));
    this.methodSel.value = this.method;
    this.methodSel.addEventListener("change", function () { self.method = self.methodSel.value; self.changed(); });
    this.exactBox = h("input", { type: "checkbox", "data-control": "exact" });
    this.exactBox.checked = this.exactOn;
    this.exactBox.addEventListener("change", function () { self.exactOn = self.exactBox.checked; self.changed(); });
    var exactLabel = h("label", { class: "il-check" }, [this.exactBox, " exact solution (dashed)"]);

    this.msgs = messageBox();
    this.legendBox = h("div");
    this.boxP = h("div", { class: "il-plot", "data-plot": "p0", role: "img", "aria-label": "contrecoup pressure P(0,t)/V against time t; the numbers are in the table below" });
    this.boxA = h("div", { class: "il-plot", "data-plot": "accel", role: "img", "aria-label": "container acceleration A/V against time t; the numbers are in the table below" });
    this.readout = h("div", { class: "il-readout" });
    el.appendChild(controls([wide(controlRow("paper's case", this.preset))], [
      h("div", { class: "il-col" }, [this.rows.mu.row, this.rows.K.row, controlRow("method", this.methodSel)]),
      h("div", { class: "il-col" }, [this.rows.zeta.row, this.rows.V.row,
                                     h("div", { class: "il-row" }, [h("span", { class: "il-label", text: "overlay" }), h("div", { class: "il-inputs" }, [exactLabel])])])
    ]));
    el.appendChild(this.msgs);
    el.appendChild(this.legendBox);
    el.appendChild(this.boxP);
    el.appendChild(this.boxA);
    el.appendChild(this.readout);
    // the link carries the state in the page's hash: only where the page's URL is this
    // page's (the book, the demo), not in a notebook
    if (o.useHash) el.appendChild(copyLinkControl(function () { return self.hashValues(); }, this));

    var xr = function () { return [0, self.xMax || 1]; };
    this.chartP = new Chart(this.boxP, {
      height: 210, sync: nextId("sync"), xRange: xr, yLabel: "P(0,t)/V (contrecoup)", hideXTicks: false,
      series: [{ label: "finite differences", stroke: COLORS.fd, width: 1.5 },
               { label: "exact", stroke: COLORS.exact, width: 1, dash: [6, 4] }],
      draw: function (u) { self.drawP(u); }, onResize: function () { self.changed(); }
    });
    this.chartA = new Chart(this.boxA, {
      height: 230, sync: this.chartP.cfg.sync, xRange: xr, xLabel: "t (units of ℓ/c)", yLabel: "A/V = u_tt/V",
      series: [{ label: "finite differences", stroke: COLORS.fd, width: 1.5 },
               { label: "exact", stroke: COLORS.exact, width: 1, dash: [6, 4] },
               { label: "rigid body, eq. (14)", stroke: COLORS.rigid, width: 1.6, dash: [2, 3] }],
      draw: function (u) { self.drawA(u); }
    });
    this.charts.push(this.chartP, this.chartA);
    this.watchHash();
    this.scheduler.now();
  }
  ExplorerView.prototype = Object.create(BaseView.prototype);

  ExplorerView.prototype.hashKeys = function () {
    var s = this.spec;
    return { mu: { spec: s.mu }, K: { spec: s.K }, zeta: { spec: s.zeta }, V: { spec: s.V }, method: { choices: METHODS } };
  };
  ExplorerView.prototype.applyHash = function (values, initial) {
    var self = this;
    Object.keys(values).forEach(function (k) {
      if (k === "method") { self.method = values[k]; if (self.methodSel) self.methodSel.value = values[k]; return; }
      self.p[k] = values[k];
      if (!initial && self.rows) self.rows[k].set(values[k]);
    });
    if (!initial) this.syncPreset();
  };
  ExplorerView.prototype.hashValues = function () {
    var o = { mu: this.p.mu, K: this.p.K, zeta: this.p.zeta, V: this.p.V };
    if (this.method !== "fd-hermite") o.method = this.method;
    return o;
  };
  ExplorerView.prototype.syncPreset = function () {
    this.preset.value = matchingPreset(this.presets, this.p, this.preset.value);
  };
  ExplorerView.prototype.setParams = function (obj) {
    var v = checkedParams(this, obj || {}, ["mu", "K", "zeta", "V"]), self = this;
    Object.keys(v).forEach(function (k) { self.p[k] = v[k]; self.rows[k].set(v[k]); });
    this.syncPreset();
    this.scheduler.now();
  };

  ExplorerView.prototype.compute = function () {
    var p = { mu: this.p.mu, K: this.p.K, zeta: this.p.zeta, V: this.p.V };
    var r = this.result = solveLive(p, this.method);
    var rig = this.rigid = rigidInfo(p);
    var exName = exactFor(this.presets, this.exact, p);
    this.exactName = exName;
    this.ex = this.exactOn && exName ? this.exact[exName] : null;
    var raw = r.raw, V = p.V, W = Math.round(this.chartA.plotWidth());
    this.xMax = r.tStop * (r.contactEnded ? 1.03 : 1.0);
    var dP = decimate(raw.t, raw.P0, 0, r.N, W), dA = decimate(raw.t, raw.a, 0, r.N, W);
    // the rigid body (eq. (14)) on [0, min(t_stop, its own contact end)], 600 points
    var rEnd = rig.duration === null ? r.tStop : Math.min(r.tStop, rig.duration);
    var rt = new Float64Array(600);
    for (var i = 0; i < 600; i++) rt[i] = rEnd * i / 599;
    var ry = solver().rigidAcceleration(p, rt);
    for (i = 0; i < 600; i++) ry[i] /= V;
    var lists = { P: [{ x: dP.x, y: dP.y, scale: 1 / V }], A: [{ x: dA.x, y: dA.y, scale: 1 / V }] };
    if (this.ex) {
      var et = this.ex.t, n = et.length;
      var eP = decimate(et, this.ex.P0, 0, n, W), eA = decimate(et, this.ex.a, 0, n, W);
      lists.P.push({ x: eP.x, y: eP.y }); lists.A.push({ x: eA.x, y: eA.y });
    } else {
      lists.P.push({ x: [], y: [] }); lists.A.push({ x: [], y: [] });
    }
    lists.A.push({ x: rt, y: ry });
    this.dataP = joinSeries(lists.P);
    this.dataA = joinSeries(lists.A);
  };

  ExplorerView.prototype.drawP = function (u) {
    var r = this.result;
    if (!r) return;
    hLine(u, 0, "rgba(0,0,0,0.25)", [], 1);
    if (r.contactEnded) vLine(u, r.tStop, "#404040", [6, 3, 1.5, 3]);
    marker(u, r.p0Min.t, r.p0Min.value, "circle", COLORS.mark, 9, COLORS.mark);
  };
  ExplorerView.prototype.drawA = function (u) {
    var r = this.result;
    if (!r) return;
    hLine(u, 0, "rgba(0,0,0,0.25)", [], 1);
    if (r.contactEnded) vLine(u, r.tStop, "#404040", [6, 3, 1.5, 3]);
    marker(u, r.accelPeak.t, r.accelPeak.value, "square", COLORS.mark, 9, COLORS.mark);
  };

  ExplorerView.prototype.draw = function () {
    var r = this.result, p = r.params, el = this.el;
    var items = [{ label: "finite differences", color: COLORS.fd }];
    if (this.ex) items.push({ label: "exact", color: COLORS.exact, dash: "dashed" });
    items.push({ label: "rigid body, eq. (14)", color: COLORS.rigid, dash: "dotted" },
               { label: "most negative P(0,t)/V", color: COLORS.mark, marker: "circle" },
               { label: "peak |A/V|", color: COLORS.mark, marker: "square" });
    if (r.contactEnded) items.push({ label: "end of contact", color: "#404040", dash: "dashed" });
    this.legendBox.innerHTML = "";
    this.legendBox.appendChild(legend(items));
    this.chartP.setData(this.dataP);
    this.chartA.setData(this.dataA);
    this.readout.innerHTML = this.readoutHtml();
    var notes = this.hashErrors.map(function (m) { return { kind: "error", html: esc(m) }; });
    if (!r.contactEnded) notes.push({ kind: "warn", html: notEndedNote(r, this.rigid) });
    if (this.exactOn && !this.exactName) {
      notes.push({ kind: "note", html: Object.keys(this.exact).length
        ? "The exact overlay is not available for these parameters: this page carries the exact solution of the paper's cases only (" +
          Object.keys(this.exact).map(esc).join(", ") + "); pick one in the list to see it."
        : "The exact overlay is not available: this page carries no exact solutions." });
    }
    setMessages(this.msgs, notes);
    var attrs = { mu: p.mu, K: p.K, zeta: p.zeta, V: p.V, method: r.method, dt: r.dt, preset: this.preset.value,
                  exact: this.ex ? this.exactName : "" };
    var res = resultAttrs(r, "");
    Object.keys(res).forEach(function (k) { attrs[k] = res[k]; });
    setData(el, attrs);
  };

  ExplorerView.prototype.readoutHtml = function () {
    var r = this.result, p = r.params, rig = this.rigid, ex = this.ex;
    var cols = ["finite differences<br><span class='il-sub'>" + esc(r.method) + ", dt = " + fmt(r.dt) + "</span>"];
    if (ex) cols.push("exact");
    cols.push("rigid body");
    var rows = [
      ["contact duration", [contactText(r)]],
      ["peak |A/V|", [fmt(r.accelPeakAbs) + " at t = " + fmt(r.accelPeak.t)]],
      ["most negative P(0,t)/V", [fmt(r.p0Min.value) + " at t = " + fmt(r.p0Min.t)]]
    ];
    if (ex) {
      rows[0][1].push(ex.contact_duration === null || ex.contact_duration === undefined ? "not ended" : fmt(ex.contact_duration));
      rows[1][1].push(fmt(Math.abs(ex.accel_peak)) + " at t = " + fmt(ex.t_accel_peak));
      rows[2][1].push(fmt(ex.p0_min) + " at t = " + fmt(ex.t_p0_min));
    }
    rows[0][1].push(rig.duration !== null ? fmt(rig.duration) : "never rebounds (α ≥ 1)");
    rows[1][1].push(rig.peak ? fmt(Math.abs(rig.peak.value) / p.V) + " at t = " + fmt(rig.peak.t) : "–");
    rows[2][1].push("(no fluid)");
    var head = "<tr><th></th>" + cols.map(function (c) { return "<th>" + c + "</th>"; }).join("") + "</tr>";
    var body = rows.map(function (row) {
      return "<tr><th scope='row'>" + row[0] + "</th>" + row[1].map(function (v) { return "<td>" + v + "</td>"; }).join("") + "</tr>";
    }).join("");
    var Om2 = p.K * p.mu, om = Math.sqrt(Om2 / (1 + p.mu)), al = p.zeta / Math.sqrt(1 + p.mu);
    var top = "<div class='il-params'><b>μ = " + fmt(p.mu, 3) + ", K = " + fmt(p.K, 3) + ", ζ = " + fmt(p.zeta, 3) +
      "</b> (Ω² = Kμ = " + fmt(Om2, 3) + "; rigid body ω = " + fmt(om, 3) + ", α = " + fmt(al, 3) +
      "). The curves are P/V and A/V, the same for every V (the model is linear).</div>";
    var c = PAPER_PHYSICAL.c, v0 = p.V * c;
    var aG = r.accelPeakAbs * (c * v0 / PAPER_PHYSICAL.l) / G0;
    var pKpa = r.p0Min.value * (PAPER_PHYSICAL.rho * c * v0) / 1e3;
    var phys = "<div class='il-phys'>With the paper's estimates (c = " + fmt(c, 6) + " m/s, ℓ = " + fmt(1e3 * PAPER_PHYSICAL.l, 6) +
      " mm, ρ = " + fmt(PAPER_PHYSICAL.rho, 6) + " kg/m³), V = " + fmt(p.V, 3) + " is an impact speed of " + fmt(v0, 3) +
      " m/s: peak acceleration " + fmt(aG, 3) + " g, most negative contrecoup pressure " + fmt(pKpa, 3) +
      " kPa (finite differences).</div>";
    return top + "<div class='il-table-wrap'><table class='il-table'>" + head + body + "</table></div>" + phys;
  };

  ExplorerView.prototype.getState = function () {
    var r = this.result;
    return {
      kind: "explorer",
      params: { mu: this.p.mu, K: this.p.K, zeta: this.p.zeta, V: this.p.V },
      method: this.method, preset: this.preset ? this.preset.value : "", exact: !!this.ex,
      results: r ? {
        contactDuration: r.contactDuration, contactEnded: r.contactEnded, tStop: r.tStop,
        p0Min: r.p0Min.value, tP0Min: r.p0Min.t, accelPeak: r.accelPeakAbs, tAccelPeak: r.accelPeak.t
      } : null,
      updateMs: this.lastMs
    };
  };

  // ================================================================== the comparison
  function interpolatedParams(p1, p2, n) {
    var out = [];
    if (n < 2) return out;
    for (var i = 0; i < n; i++) {
      var s = i / (n - 1);
      out.push({ mu: Math.exp((1 - s) * Math.log(p1.mu) + s * Math.log(p2.mu)),
                 K: Math.exp((1 - s) * Math.log(p1.K) + s * Math.log(p2.K)),
                 zeta: (1 - s) * p1.zeta + s * p2.zeta, V: 1 });
    }
    return out;
  }

  var CMP_NAMES = ["mu1", "K1", "zeta1", "mu2", "K2", "zeta2"];

  function ComparisonView(el, options) {
    BaseView.call(this, el, "comparison", options);
    var self = this, o = this.options, presets = this.presets;
    this.labels = o.labels || ["case 1", "case 2"];
    var c1 = presets.table1 || { mu: 0.5, K: 0.01, zeta: 0.5 }, c2 = presets.table2 || { mu: 5, K: 0.01, zeta: 0.5 };
    var pre = o.presetsPicked || [];
    if (pre[0] && presets[pre[0]]) c1 = presets[pre[0]];
    if (pre[1] && presets[pre[1]]) c2 = presets[pre[1]];
    var init = initialParams(this, { mu1: c1.mu, K1: c1.K, zeta1: c1.zeta, mu2: c2.mu, K2: c2.K, zeta2: c2.zeta },
                             CMP_NAMES, o.params);
    this.q = init.params;
    this.V = 1;
    if (o.params && o.params.V !== undefined) {
      if (typeof o.params.V === "number" && isFinite(o.params.V) && o.params.V > 0) this.V = o.params.V;
      else init.errors.push("V must be a positive number, got " + String(o.params.V));
    }
    this.method = METHODS.indexOf(o.method) >= 0 ? o.method : "fd-hermite";
    var hv = this.readHash();
    this.hashErrors = init.errors.concat(hv.errors);
    this.applyHash(hv.values, true);

    this.rows = {};
    this.presetSel = [];
    var cols = [0, 1].map(function (i) {
      var sfx = String(i + 1);
      ["mu", "K", "zeta"].forEach(function (k) {
        self.rows[k + sfx] = paramRow(k, self.spec[k], self.q[k + sfx], function (x) {
          self.q[k + sfx] = x; self.syncPreset(i); self.changed();
        }, sfx);
      });
      var sel = presetSelect(presets, matchingPreset(presets, self.caseParams(i), pre[i] || (i ? "table2" : "table1")), function (name) {
        var pp = presets[name];
        ["mu", "K", "zeta"].forEach(function (k) { self.q[k + sfx] = pp[k]; self.rows[k + sfx].set(pp[k]); });
        self.changed();
      });
      sel.setAttribute("data-control", "preset" + sfx);
      self.presetSel.push(sel);
      return h("div", { class: "il-col" }, [
        h("div", { class: "il-case-title", style: "color:" + (i ? COLORS.case2 : COLORS.case1), text: self.labels[i] }),
        stacked(controlRow("paper's case", sel)), self.rows["mu" + sfx].row, self.rows["K" + sfx].row, self.rows["zeta" + sfx].row
      ]);
    });
    this.msgs = messageBox();
    this.boxP = h("div", { class: "il-plot", "data-plot": "p0", role: "img", "aria-label": "contrecoup pressure P(0,t)/V against time t; the numbers are in the table below" });
    this.boxA = h("div", { class: "il-plot", "data-plot": "accel", role: "img", "aria-label": "container acceleration A/V against time t; the numbers are in the table below" });
    this.boxS = h("div", { class: "il-plot", "data-plot": "plane", role: "img", "aria-label": "most negative P(0,t)/V against peak |A/V|, one point per case" });
    this.readout = h("div", { class: "il-readout" });
    el.appendChild(controls([], cols));
    el.appendChild(this.msgs);
    el.appendChild(legend([{ label: esc(this.labels[0]), color: COLORS.case1 }, { label: esc(this.labels[1]), color: COLORS.case2 },
                           { label: "most negative P(0,t)/V", color: "#999", marker: "circle" },
                           { label: "peak |A/V|", color: "#999", marker: "square" },
                           { label: "cases in between (plane)", color: COLORS.path, dash: "dotted" }]));
    el.appendChild(h("div", { class: "il-cmp-grid" }, [
      h("div", { class: "il-cmp-curves" }, [this.boxP, this.boxA]),
      h("div", { class: "il-cmp-plane" }, [h("div", { class: "il-plot-title", text: "lower is a worse contrecoup pressure" }), this.boxS])
    ]));
    el.appendChild(this.readout);
    // the link carries the state in the page's hash: only where the page's URL is this
    // page's (the book, the demo), not in a notebook
    if (o.useHash) el.appendChild(copyLinkControl(function () { return self.hashValues(); }, this));

    var xr = function () { return [0, self.xMax || 1]; };
    var sync = nextId("sync");
    this.chartP = new Chart(this.boxP, {
      height: 200, sync: sync, xRange: xr, yLabel: "P(0,t)/V (contrecoup)",
      series: [{ label: this.labels[0], stroke: COLORS.case1 }, { label: this.labels[1], stroke: COLORS.case2 }],
      draw: function (u) { self.drawCurves(u, "P"); }, onResize: function () { self.changed(); }
    });
    this.chartA = new Chart(this.boxA, {
      height: 220, sync: sync, xRange: xr, xLabel: "t (units of ℓ/c)", yLabel: "A/V",
      series: [{ label: this.labels[0], stroke: COLORS.case1 }, { label: this.labels[1], stroke: COLORS.case2 }],
      draw: function (u) { self.drawCurves(u, "A"); }
    });
    this.chartS = new Chart(this.boxS, {
      height: 396, heightFor: function (w) {
        // beside the curves: as tall as they are; below them (a narrow column): squarer
        var stacked = w > 0.6 * (self.el.clientWidth || w);
        return stacked ? Math.round(Math.min(396, Math.max(260, 0.8 * w))) : 396;
      },
      cursor: false, xLabel: "peak |A/V| (acceleration)", yLabel: "most negative P(0,t)/V",
      xRange: function () { return [0, self.planeX || 1]; },
      yRange: function () { return [self.planeY || -1, 0]; },
      series: [{ label: "", stroke: "transparent" }],
      draw: function (u) { self.drawPlane(u); }
    });
    this.charts.push(this.chartP, this.chartA, this.chartS);
    this.watchHash();
    this.scheduler.now();
  }
  ComparisonView.prototype = Object.create(BaseView.prototype);

  ComparisonView.prototype.caseParams = function (i) {
    var s = String(i + 1);
    return { mu: this.q["mu" + s], K: this.q["K" + s], zeta: this.q["zeta" + s], V: this.V };
  };
  ComparisonView.prototype.hashKeys = function () {
    var s = this.spec, o = {};
    CMP_NAMES.forEach(function (k) { o[k] = { spec: s[k.replace(/[12]$/, "")] }; });
    return o;
  };
  ComparisonView.prototype.applyHash = function (values, initial) {
    var self = this;
    Object.keys(values).forEach(function (k) {
      self.q[k] = values[k];
      if (!initial && self.rows) self.rows[k].set(values[k]);
    });
    if (!initial) { this.syncPreset(0); this.syncPreset(1); }
  };
  ComparisonView.prototype.hashValues = function () {
    var self = this, o = {};
    CMP_NAMES.forEach(function (k) { o[k] = self.q[k]; });
    return o;
  };
  ComparisonView.prototype.syncPreset = function (i) {
    this.presetSel[i].value = matchingPreset(this.presets, this.caseParams(i), this.presetSel[i].value);
  };
  ComparisonView.prototype.setParams = function (obj) {
    var v = checkedParams(this, obj || {}, CMP_NAMES), self = this;
    Object.keys(v).forEach(function (k) { self.q[k] = v[k]; self.rows[k].set(v[k]); });
    this.syncPreset(0); this.syncPreset(1);
    this.scheduler.now();
  };

  ComparisonView.prototype.compute = function () {
    var self = this, ps = [this.caseParams(0), this.caseParams(1)];
    this.results = ps.map(function (p) { return solveLive(p, self.method); });
    var mids = interpolatedParams(ps[0], ps[1], PATH_POINTS + 2).slice(1, -1);
    this.path = mids.map(function (p) { return solveLive(p, "fd-improved", { dt: 0.05 }); });
    var W = Math.round(this.chartA.plotWidth());
    this.xMax = Math.max(this.results[0].tStop, this.results[1].tStop);
    var lp = [], la = [];
    this.results.forEach(function (r) {
      var raw = r.raw, V = r.params.V;
      var dP = decimate(raw.t, raw.P0, 0, r.N, W), dA = decimate(raw.t, raw.a, 0, r.N, W);
      lp.push({ x: dP.x, y: dP.y, scale: 1 / V });
      la.push({ x: dA.x, y: dA.y, scale: 1 / V });
    });
    this.dataP = joinSeries(lp);
    this.dataA = joinSeries(la);
    var chain = [this.results[0]].concat(this.path, [this.results[1]]);
    this.chainXY = chain.map(function (r) { return [r.accelPeakAbs, r.p0Min.value]; });
    var xs = this.chainXY.map(function (q) { return q[0]; }), ys = this.chainXY.map(function (q) { return q[1]; });
    this.planeX = 1.3 * Math.max.apply(null, xs);
    var ymin = Math.min.apply(null, ys);
    this.planeY = ymin < 0 ? 1.2 * ymin : -1e-3;
    var a = [this.results[0].accelPeakAbs, this.results[1].accelPeakAbs];
    var p = [this.results[0].p0Min.value, this.results[1].p0Min.value];
    this.verdict = verdictSentences(this.labels, a, p);
  };

  ComparisonView.prototype.drawCurves = function (u, which) {
    if (!this.results) return;
    hLine(u, 0, "rgba(0,0,0,0.25)", [], 1);
    this.results.forEach(function (r, i) {
      var c = i ? COLORS.case2 : COLORS.case1;
      if (which === "P") marker(u, r.p0Min.t, r.p0Min.value, "circle", c, 8);
      else marker(u, r.accelPeak.t, r.accelPeak.value, "square", c, 8);
    });
  };
  ComparisonView.prototype.drawPlane = function (u) {
    if (!this.chainXY) return;
    var ctx = u.ctx, r = root.devicePixelRatio || 1, pts = this.chainXY, self = this;
    hLine(u, pts[0][1], COLORS.case1, [5, 4], 1);
    withClip(u, function () {
      ctx.strokeStyle = COLORS.path;
      ctx.lineWidth = 1.3 * r;
      ctx.setLineDash([2 * r, 3 * r]);
      ctx.beginPath();
      pts.forEach(function (q, i) {
        var P = px(u, q[0], q[1]);
        if (i) ctx.lineTo(P[0], P[1]); else ctx.moveTo(P[0], P[1]);
      });
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = COLORS.path;
      pts.slice(1, -1).forEach(function (q) {
        var P = px(u, q[0], q[1]);
        ctx.beginPath(); ctx.arc(P[0], P[1], 2 * r, 0, 2 * Math.PI); ctx.fill();
      });
    });
    var amax = Math.max(pts[0][0], pts[pts.length - 1][0]);
    [0, pts.length - 1].forEach(function (j, i) {
      var q = pts[j], c = i ? COLORS.case2 : COLORS.case1;
      marker(u, q[0], q[1], "circle", c, 12);
      var P = px(u, q[0], q[1]), right = q[0] >= amax;
      ctx.save();
      ctx.fillStyle = c;
      ctx.font = (12 * r) + "px system-ui, sans-serif";
      ctx.textAlign = right ? "right" : "left";
      ctx.fillText(self.labels[i], P[0] + (right ? -9 : 9) * r, P[1] + (right ? 18 : -8) * r);
      ctx.restore();
    });
  };

  ComparisonView.prototype.draw = function () {
    var r1 = this.results[0], r2 = this.results[1], el = this.el, L = this.labels, v = this.verdict;
    this.chartP.setData(this.dataP);
    this.chartA.setData(this.dataA);
    this.chartS.setData([[0, this.planeX], [null, null]]);
    var s = v.summary;
    var rows = [
      ["μ", fmt(r1.params.mu), fmt(r2.params.mu), fmt(r2.params.mu / r1.params.mu)],
      ["K", fmt(r1.params.K), fmt(r2.params.K), fmt(r2.params.K / r1.params.K)],
      ["ζ", fmt(r1.params.zeta), fmt(r2.params.zeta), ""],
      ["contact duration", contactText(r1), contactText(r2), ""],
      ["peak |A/V|", fmt(r1.accelPeakAbs) + " at t = " + fmt(r1.accelPeak.t), fmt(r2.accelPeakAbs) + " at t = " + fmt(r2.accelPeak.t), fmt(s.accelRatio)],
      ["most negative P(0,t)/V", fmt(r1.p0Min.value) + " at t = " + fmt(r1.p0Min.t), fmt(r2.p0Min.value) + " at t = " + fmt(r2.p0Min.t), fmt(s.p0Ratio)]
    ];
    var head = "<tr><th></th><th>" + esc(L[0]) + "</th><th>" + esc(L[1]) + "</th><th>" + esc(L[1]) + " / " + esc(L[0]) + "</th></tr>";
    var body = rows.map(function (q) {
      return "<tr><th scope='row'>" + q[0] + "</th><td>" + q[1] + "</td><td>" + q[2] + "</td><td>" + q[3] + "</td></tr>";
    }).join("");
    this.readout.innerHTML = "<div class='il-table-wrap'><table class='il-table'>" + head + body + "</table></div>" +
      v.sentences.map(function (t) { return "<p class='il-verdict'>" + esc(t) + "</p>"; }).join("");
    var notes = this.hashErrors.map(function (m) { return { kind: "error", html: esc(m) }; });
    this.results.forEach(function (r, i) {
      if (!r.contactEnded) notes.push({ kind: "warn", html: esc(L[i]) + ": " + notEndedNote(r, rigidInfo(r.params)) });
    });
    setMessages(this.msgs, notes);
    var attrs = { V: this.V, method: this.method, "accel-ratio": s.accelRatio, "p0-ratio": s.p0Ratio,
                  "lower-accel": String(s.lowerAccel + 1), "pressure-not-lower": s.pressureNotLower ? "true" : "false",
                  preset1: this.presetSel[0].value, preset2: this.presetSel[1].value };
    var q = this.q;
    CMP_NAMES.forEach(function (k) { attrs[k] = q[k]; });
    [r1, r2].forEach(function (r, i) {
      var ra = resultAttrs(r, String(i + 1));
      Object.keys(ra).forEach(function (k) { attrs[k] = ra[k]; });
    });
    setData(el, attrs);
  };

  ComparisonView.prototype.getState = function () {
    var self = this, params = {};
    CMP_NAMES.forEach(function (k) { params[k] = self.q[k]; });
    params.V = this.V;
    return {
      kind: "comparison", params: params, method: this.method,
      presets: this.presetSel ? [this.presetSel[0].value, this.presetSel[1].value] : ["", ""],
      results: this.results ? this.results.map(function (r) {
        return { contactDuration: r.contactDuration, contactEnded: r.contactEnded, p0Min: r.p0Min.value, tP0Min: r.p0Min.t,
                 accelPeak: r.accelPeakAbs, tAccelPeak: r.accelPeak.t };
      }) : null,
      summary: this.verdict ? this.verdict.summary : null,
      verdict: this.verdict ? this.verdict.sentences : null,
      updateMs: this.lastMs
    };
  };

  // ================================================================== the field view
  /** RdBu_r (matplotlib), blue for negative, red for positive. */
  var RDBU_R = ["#053061", "#2166ac", "#4393c3", "#92c5de", "#d1e5f0", "#f7f7f7", "#fddbc7", "#f4a582", "#d6604d", "#b2182b", "#67001f"];
  var RDBU_RGB = RDBU_R.map(function (c) { return [parseInt(c.slice(1, 3), 16), parseInt(c.slice(3, 5), 16), parseInt(c.slice(5, 7), 16)]; });
  function colour(s, out, k) {
    s = Math.min(Math.max(s, 0), 1) * (RDBU_RGB.length - 1);
    var i = Math.min(Math.floor(s), RDBU_RGB.length - 2), f = s - i, a = RDBU_RGB[i], b = RDBU_RGB[i + 1];
    out[k] = a[0] + f * (b[0] - a[0]); out[k + 1] = a[1] + f * (b[1] - a[1]); out[k + 2] = a[2] + f * (b[2] - a[2]); out[k + 3] = 255;
  }

  function FieldView(el, options) {
    BaseView.call(this, el, "field", options);
    var self = this, o = this.options, presets = this.presets;
    var start = o.preset && presets[o.preset] ? presets[o.preset] : (presets.fig4 || { mu: 0.5, K: 0.01, zeta: 0.05 });
    var init = initialParams(this, { mu: start.mu, K: start.K, zeta: start.zeta }, ["mu", "K", "zeta"], o.params);
    this.p = init.params;
    this.V = 1;
    this.tPin = (o.t !== undefined && o.t !== null && isFinite(o.t)) ? Number(o.t) : null;
    var hv = this.readHash();
    this.hashErrors = init.errors.concat(hv.errors);
    this.applyHash(hv.values, true);
    this.frame = 0;
    this.rows = {};
    ["mu", "K", "zeta"].forEach(function (k) {
      self.rows[k] = paramRow(k, self.spec[k], self.p[k], function (x) { self.p[k] = x; self.syncPreset(); self.paramsChanged(); });
    });
    this.preset = presetSelect(presets, matchingPreset(presets, this.p, o.preset), function (name) {
      var q = presets[name];
      ["mu", "K", "zeta"].forEach(function (k) { self.p[k] = q[k]; self.rows[k].set(q[k]); });
      self.paramsChanged();
    });
    this.timeRange = h("input", { type: "range", min: "0", max: String(FRAMES - 1), step: "1", value: "0",
                                  "data-control": "time", "aria-label": "time" });
    this.timeRange.addEventListener("input", function () {
      self.tPin = null;
      self.frame = parseInt(self.timeRange.value, 10);
      self.timeChanged();
    });
    this.playBtn = h("button", { type: "button", class: "il-button", "data-control": "play", "aria-label": "play" }, ["▶ play"]);
    this.playBtn.addEventListener("click", function () { if (self.playing) self.stopPlay(); else self.startPlay(); });
    this.timeLabel = h("span", { class: "il-time-label" });
    this.msgs = messageBox();
    this.title = h("div", { class: "il-plot-title" });
    this.boxH = h("div", { class: "il-plot", "data-plot": "heatmap", role: "img", "aria-label": "heat map of P(x,t)/V over x and t" });
    this.cbar = h("div", { class: "il-cbar" });
    this.boxX = h("div", { class: "il-plot", "data-plot": "profile", role: "img", "aria-label": "profile P(x,t)/V at the time shown, with its minimum and maximum over the contact" });
    this.profTitle = h("div", { class: "il-plot-title" });
    this.readout = h("div", { class: "il-readout" });
    el.appendChild(controls([wide(controlRow("paper's case", this.preset))], [
      h("div", { class: "il-col" }, [this.rows.mu.row, this.rows.K.row]),
      h("div", { class: "il-col" }, [this.rows.zeta.row])
    ]));
    var tId = nextId("time");
    this.timeRange.id = tId;
    el.appendChild(h("div", { class: "il-row il-time-row" }, [
      h("label", { for: tId, class: "il-label", text: "time" }),
      h("div", { class: "il-inputs" }, [this.timeRange, this.playBtn]), this.timeLabel
    ]));
    el.appendChild(this.msgs);
    el.appendChild(this.title);
    el.appendChild(h("div", { class: "il-field-grid" }, [
      h("div", { class: "il-field-heat" }, [h("div", { class: "il-plot-title", text: "P(x,t)/V over the contact (colour)" }), this.boxH, this.cbar]),
      h("div", { class: "il-field-prof" }, [this.profTitle, this.boxX,
        legend([{ label: "P(x,t)/V at the time shown", color: COLORS.mark }, { label: "min and max over the contact", color: "#999", dash: "dashed" }])])
    ]));
    el.appendChild(this.readout);
    if (o.useHash) el.appendChild(copyLinkControl(function () { return self.hashValues(); }, this));

    this.chartH = new Chart(this.boxH, {
      height: 300, heightFor: function (w) { return Math.round(Math.min(300, Math.max(220, 0.75 * w))); },
      cursor: false, xLabel: "t (units of ℓ/c)", yLabel: "x (0 = contrecoup, 1 = coup)",
      xRange: function () { return [0, self.tEnd || 1]; }, yRange: function () { return [0, 1]; },
      series: [{ label: "", stroke: "transparent" }],
      draw: function (u) { self.drawHeat(u); }
    });
    this.chartX = new Chart(this.boxX, {
      height: 300, heightFor: function (w) { return Math.round(Math.min(300, Math.max(220, 0.75 * w))); },
      cursor: false, xLabel: "x (0 = contrecoup, 1 = coup)", yLabel: "P(x,t)/V",
      xRange: function () { return [0, 1]; },
      yRange: function () { var v = 1.1 * (self.vmax || 1); return [-v, v]; },
      series: [{ label: "min", stroke: "#999", width: 1, dash: [5, 4] }, { label: "max", stroke: "#999", width: 1, dash: [5, 4] },
               { label: "P(x,t)/V", stroke: COLORS.mark, width: 1.8 }],
      draw: function (u) { self.drawProfile(u); }
    });
    this.charts.push(this.chartH, this.chartX);
    this.full = true;
    this.stopPlay = function () {
      self.playing = false;
      if (self.playRaf) (root.cancelAnimationFrame || clearTimeout)(self.playRaf);
      self.playRaf = 0;
      self.playBtn.textContent = "▶ play";
      self.playBtn.setAttribute("aria-label", "play");
    };
    this.watchHash();
    this.scheduler.now();
  }
  FieldView.prototype = Object.create(BaseView.prototype);
  /** The field view's keys in the URL hash: fmu, fK, fzeta and the time ft (not the
   * explorer's mu, K, zeta, so that one link can set both). */
  FieldView.prototype.hashKeys = function () {
    var s = this.spec;
    return { fmu: { spec: s.mu }, fK: { spec: s.K }, fzeta: { spec: s.zeta },
             ft: { spec: { lo: 0, hi: solver().DEFAULT_T_MAX || 6000 } } };
  };
  FieldView.prototype.applyHash = function (values, initial) {
    var self = this;
    Object.keys(values).forEach(function (k) {
      if (k === "ft") { self.tPin = values[k]; return; }
      var name = k.slice(1);
      self.p[name] = values[k];
      if (!initial && self.rows) self.rows[name].set(values[k]);
    });
    if (!initial) {
      this.syncPreset();
      if (values.fmu !== undefined || values.fK !== undefined || values.fzeta !== undefined) this.full = true;
    }
  };
  FieldView.prototype.hashValues = function () {
    return { fmu: this.p.mu, fK: this.p.K, fzeta: this.p.zeta, ft: this.tNow };
  };
  FieldView.prototype.syncPreset = function () { this.preset.value = matchingPreset(this.presets, this.p, this.preset.value); };
  FieldView.prototype.paramsChanged = function () { this.tPin = null; this.full = true; this.changed(); };
  FieldView.prototype.timeChanged = function () { this.changed(); };
  FieldView.prototype.setParams = function (obj) {
    var v = checkedParams(this, obj || {}, ["mu", "K", "zeta"]), self = this;
    Object.keys(v).forEach(function (k) { self.p[k] = v[k]; self.rows[k].set(v[k]); });
    this.syncPreset();
    this.tPin = null;
    this.full = true;
    this.scheduler.now();
  };
  /** Show the profile at time t exactly (within the window); the slider goes to the
   * nearest frame. */
  FieldView.prototype.setTime = function (t) {
    if (typeof t !== "number" || !isFinite(t)) throw new Error("t must be a finite number, got " + String(t));
    this.tPin = t;
    this.scheduler.now();
  };
  FieldView.prototype.startPlay = function () {
    var self = this, last = 0;
    if (this.frame >= FRAMES - 1) this.frame = 0;
    this.tPin = null;
    this.playing = true;
    this.playBtn.textContent = "❚❚ pause";
    this.playBtn.setAttribute("aria-label", "pause");
    var raf = root.requestAnimationFrame || function (f) { return setTimeout(function () { f(Date.now()); }, 16); };
    var tick = function (now) {
      if (!self.playing) return;
      if (!last) last = now;
      if (now - last >= PLAY_MS) {
        last = now;
        self.frame = Math.min(self.frame + 1, FRAMES - 1);
        self.timeRange.value = String(self.frame);
        self.recompute();
        if (self.frame >= FRAMES - 1) { self.stopPlay(); return; }
      }
      self.playRaf = raf(tick);
    };
    this.playRaf = raf(tick);
  };

  FieldView.prototype.compute = function () {
    var S = solver();
    if (this.full || !this.result) {
      var p = { mu: this.p.mu, K: this.p.K, zeta: this.p.zeta, V: this.V };
      var r = this.result = solveLive(p, "fd-hermite");
      var raw = r.raw, nx = Math.round(1 / r.dt) + 1;
      this.xs = new Float64Array(nx);
      for (var i = 0; i < nx; i++) this.xs[i] = i === nx - 1 ? 1 : i * r.dt;
      var tEnd = this.tEnd = r.tStop;
      var steps = r.N - 1, every = Math.max(1, Math.ceil(steps / MAX_ROWS)), nt = Math.floor(steps / every) + 1;
      var tr = this.tRows = new Float64Array(nt);
      // grid times only (where the field is the scheme's own values, and cheap), every
      // ``every`` steps, up to the end of contact
      for (var j = 0; j < nt; j++) tr[j] = raw.t[j * every];
      while (nt > 2 && tr[nt - 1] > tEnd) nt -= 1;
      tr = this.tRows = tr.subarray(0, nt);
      var fld = this.fld = new Float64Array(nt * nx), lo = this.lo = new Float64Array(nx), hi = this.hi = new Float64Array(nx);
      lo.fill(Infinity); hi.fill(-Infinity);
      var vmax = 0, V = this.V;
      for (j = 0; j < nt; j++) {
        var row = S.fieldAt(raw, this.xs, tr[j]);
        for (i = 0; i < nx; i++) {
          var val = row[i] / V;
          fld[j * nx + i] = val;
          if (val < lo[i]) lo[i] = val;
          if (val > hi[i]) hi[i] = val;
          if (Math.abs(val) > vmax) vmax = Math.abs(val);
        }
      }
      this.vmax = Math.max(vmax, 1e-12);
      this.nt = nt; this.nx = nx;
      this.paintHeat();
      // at the start the profile shows the most negative P(0,t); after a parameter change
      // the time slider keeps its position (as FieldView does)
      if (this.tPin === null && this.firstDone === undefined) this.tPin = r.p0Min.t;
      this.firstDone = true;
    }
    var R = this.result;
    if (this.tPin !== null) {
      this.tNow = Math.min(Math.max(this.tPin, 0), R.tStop);
      this.frame = Math.min(Math.max(Math.round(this.tNow / R.tStop * (FRAMES - 1)), 0), FRAMES - 1);
      this.timeRange.value = String(this.frame);
    } else {
      this.tNow = R.tStop * this.frame / (FRAMES - 1);
    }
    var tLast = R.raw.t[R.N - 1];
    this.tNow = Math.min(this.tNow, tLast);
    var prof = this.profile = S.fieldAt(R.raw, this.xs, this.tNow);
    for (var q = 0; q < prof.length; q++) prof[q] /= this.V;
  };

  FieldView.prototype.paintHeat = function () {
    var nt = this.nt, nx = this.nx, vmax = this.vmax;
    var can = this.heatCanvas || (this.heatCanvas = document.createElement("canvas"));
    can.width = nt; can.height = nx;
    var ctx = can.getContext("2d"), img = ctx.createImageData(nt, nx), d = img.data;
    for (var j = 0; j < nt; j++) {
      for (var i = 0; i < nx; i++) {
        colour(0.5 + 0.5 * this.fld[j * nx + i] / vmax, d, 4 * ((nx - 1 - i) * nt + j));
      }
    }
    ctx.putImageData(img, 0, 0);
  };

  FieldView.prototype.drawHeat = function (u) {
    if (!this.heatCanvas || !this.tRows) return;
    var ctx = u.ctx, b = u.bbox, tr = this.tRows;
    // each column j is drawn over [t_j - half a row, t_j + half a row] (nearest)
    var t0 = u.valToPos(tr[0], "x", true), t1 = u.valToPos(tr[tr.length - 1], "x", true);
    var half = tr.length > 1 ? 0.5 * (t1 - t0) / (tr.length - 1) : 0;
    ctx.save();
    ctx.imageSmoothingEnabled = false;
    ctx.beginPath(); ctx.rect(b.left, b.top, b.width, b.height); ctx.clip();
    ctx.drawImage(this.heatCanvas, 0, 0, this.nt, this.nx, t0 - half, b.top, t1 - t0 + 2 * half, b.height);
    ctx.restore();
    vLine(u, this.tNow, "#000", []);
  };

  FieldView.prototype.drawProfile = function (u) {
    if (!this.profile) return;
    hLine(u, 0, "rgba(0,0,0,0.25)", [], 1);
    marker(u, 0, this.profile[0], "circle", COLORS.mark, 9, COLORS.mark);
  };

  FieldView.prototype.draw = function () {
    var r = this.result, p = r.params, el = this.el;
    if (this.full) {
      this.chartH.setData([[0, this.tEnd], [null, null]]);
      var v = this.vmax;
      this.cbar.innerHTML = "";
      this.cbar.appendChild(h("span", { text: fmt(-v, 3) }));
      this.cbar.appendChild(h("span", { class: "il-cbar-ramp", style: "background: linear-gradient(to right, " + RDBU_R.join(", ") + ")" }));
      this.cbar.appendChild(h("span", { text: fmt(v, 3) }));
      this.cbar.appendChild(h("span", { class: "il-cbar-label", text: "P(x,t)/V" }));
      var end = r.contactEnded ? "contact ends at t = " + fmt(r.contactDuration) : "contact not ended by t = " + fmt(r.tStop) + " (the solver's time limit)";
      this.title.innerHTML = "μ = " + fmt(p.mu, 3) + ", K = " + fmt(p.K, 3) + ", ζ = " + fmt(p.zeta, 3) + ": " + end;
      this.full = false;
    } else {
      this.chartH.redraw();
    }
    this.chartX.setData([Array.prototype.slice.call(this.xs), Array.prototype.slice.call(this.lo),
                         Array.prototype.slice.call(this.hi), Array.prototype.slice.call(this.profile)]);
    this.profTitle.textContent = "t = " + fmt(this.tNow) + ":  P(0,t)/V = " + fmt(this.profile[0]);
    this.timeLabel.textContent = "t = " + fmt(this.tNow) + " (of " + fmt(r.tStop) + ")";
    this.readout.innerHTML = "<p>Most negative contrecoup pressure P(0,t)/V = " + fmt(r.p0Min.value) + " at t = " + fmt(r.p0Min.t) +
      ". The field is skew-symmetric, P(1−x,t) = −P(x,t): the coup side x = 1 mirrors the contrecoup side x = 0 with the sign " +
      "reversed, and P(½,t) = 0. Finite differences (fd-hermite, dt = " + fmt(r.dt) + ").</p>";
    var notes = this.hashErrors.map(function (m) { return { kind: "error", html: esc(m) }; });
    if (!r.contactEnded) notes.push({ kind: "warn", html: notEndedNote(r, rigidInfo(p)) });
    setMessages(this.msgs, notes);
    var attrs = { mu: p.mu, K: p.K, zeta: p.zeta, V: p.V, method: r.method, dt: r.dt, preset: this.preset.value,
                  t: this.tNow, "p0-at-t": this.profile[0], frame: String(this.frame), playing: this.playing ? "true" : "false" };
    var ra = resultAttrs(r, "");
    Object.keys(ra).forEach(function (k) { attrs[k] = ra[k]; });
    setData(el, attrs);
  };

  FieldView.prototype.getState = function () {
    var r = this.result;
    return {
      kind: "field", params: { mu: this.p.mu, K: this.p.K, zeta: this.p.zeta, V: this.V },
      preset: this.preset ? this.preset.value : "", t: this.tNow,
      profile: this.profile ? Array.prototype.slice.call(this.profile) : null,
      results: r ? { contactDuration: r.contactDuration, contactEnded: r.contactEnded, p0Min: r.p0Min.value, tP0Min: r.p0Min.t,
                     accelPeak: r.accelPeakAbs, tAccelPeak: r.accelPeak.t } : null,
      updateMs: this.lastMs
    };
  };

  // ================================================================== mount
  var VIEWS = { explorer: ExplorerView, comparison: ComparisonView, field: FieldView };

  /** Mount an explorer in element ``el``.
   *
   * kind: "explorer", "comparison" or "field".
   * options: {
   *   params: explorer {mu, K, zeta, V}; comparison {mu1, K1, zeta1, mu2, K2, zeta2, V};
   *           field {mu, K, zeta}. Any subset; the rest come from ``preset`` or the default
   *           case (explorer fig6, comparison table1/table2, field fig4).
   *   preset: name of the starting preset (explorer, field); comparison: presetsPicked [a, b].
   *   presets: {name: {mu, K, zeta}}, the paper's cases (generated from impactlab.presets).
   *   exact: {presetName: {t, P0, a, u, contact_duration, p0_min, t_p0_min, accel_peak,
   *           t_accel_peak}} in P/V and A/V (may be empty).
   *   useHash: read the parameters from location.hash at mount and on hashchange, and show
   *           a "copy link" control that writes them there (explorer: mu, K, zeta, V,
   *           method; comparison: mu1 ... zeta2; field: fmu, fK, fzeta, ft). Without it
   *           (a notebook) there is no copy link control.
   *   onChange: function(state) called after every recompute (state as getState()).
   *   spec: {mu: {lo, hi}, ...} overrides of the slider ranges.
   *   method: "fd-hermite" (default) or "fd-improved" (explorer, comparison).
   *   exactOn: explorer only, start with the exact overlay on (default true).
   *   labels: comparison only, the names of the two cases (default "case 1", "case 2").
   *   t: field only, the starting time of the profile (default: the most negative P(0,t)).
   * }
   * Returns {setParams(obj), getState(), destroy(), setTime(t) (field), view}. A failure to
   * mount (no uPlot, no solver, bad kind) is shown in ``el`` and thrown. */
  function mount(el, kind, options) {
    if (!el || !el.appendChild) throw new Error("mount: el must be a DOM element");
    var View = VIEWS[kind];
    if (!View) throw new Error("kind must be one of explorer, comparison, field; got " + String(kind));
    var view;
    try {
      uplot();
      solver();
      view = new View(el, options || {});
    } catch (err) {
      el.setAttribute("data-impactlab-explorer", kind);
      el.setAttribute("data-error", err.message);
      el.setAttribute("data-ready", "false");
      el.innerHTML = "";
      el.appendChild(h("div", { class: "il-msg il-msg-error", text: "This explorer could not start: " + err.message }));
      throw err;
    }
    return {
      view: view,
      setParams: function (obj) { view.setParams(obj); },
      getState: function () { return view.getState(); },
      setTime: function (t) { if (view.setTime) view.setTime(t); else throw new Error("setTime: only the field view has a time"); },
      destroy: function () { view.destroy(); }
    };
  }

  IL.explorers = {
    mount: mount,
    DEFAULT_SPEC: DEFAULT_SPEC,
    PAPER_PHYSICAL: PAPER_PHYSICAL,
    _internals: {
      plainDecimal: plainDecimal, fmt: fmt, checkValue: checkValue, specFor: specFor,
      hashFields: hashFields, parseHash: parseHash, formatHash: formatHash,
      decimate: decimate, joinSeries: joinSeries, summarise: summarise, verdictSentences: verdictSentences,
      matchingPreset: matchingPreset, exactFor: exactFor, sliderScale: sliderScale,
      interpolatedParams: interpolatedParams, colour: colour
    }
  };
})(typeof globalThis !== "undefined" ? globalThis : this);
