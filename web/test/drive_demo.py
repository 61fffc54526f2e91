"""Move every control of the three explorers on web/demo.html in headless chromium.

A check to run by hand while working on web/src/explorers/ (not part of make test: the
book's browser tests cover the built pages). It opens the demo page from disk (``file``,
the default) or from ``python -m http.server`` (``http``), at 1280 and 390 px: every
slider of every explorer to both ends and back, every preset, the method picker, the
exact-overlay switch, a bad and a good number in a number box, copy link, the field
view's time slider and its play/pause button, and the URL contract (good and bad hashes,
slider corners, a hash change on the open page). It fails on any console error, page
error, request off the host, or page wider than the window, and writes screenshots to
_build/screenshots/web/.

Usage: .venv/bin/python web/test/drive_demo.py [file|http]   (needs `make vendor`)
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys
import time

from playwright.sync_api import sync_playwright

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHOTS = ROOT / "_build" / "screenshots" / "web"
LOCAL = ("file:", "http://127.0.0.1", "data:", "blob:", "about:")
ATTRS_JS = ("e => Object.fromEntries([...e.attributes].filter(a => a.name.startsWith('data-'))"
            ".map(a => [a.name, a.value]))")
SET_RANGE_JS = ("([sel, v]) => { const e = document.querySelector(sel); e.value = String(v); "
                "e.dispatchEvent(new Event('input', {bubbles: true})); }")
BAD_HASHES = ("#mu=abc&K=5&zeta=-1&V=", "#mu1=1e999&K2=%ZZ&zeta2=NaN", "#fmu=0&ft=x",
              "#mu=0.05&K=0.0001&zeta=2&V=0.1", "#mu=10&K=1&zeta=0&V=0.005",
              "#mu=0.05&K=0.0001&zeta=0")

problems: list[str] = []


def check(cond: bool, msg: str) -> None:
    if not cond:
        problems.append(msg)
        print("PROBLEM:", msg)


def attrs(pg, sel: str) -> dict:
    return pg.eval_on_selector(sel, ATTRS_JS)


def ready(pg, sel: str) -> None:
    pg.wait_for_function(
        f"document.querySelector('{sel}').getAttribute('data-ready') === 'true'", timeout=20000)


def set_range(pg, sel: str, value) -> None:
    pg.evaluate(SET_RANGE_JS, [sel, value])


def sweep(pg, root: str, keys, attr: str = "data-param") -> None:
    """Every slider of ``root`` to its ends and back to the middle."""
    for key in keys:
        sel = f"{root} input[{attr}='{key}']"
        top = int(pg.eval_on_selector(sel, "e => e.max"))
        for v in (0, top, top // 3):
            set_range(pg, sel, v)
            ready(pg, root)
            a = attrs(pg, root)
            check("data-error" not in a, f"{root} {key}={v}: {a.get('data-error')}")


def explorer(pg, width: int, mode: str) -> None:
    root = "#explorer"
    sweep(pg, root, ("mu", "K", "zeta", "V"))
    pick = f"{root} select[data-control=preset]"
    names = pg.eval_on_selector(pick, "e => [...e.options].map(o => o.value).filter(Boolean)")
    for name in names:
        pg.select_option(pick, name)
        ready(pg, root)
        got = attrs(pg, root)["data-preset"]
        check(got == name or name == "table1", f"preset {name}: data-preset {got}")
    pg.select_option(pick, "fig6")
    ready(pg, root)
    check(attrs(pg, root)["data-exact"] == "fig6", "exact overlay for fig6")
    for want in ("", "fig6"):
        pg.click(f"{root} input[data-control=exact]")
        ready(pg, root)
        check(attrs(pg, root)["data-exact"] == want, f"exact switch: want {want!r}")
    for method in ("fd-improved", "fd-hermite"):
        pg.select_option(f"{root} select[data-control=method]", method)
        ready(pg, root)
        check(attrs(pg, root)["data-method"] == method, f"method picker {method}")
    box = f"{root} input[data-param-box='mu']"
    pg.fill(box, "abc")
    pg.press(box, "Enter")
    bad = pg.query_selector(f"{root} .il-bad .il-field-error")
    check(bad is not None and "mu must be a number" in bad.inner_text(), "bad number: message")
    pg.fill(box, "0.2")
    pg.press(box, "Enter")
    ready(pg, root)
    check(attrs(pg, root)["data-mu"].startswith("0.2000000000"), "number box mu=0.2")
    pg.click(f"{root} button[data-control=copy-link]")
    pg.wait_for_timeout(200)
    h = pg.evaluate("location.hash")
    check("mu=0.2" in h and "K=0.01" in h, f"copy link hash {h}")
    pg.locator(root).screenshot(path=str(SHOTS / f"explorer-{mode}-{width}.png"))


def comparison(pg, width: int, mode: str) -> None:
    root = "#comparison"
    sweep(pg, root, ("mu1", "K1", "zeta1", "mu2", "K2", "zeta2"))
    for i, last in (("1", "table1"), ("2", "table2")):
        for name in ("fig4", "fig7", "fig8a", last):
            pg.select_option(f"{root} select[data-control=preset{i}]", name)
            ready(pg, root)
    a = attrs(pg, root)
    check((a["data-preset1"], a["data-preset2"]) == ("table1", "table2"), "comparison presets")
    check("lower peak acceleration" in pg.inner_text(f"{root} .il-readout"), "verdict shown")
    pg.click(f"{root} button[data-control=copy-link]")
    h = pg.evaluate("location.hash")
    check("mu1=0.5" in h and "mu2=5" in h and "mu=0.2" in h, f"comparison copy link {h}")
    pg.locator(root).screenshot(path=str(SHOTS / f"comparison-{mode}-{width}.png"))


def field(pg, width: int, mode: str) -> None:
    root = "#field"
    sweep(pg, root, ("mu", "K", "zeta"))
    pg.select_option(f"{root} select[data-control=preset]", "fig4")
    ready(pg, root)
    for v in (0, 200, 40):
        set_range(pg, f"{root} input[data-control=time]", v)
        ready(pg, root)
        check(attrs(pg, root)["data-frame"] == str(v), f"time slider frame {v}")
    play = f"{root} button[data-control=play]"
    pg.click(play)
    pg.wait_for_timeout(700)
    check(int(attrs(pg, root)["data-frame"]) > 40, "play advances the frame")
    pg.click(play)
    pg.wait_for_timeout(200)
    frame = attrs(pg, root)["data-frame"]
    pg.wait_for_timeout(300)
    check(attrs(pg, root)["data-frame"] == frame, "pause stops")
    pg.locator(root).screenshot(path=str(SHOTS / f"field-{mode}-{width}.png"))


def url_contract(pg, base: str, width: int, mode: str) -> None:
    pg.goto("about:blank")
    pg.goto(base + "#mu=0.2&K=0.002&zeta=1.5&V=0.03")
    ready(pg, "#explorer")
    a = attrs(pg, "#explorer")
    check(a["data-mu"].startswith("0.200000000") and a["data-k"].startswith("0.00200000000"),
          "the hash sets the explorer")
    check(abs(float(a["data-contact-duration"]) - 1959.47) < 0.1, "the padded head lasts 1959")
    pg.locator("#explorer").screenshot(path=str(SHOTS / f"explorer-padded-{mode}-{width}.png"))
    pg.goto("about:blank")
    pg.goto(base + "#mu1=0.4&K1=0.002&zeta1=0.5&mu2=0.5&K2=0.01&zeta2=0.5")
    ready(pg, "#comparison")
    a = attrs(pg, "#comparison")
    check(a["data-mu1"].startswith("0.400000") and a["data-k1"].startswith("0.00200000"),
          "the hash sets the comparison")
    pg.goto("about:blank")
    pg.goto(base + "#fmu=5&fK=0.001&fzeta=0.5&ft=30")
    ready(pg, "#field")
    a = attrs(pg, "#field")
    check(a["data-mu"].startswith("5.0000") and a["data-t"].startswith("30.0000"),
          f"the hash sets the field: mu {a['data-mu']}, t {a['data-t']}")
    pg.click("#field button[data-control=copy-link]")
    h = pg.evaluate("location.hash")
    check("fmu=5" in h and "ft=30" in h, f"field copy link {h}")
    for bad in BAD_HASHES:
        pg.goto("about:blank")
        pg.goto(base + bad)
        for s in ("#explorer", "#comparison", "#field"):
            ready(pg, s)
            check("data-error" not in attrs(pg, s), f"{bad}: {s} failed")
        msg = "".join(pg.inner_text(f"{s} .il-messages") for s in ("#explorer", "#comparison",
                                                                    "#field"))
        if "abc" in bad or "ZZ" in bad or "ft=x" in bad:
            check("ignored" in msg, f"{bad}: no visible message")
        print(f"{width} {bad}: contact {attrs(pg, '#explorer').get('data-contact-duration')!r}")
    pg.goto("about:blank")
    pg.goto(base + "#mu=abc&K=5")
    ready(pg, "#explorer")
    pg.locator("#explorer").screenshot(path=str(SHOTS / f"explorer-badhash-{mode}-{width}.png"))
    pg.evaluate("location.hash = '#mu=3&K=0.05&zeta=0.2&V=0.05'")
    pg.wait_for_function("document.querySelector('#explorer').getAttribute('data-mu')"
                         ".startsWith('3.0000')", timeout=10000)


def main() -> int:
    mode = sys.argv[1] if len(sys.argv) > 1 else "file"
    SHOTS.mkdir(parents=True, exist_ok=True)
    server = None
    if mode == "http":
        server = subprocess.Popen([sys.executable, "-m", "http.server", "8765", "--bind",
                                   "127.0.0.1"], cwd=ROOT, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        time.sleep(1.0)
        base = "http://127.0.0.1:8765/web/demo.html"
    else:
        base = (ROOT / "web" / "demo.html").as_uri()
    try:
        with sync_playwright() as p:
            chromium = shutil.which("chromium") or "/usr/bin/chromium"
            b = p.chromium.launch(executable_path=chromium, args=["--headless", "--no-sandbox"])
            for width in (1280, 390):
                pg = b.new_page(viewport={"width": width, "height": 900})
                logs: list[str] = []
                pg.on("console", lambda m, logs=logs: logs.append(f"{m.type}: {m.text}")
                      if m.type in ("error", "warning") else None)
                pg.on("pageerror", lambda e, logs=logs: logs.append(f"pageerror: {e}"))
                pg.on("request", lambda r, logs=logs: None if r.url.startswith(LOCAL)
                      else logs.append(f"off the host: {r.url}"))
                pg.goto(base)
                for s in ("#explorer", "#comparison", "#field"):
                    ready(pg, s)
                explorer(pg, width, mode)
                comparison(pg, width, mode)
                field(pg, width, mode)
                wide = pg.evaluate("document.documentElement.scrollWidth")
                check(wide <= width, f"page wider than the window: {wide} > {width}")
                url_contract(pg, base, width, mode)
                for line in logs:
                    check(False, f"{width}: {line}")
                pg.close()
            b.close()
    finally:
        if server:
            server.terminate()
    print("PROBLEMS:", len(problems))
    for x in problems:
        print(" -", x)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
