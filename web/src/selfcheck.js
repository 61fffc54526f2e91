/*
 * Self-check boxes of the impactlab book (classic script: no modules, no fetch; works
 * from file://). The page holds, for each answer, only a salt and truncated SHA-256
 * hashes made at build time (book/_ext/exercise_tools.py, from the instructor's key):
 *
 *   numbers:      hash(salt + "|" + j) for every grid cell j = floor(x/g + 1/2) that a
 *                 value within the stated tolerance of the answer can fall in
 *                 (g = tolerance/4), so an input within the tolerance is always
 *                 accepted and one more than 1.25 tolerances away never is;
 *   short texts:  hash(salt + "|s:" + normalised text) for each accepted spelling.
 *
 * The answer's digits are never in the page. SHA-256 is implemented here (FIPS 180-4):
 * crypto.subtle is not available to file:// pages in every browser.
 */
(function (root) {
  "use strict";

  // ------------------------------------------------------------------ SHA-256
  var K = [
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2
  ];

  /** The UTF-8 bytes of a string (surrogate pairs combined). */
  function utf8(str) {
    var out = [];
    for (var i = 0; i < str.length; i++) {
      var c = str.charCodeAt(i);
      if (c >= 0xd800 && c < 0xdc00 && i + 1 < str.length) {
        var d = str.charCodeAt(i + 1);
        if (d >= 0xdc00 && d < 0xe000) { c = 0x10000 + ((c - 0xd800) << 10) + (d - 0xdc00); i++; }
      }
      if (c < 0x80) out.push(c);
      else if (c < 0x800) out.push(0xc0 | (c >> 6), 0x80 | (c & 63));
      else if (c < 0x10000) out.push(0xe0 | (c >> 12), 0x80 | ((c >> 6) & 63), 0x80 | (c & 63));
      else out.push(0xf0 | (c >> 18), 0x80 | ((c >> 12) & 63), 0x80 | ((c >> 6) & 63), 0x80 | (c & 63));
    }
    return out;
  }

  function rotr(x, n) { return (x >>> n) | (x << (32 - n)); }

  /** SHA-256 of a string (UTF-8), as 64 lower-case hex digits. */
  function sha256(str) {
    var bytes = utf8(str);
    var bitLen = bytes.length * 8;
    bytes.push(0x80);
    while (bytes.length % 64 !== 56) bytes.push(0);
    var hi = Math.floor(bitLen / 0x100000000), lo = bitLen >>> 0;
    bytes.push((hi >>> 24) & 255, (hi >>> 16) & 255, (hi >>> 8) & 255, hi & 255,
               (lo >>> 24) & 255, (lo >>> 16) & 255, (lo >>> 8) & 255, lo & 255);
    var H = [0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19];
    var W = new Array(64);
    for (var off = 0; off < bytes.length; off += 64) {
      for (var t = 0; t < 16; t++) {
        var k = off + 4 * t;
        W[t] = ((bytes[k] << 24) | (bytes[k + 1] << 16) | (bytes[k + 2] << 8) | bytes[k + 3]) | 0;
      }
      for (t = 16; t < 64; t++) {
        var w15 = W[t - 15], w2 = W[t - 2];
        var s0 = rotr(w15, 7) ^ rotr(w15, 18) ^ (w15 >>> 3);
        var s1 = rotr(w2, 17) ^ rotr(w2, 19) ^ (w2 >>> 10);
        W[t] = (W[t - 16] + s0 + W[t - 7] + s1) | 0;
      }
      var a = H[0], b = H[1], c = H[2], d = H[3], e = H[4], f = H[5], g = H[6], h = H[7];
      for (t = 0; t < 64; t++) {
        var S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
        var ch = (e & f) ^ (~e & g);
        var t1 = (h + S1 + ch + K[t] + W[t]) | 0;
        var S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
        var maj = (a & b) ^ (a & c) ^ (b & c);
        var t2 = (S0 + maj) | 0;
        h = g; g = f; f = e; e = (d + t1) | 0; d = c; c = b; b = a; a = (t1 + t2) | 0;
      }
      H[0] = (H[0] + a) | 0; H[1] = (H[1] + b) | 0; H[2] = (H[2] + c) | 0; H[3] = (H[3] + d) | 0;
      H[4] = (H[4] + e) | 0; H[5] = (H[5] + f) | 0; H[6] = (H[6] + g) | 0; H[7] = (H[7] + h) | 0;
    }
    var hex = "";
    for (var i = 0; i < 8; i++) hex += ("00000000" + (H[i] >>> 0).toString(16)).slice(-8);
    return hex;
  }

  // ------------------------------------------------------------------ checking
  /** Hex digits of each stored hash (a prefix of the SHA-256, as the build writes it). */
  var HASH_CHARS = 16;

  function hashOf(salt, text) { return sha256(salt + "|" + text).slice(0, HASH_CHARS); }

  /** A student's number: "1.5", "-0.04", "1,5", "−0.04" (Unicode minus), "3.2e-4",
   * "3.2×10^-4"; null if it is not one. */
  function parseNumber(text) {
    var s = String(text).trim().replace(/[\u2212\u2013]/g, "-").replace(/\s+/g, "");
    s = s.replace(/(\d),(\d)/g, "$1.$2");
    s = s.replace(/[x×·*]10\^?\(?([-+]?\d+)\)?$/i, "e$1");
    if (!/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(s)) return null;
    var x = Number(s);
    return isFinite(x) ? x : null;
  }

  /** The grid cell of x for grid step g: floor(x/g + 1/2), as the build computes it. */
  function cell(x, g) { return Math.floor(x / g + 0.5); }

  /** Short answers are compared lower-cased, without white space, with "−" as "-". */
  function normalise(text) {
    return String(text).toLowerCase().replace(/[\u2212\u2013]/g, "-").replace(/\s+/g, "");
  }

  /**
   * The verdict for ``input`` against one box's data ``spec``:
   * {kind: "number" | "text", salt, grid (numbers), hashes: [hex]}.
   * Returns {ok: true|false} or {ok: null, reason} for an input that is not a number.
   */
  function check(spec, input) {
    var digest;
    if (spec.kind === "number") {
      var x = parseNumber(input);
      if (x === null) return { ok: null, reason: "not a number" };
      digest = hashOf(spec.salt, String(cell(x, spec.grid)));
    } else {
      var s = normalise(input);
      if (!s) return { ok: null, reason: "empty" };
      digest = hashOf(spec.salt, "s:" + s);
    }
    return { ok: spec.hashes.indexOf(digest) >= 0 };
  }

  // ------------------------------------------------------------------ the page
  function specOf(el) {
    return {
      kind: el.getAttribute("data-kind"),
      salt: el.getAttribute("data-salt"),
      grid: parseFloat(el.getAttribute("data-grid")),
      hashes: (el.getAttribute("data-hashes") || "").split(/\s+/).filter(Boolean)
    };
  }

  function mount(el) {
    if (el.getAttribute("data-selfcheck-ready")) return;
    el.setAttribute("data-selfcheck-ready", "1");
    var input = el.querySelector("input"), button = el.querySelector("button");
    var verdict = el.querySelector(".il-selfcheck-verdict");
    var spec = specOf(el);
    function run() {
      var r = check(spec, input.value);
      el.classList.remove("il-right", "il-wrong");
      if (r.ok === null) {
        verdict.textContent = r.reason === "empty" ? "Type an answer first." :
          "Not a number: write e.g. 0.0123, -4.5 or 1.2e-3.";
      } else if (r.ok) {
        verdict.textContent = spec.kind === "number" ? "✓ Right (within the tolerance)." : "✓ Right.";
        el.classList.add("il-right");
      } else {
        verdict.textContent = "✗ Not right yet. Try again, or open a hint.";
        el.classList.add("il-wrong");
      }
    }
    button.addEventListener("click", run);
    input.addEventListener("keydown", function (ev) { if (ev.key === "Enter") { ev.preventDefault(); run(); } });
  }

  function mountAll(doc) {
    var els = doc.querySelectorAll(".il-selfcheck");
    for (var i = 0; i < els.length; i++) mount(els[i]);
  }

  var api = { sha256: sha256, utf8: utf8, hashOf: hashOf, parseNumber: parseNumber, cell: cell,
              normalise: normalise, check: check, mountAll: mountAll, HASH_CHARS: HASH_CHARS };
  root.ImpactLab = root.ImpactLab || {};
  root.ImpactLab.selfcheck = api;
  if (typeof module !== "undefined" && module.exports) module.exports = api;
  if (root.document) {
    if (root.document.readyState === "loading") {
      root.document.addEventListener("DOMContentLoaded", function () { mountAll(root.document); });
    } else {
      mountAll(root.document);
    }
  }
})(typeof window !== "undefined" ? window : globalThis);
