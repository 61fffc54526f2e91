// The browser files in the order of web/src/manifest.txt (the one place that defines it, read
// also by the anywidget module, the book's script tags and web/demo.html), for the node tests.
"use strict";
const fs = require("node:fs");
const path = require("node:path");

const SRC = path.join(__dirname, "..", "src");

/** The paths of web/src/manifest.txt, relative to web/src/ (comments and blank lines dropped). */
function manifest() {
  return fs.readFileSync(path.join(SRC, "manifest.txt"), "utf8").split("\n")
    .map((line) => line.trim()).filter((line) => line && !line.startsWith("#"));
}

/** Load every file of the manifest in its order (classic scripts: they attach to
 * globalThis.ImpactLab) and return globalThis.ImpactLab. */
function loadAll() {
  for (const name of manifest()) require(path.join(SRC, name));
  return globalThis.ImpactLab;
}

module.exports = { SRC, manifest, loadAll };
