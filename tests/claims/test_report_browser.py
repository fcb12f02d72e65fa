"""The claims report in a real browser (issue 18, item 7): ``results/report/index.html`` opened in
headless Chromium (Debian package ``chromium``, installed by ``.ci/run``). Every image loads (the
browser's ``naturalWidth``), every link resolves (each ``href``/``src`` to an existing file, checked
on the file system from the HTML and again on the URLs the browser resolved; in-page anchors to an
``id``), nothing overflows the page in a 800 px wide window (no horizontal scroll, no element
beyond the body's content box, no table cell whose content spills out of it; every ``<details>``
opened first), and screenshots (at that width) of the first screen and of the whole page are saved
under the test's ``tmp_path``, or ``$WOUNDHEAL_SCREENSHOT_DIR/<test>/`` when set (paths printed).

Skipped, saying why, only where no ``chromium``/``chromium-browser`` binary is found. The page is
probed through an instrumented copy written beside the screenshots (a ``<base>`` pointing at the
original page, so relative links resolve as they do from it, and a script that records the checks
into the DOM on ``load``, read back with ``--dump-dom``); nothing is written beside the report.

Any report on disk, e.g. the paper-scale one, can be checked the same way:
``python tests/claims/test_report_browser.py results/report/index.html [screenshot dir]``.
"""
from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
from html.parser import HTMLParser
from pathlib import Path

import pytest

#: the window: the narrowest the page must fit without horizontal scrolling (a small laptop or a
#: half-screen window; the layout only gains room as the window widens, so it fits wider ones too;
#: long statistics wrap inside their cells); the screenshots show the page at this width
WIDTH, HEIGHT = 800, 900
#: tallest full-page screenshot (Chromium's compositor limit is 16384 px)
MAX_SHOT_HEIGHT = 16000
#: seconds per Chromium launch (nice'd on a busy 2-core CI machine: typically 3-10 s)
TIMEOUT = 180
PROBE_ID = "woundheal-browser-probe"

PROBE_JS = r"""
<script>
window.addEventListener('load', function () {
  var closed_height = document.documentElement.scrollHeight;   // as a reader first sees it
  document.querySelectorAll('details').forEach(function (d) { d.open = true; });
  var de = document.documentElement, body = document.body;
  var name = function (el) {
    var s = el.tagName.toLowerCase();
    if (el.id) s += '#' + el.id;
    if (typeof el.className === 'string' && el.className.trim()) s += '.' + el.className.trim().split(/\s+/).join('.');
    return s;
  };
  var text = function (el) {
    return ((el.textContent || '').trim() || el.getAttribute('src') || '').replace(/\s+/g, ' ').slice(0, 100);
  };
  // inside a box that clips or scrolls on purpose
  var contained = function (el) {
    for (var a = el.parentElement; a && a !== body; a = a.parentElement) {
      if (getComputedStyle(a).overflowX !== 'visible') return true;
    }
    return false;
  };
  var bs = getComputedStyle(body), br = body.getBoundingClientRect();
  var left = br.left + parseFloat(bs.paddingLeft), right = br.right - parseFloat(bs.paddingRight);
  var outside = function (el) {
    var r = el.getBoundingClientRect();
    return (r.width > 0 || r.height > 0) && (r.right > right + 1 || r.left < left - 1);
  };
  var beyond = [];
  body.querySelectorAll('*').forEach(function (el) {
    var tag = el.tagName.toLowerCase();
    if (tag === 'script' || tag === 'style' || el.id === '""" + PROBE_ID + r"""') return;
    if (!outside(el) || contained(el)) return;
    var p = el.parentElement;
    if (p !== body && outside(p)) return;   // only the outermost offender
    var r = el.getBoundingClientRect();
    beyond.push({el: name(el), text: text(el), left: Math.round(r.left), right: Math.round(r.right),
                 body_right: Math.round(right)});
  });
  var spilled = [];
  document.querySelectorAll('td,th,pre,p,li,summary,details,h1,h2,h3').forEach(function (el) {
    var o = getComputedStyle(el).overflowX;
    if (o === 'auto' || o === 'scroll' || el.clientWidth === 0) return;
    if (el.scrollWidth > el.clientWidth + 1) {
      spilled.push({el: name(el), text: text(el), scroll_width: el.scrollWidth, width: el.clientWidth});
    }
  });
  var imgs = Array.prototype.slice.call(document.images);
  var urls = [];
  document.querySelectorAll('a[href],img[src],link[href],script[src],source[src],video[src],iframe[src]').forEach(function (el) {
    var raw = el.getAttribute('href') !== null ? el.getAttribute('href') : el.getAttribute('src');
    urls.push({el: el.tagName.toLowerCase(), raw: raw, url: el.href || el.src,
               fragment_found: raw.charAt(0) !== '#' || !!document.getElementById(decodeURIComponent(raw.slice(1)))});
  });
  var out = {
    title: document.title,
    viewport: [de.clientWidth, window.innerHeight],
    scroll_width: de.scrollWidth, scroll_height: de.scrollHeight, closed_height: closed_height,
    images: imgs.length,
    broken_images: imgs.filter(function (i) { return !i.complete || i.naturalWidth === 0; })
                       .map(function (i) { return i.getAttribute('src'); }),
    urls: urls, beyond_body: beyond, spilled: spilled,
    details: document.querySelectorAll('details').length
  };
  var pre = document.createElement('pre');
  pre.id = '""" + PROBE_ID + r"""';
  pre.textContent = JSON.stringify(out);
  body.appendChild(pre);
});
</script>
"""


def chromium_binary() -> str | None:
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def _run_chromium(binary: str, profile: Path, *args: str, timeout: int = TIMEOUT) -> subprocess.CompletedProcess:
    """One headless launch; root-safe (no sandbox), no GPU, a throw-away profile, no network use."""
    cmd = [binary, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
           "--no-first-run", "--no-default-browser-check", "--disable-extensions", "--disable-sync",
           "--disable-background-networking", "--mute-audio", "--hide-scrollbars",
           f"--user-data-dir={profile}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


class _Refs(HTMLParser):
    """Every href/src of a page and every id it defines."""

    def __init__(self):
        super().__init__()
        self.refs: list[tuple[str, str, str]] = []   # (tag, attribute, value)
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k == "id" and v:
                self.ids.add(v)
            if k in ("href", "src") and v is not None:
                self.refs.append((tag, k, v))

    handle_startendtag = handle_starttag


def _file_of(url: str) -> Path | None:
    p = urllib.parse.urlsplit(url)
    return Path(urllib.request.url2pathname(p.path)) if p.scheme == "file" else None


def file_links(page: Path) -> tuple[list[str], list[str], int]:
    """From the HTML alone: (dangling references, external references not checked, references).
    Relative paths resolve against the page's folder; ``#x`` must name an id of the page."""
    parser = _Refs()
    parser.feed(page.read_text(encoding="utf-8"))
    bad, external = [], []
    for tag, attr, ref in parser.refs:
        parts = urllib.parse.urlsplit(ref)
        if parts.scheme in ("http", "https", "mailto", "data"):
            external.append(ref)
            continue
        if not parts.scheme and not parts.netloc and not parts.path:   # "#fragment" (or "")
            if parts.fragment and urllib.parse.unquote(parts.fragment) not in parser.ids:
                bad.append(f"<{tag} {attr}='{ref}'>: no element with that id")
            continue
        target = (_file_of(ref) if parts.scheme == "file"
                  else page.parent / urllib.request.url2pathname(parts.path))
        if target is None or not target.exists():
            bad.append(f"<{tag} {attr}='{ref}'>: {target} does not exist")
    return bad, external, len(parser.refs)


def probe(page: Path, out_dir: Path, binary: str) -> dict:
    """Open an instrumented copy of ``page`` in headless Chromium; returns the probe's findings
    plus ``seconds`` and the instrumented copy's path."""
    page = page.resolve()
    src = page.read_text(encoding="utf-8")
    base = f"<base href='{html.escape(page.as_uri())}'>"
    m = re.search(r"<head[^>]*>", src, re.I)
    src = src[:m.end()] + base + src[m.end():] if m else base + src
    m = re.search(r"</body\s*>", src, re.I)
    src = src[:m.start()] + PROBE_JS + src[m.start():] if m else src + PROBE_JS
    copy = out_dir / "probe.html"
    copy.write_text(src, encoding="utf-8")
    t0 = time.perf_counter()
    r = _run_chromium(binary, out_dir / "profile", "--virtual-time-budget=20000",
                      f"--window-size={WIDTH},{HEIGHT}", "--dump-dom", copy.as_uri())
    m = re.search(rf"<pre id=\"{PROBE_ID}\">(.*?)</pre>", r.stdout, re.S)
    assert m, (f"Chromium ({r.returncode}) did not run the probe on {page}: the page did not finish "
               f"loading?\nstdout: {r.stdout[-1500:]}\nstderr: {r.stderr[-3000:]}")
    found = json.loads(html.unescape(m.group(1)))
    found.update(seconds=time.perf_counter() - t0, probe_page=str(copy))
    return found


def screenshots(page: Path, out_dir: Path, binary: str, full_height: int) -> dict:
    """The first screen (WIDTH x HEIGHT) and the whole page (WIDTH x its height, capped) as PNG."""
    shots = {}
    for label, h in (("top", HEIGHT), ("full", min(max(full_height, HEIGHT), MAX_SHOT_HEIGHT))):
        png = out_dir / f"report_{label}.png"
        png.unlink(missing_ok=True)   # a screenshot of an earlier run proves nothing
        r = _run_chromium(binary, out_dir / "profile", "--virtual-time-budget=20000", f"--window-size={WIDTH},{h}",
                          f"--screenshot={png}", page.resolve().as_uri())
        assert png.exists() and png.stat().st_size > 0, f"no screenshot ({r.returncode}): {r.stderr[-3000:]}"
        shots[label] = png
    return shots


def problems(page: Path, found: dict) -> list[str]:
    """Everything the browser and the file system flag, one line each (empty: the page is fine)."""
    out = []
    bad, _, _ = file_links(page)
    out += [f"link (file system): {b}" for b in bad]
    out += [f"image did not load in the browser: {s}" for s in found["broken_images"]]
    for u in found["urls"]:
        if not u["fragment_found"]:
            out.append(f"link (browser): <{u['el']}> {u['raw']}: no element with that id")
            continue
        f = _file_of(u["url"])
        if f is not None and not f.exists():
            out.append(f"link (browser): <{u['el']}> {u['raw']} -> {u['url']}: no such file")
    vw = found["viewport"][0]
    if found["scroll_width"] > vw:
        out.append(f"page scrolls horizontally at {vw} px: {found['scroll_width']} px wide")
    out += [f"beyond the page body ({b['left']}..{b['right']} px, body ends at {b['body_right']}): "
            f"{b['el']} {b['text']!r}" for b in found["beyond_body"]]
    out += [f"content spills out of {s['el']} ({s['scroll_width']} px in {s['width']} px): {s['text']!r}"
            for s in found["spilled"]]
    return out


def check_page(page: Path, out_dir: Path, binary: str) -> tuple[dict, list[str], dict]:
    """Probe, screenshot and list the problems of ``page``; prints a summary."""
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    found = probe(page, out_dir, binary)
    shots = screenshots(page, out_dir, binary, found["closed_height"])
    issues = problems(page, found)
    _, external, n_refs = file_links(page)
    print(f"\n{page}: {found['images']} images, {n_refs} links/sources ({len(external)} external, not "
          f"fetched), {found['details']} <details>, {found['scroll_width']}x{found['scroll_height']} px at "
          f"{WIDTH} px wide; {len(issues)} problem(s); browser {time.perf_counter() - t0:.1f} s\n"
          f"screenshots: {shots['top']} (first screen), {shots['full']} (whole page"
          + (f", its first {MAX_SHOT_HEIGHT} of {found['closed_height']} px" if found["closed_height"] > MAX_SHOT_HEIGHT else "")
          + ")")
    for line in issues:
        print("  " + line)
    return found, issues, shots


def _out_dir(tmp_path: Path, request) -> Path:
    given = os.environ.get("WOUNDHEAL_SCREENSHOT_DIR")
    return Path(given) / request.node.name if given else tmp_path / "browser"


@pytest.fixture(scope="module")
def chromium():
    binary = chromium_binary()
    if binary is None:
        pytest.skip("no chromium or chromium-browser binary on PATH (Debian: apt-get install chromium; "
                    ".ci/run installs it where apt can)")
    return binary


def _placeholder_png(path: Path, label: str):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(4, 3), dpi=50)
    ax.text(0.5, 0.5, label, ha="center", va="center", fontsize=20)
    ax.set_axis_off()
    fig.savefig(path)
    plt.close(fig)


def synthetic_results(root: Path) -> Path:
    """A ``results/`` tree with the report of the synthetic paper world (tests/claims/synthetic.py)
    and small placeholder PNGs for every figure it names, an S12 table with one tracked dataset and
    its tracker outputs; returns the report page."""
    import csv

    from woundheal import claims

    from .synthetic import paper_world

    res = root / "results"
    rows = claims.evaluate(paper_world())
    for fig in {r.figure for r in rows if r.figure} | {"s12"}:
        _placeholder_png(res / fig / f"{fig}.png", fig)
    track = res / "tracker" / "scratch_assay-1.v2"   # dataset names: [A-Za-z0-9_.-] (tracker.datasets)
    _placeholder_png(track / "area_vs_time.png", "A(t)")
    _placeholder_png(track / "overlay_montage.png", "overlays")
    (track / "fit.json").write_text(json.dumps({"tau": 7.1, "A0": 1.0}))
    (track / "area.csv").write_text("frame,t,area\n0,0,1\n")
    cols = ["kind", "name", "label", "tau", "tau_se", "tau_units", "tau_h", "A0", "A0_se", "A0_units",
            "n_frames", "n_fit", "r2", "t_end_over_tau", "rel_end"]
    with open(res / "s12" / "s12.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerow(dict(kind="measured", name=track.name, label="scratch assay 1", tau=7.1, tau_se=0.3, tau_units="frame",
                        tau_h="", A0=1.02, A0_se=0.01, A0_units="px^2", n_frames=24, n_fit=20, r2=0.98,
                        t_end_over_tau=3.2, rel_end=0.04))
        for kp in (0, 4, 1000):
            w.writerow(dict(kind="simulated", name=f"k_p={kp}", label=f"model k_p = {kp}", tau=40 + kp / 100,
                            tau_se=2, tau_units="min", tau_h=0.7, A0=1, A0_se=0.01, A0_units="A(0)", n_frames=600,
                            n_fit=5, r2=0.99, t_end_over_tau=4, rel_end=0.02))
    claims.write_report(rows, res / "report", figures_dir=res, link_prefix="..", context="Synthetic paper world.")
    return res / "report" / "index.html"


def test_checks_catch_broken_pages(chromium, tmp_path):
    """The checks bite: a missing image, a dangling link, a missing anchor, a wide unbreakable line
    in a table cell and text spilling out of a fixed-width cell are each reported."""
    _placeholder_png(tmp_path / "ok.png", "ok")
    page = tmp_path / "bad.html"
    page.write_text("<!DOCTYPE html><html><head><meta charset='utf-8'><style>body{margin:1.5em}"
                    "td.narrow{max-width:80px;white-space:nowrap;overflow:hidden}</style></head><body>"
                    "<img src='ok.png'><img src='missing.png'><a href='nowhere/fig9.png'>x</a>"
                    "<a href='#absent'>y</a><a href='ok.png'>z</a>"
                    "<table><tr><td style='font-family:monospace'>" + "tc_M=70.1;" * 200 + "</td></tr></table>"
                    "<table style='table-layout:fixed;width:200px'><tr><td class='narrow'>" + "word " * 60
                    + "</td></tr></table></body></html>", encoding="utf-8")
    found, issues, _ = check_page(page, tmp_path / "browser", chromium)
    text = "\n".join(issues)
    assert found["broken_images"] == ["missing.png"], found["broken_images"]
    assert "nowhere/fig9.png" in text and "#absent" in text and "'ok.png'" not in text, text
    assert f"page scrolls horizontally at {WIDTH} px" in text, text
    assert any(line.startswith("beyond the page body") and "table" in line for line in issues), text
    assert any(line.startswith("content spills out of td.narrow") for line in issues), text


def test_synthetic_report_in_browser(chromium, tmp_path, request):
    """The report of the synthetic paper world, with a thumbnail for every figure, the S12 section
    and a tracked dataset's links, loads cleanly and fits the page."""
    page = synthetic_results(tmp_path)
    found, issues, _ = check_page(page, _out_dir(tmp_path, request), chromium)
    assert found["images"] >= 10 and any("/tracker/" in u["raw"] for u in found["urls"]), found["urls"][:20]
    assert not issues, "\n".join(issues)


@pytest.mark.slow
def test_ci_report_in_browser(ci_run, chromium, tmp_path, request):
    """The real report of the CI trend run (the session's ``ci_run``: scale=ci, no extra simulation)."""
    wd, _, _ = ci_run
    page = wd / "results" / "report" / "index.html"
    found, issues, _ = check_page(page, _out_dir(tmp_path, request), chromium)
    assert found["images"] >= 8, found["images"]    # one thumbnail per CI figure
    assert not issues, "\n".join(issues)


if __name__ == "__main__":   # check any report on disk: PAGE [SCREENSHOT DIR]
    binary = chromium_binary()
    if binary is None:
        sys.exit("no chromium or chromium-browser binary on PATH")
    target = Path(sys.argv[1])
    shots = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(tempfile.mkdtemp(prefix="report_browser_"))
    _, issues, _ = check_page(target, shots, binary)
    sys.exit(1 if issues else 0)
