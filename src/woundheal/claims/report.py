"""The comparison report: ``claims.csv`` (one row per claim, plus sensitivity-variant rows) and
``index.html`` (grouped by figure, thumbnails linking to ``results/<figure>/<figure>.png``, the
PASS / FAIL / NOT RUN counts per tier at the top; an S12 section with the measured-against-
simulated closure figure and the tracked datasets' fits when ``results/s12/s12.csv`` exists).
Both written atomically (temporary name, then rename)."""
from __future__ import annotations

import csv
import html
import io
import math
import os
from datetime import datetime, timezone
from pathlib import Path
from typing import Iterable, Sequence

from ..io.atomic import atomic_write
from ._core import FAIL, NOT_RUN, PASS, VERDICTS, ClaimResult, counts, evaluate, load_summaries
from .catalogue import CALIBRATION_CLAIMS
from .spec_tests import test_text

#: ``scores`` (last, machine-readable): JSON of the scored sub-tests and their numbers (_core.scores_json)
#: ``role``: "calibration" for the anchor claims the calibrated reading was chosen on
#: (catalogue.CALIBRATION_CLAIMS), "validation" for every other
COLUMNS = ("id", "panel", "tier", "statement", "statistic", "threshold", "n", "p", "verdict", "note",
           "figure", "variant", "sweeps", "role", "scores")
FIGURE_ORDER = ("fig1", "fig2", "fig3", "fig4", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10",
                "s11", "s12", "s13", "s14", "s15", "methods")
COLOURS = {PASS: "#1a7f37", FAIL: "#cf222e", NOT_RUN: "#6e7781"}


def _atomic_write(path: Path, text: str) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def _p(x) -> str:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return ""
    return "" if not math.isfinite(x) else f"{x:.3g}"


def to_csv(results: Sequence[ClaimResult]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in results:
        row = r.as_row()
        row["p"] = _p(row["p"])
        row["role"] = role(r.id)
        w.writerow(row)
    return buf.getvalue()


def role(cid: str) -> str:
    """"calibration" for an anchor claim the calibrated reading was chosen on, else "validation"."""
    return "calibration" if cid in CALIBRATION_CLAIMS else "validation"


def _group_key(fig: str) -> tuple:
    return (FIGURE_ORDER.index(fig) if fig in FIGURE_ORDER else len(FIGURE_ORDER), fig)


def _num(x, digits: int = 3) -> str:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return ""
    return "" if not math.isfinite(v) else f"{v:.{digits}g}"


def read_s12(figures_dir: str | Path | None) -> list[dict] | None:
    """Rows of ``results/s12/s12.csv`` (the S12 figure's table: tracked datasets and simulated
    k_p values with tau, A0, frames, R^2), or None when S12 was not built."""
    if figures_dir is None:
        return None
    path = Path(figures_dir) / "s12" / "s12.csv"
    if not path.exists():
        return None
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def s12_html(rows: Sequence[dict], figures_dir: str | Path | None, link_prefix: str = "..") -> list[str]:
    """The S12 section: the figure, a table of the tracked datasets and of the simulated k_p
    values (tau +- se, A0, frames, R^2 of ln A, reach in units of tau) and links to each
    dataset's tracker output (area plot, overlay montage, fit.json)."""
    e = html.escape
    out = []
    png = f"{link_prefix}/s12/s12.png"
    if figures_dir is None or (Path(figures_dir) / "s12" / "s12.png").exists():
        out.append(f"<p><a href='{e(png)}'><img class='thumb' src='{e(png)}' alt='s12'></a></p>")
    out.append("<p>Measured wound closure of the real time-lapses under <code>tracker/data</code> "
               "(<code>woundheal track</code>, docs/tracker.md) beside the default simulated wound of "
               "Fig 1G, both as A(t)/A(0) against t/&tau;, &tau; fitted the same way (log-linear least "
               "squares of ln A over the frames with A in [0.05, 1] A(0)). The shared datasets are scratch "
               "assays of other cell lines, not the paper's MDCK wounds, so no claim is scored on them; "
               "C86 (fig1 section) checks the simulated leading-edge cells and reports the simulated &tau;.</p>")
    out.append("<table><tr><th>series</th><th>&tau;</th><th>&plusmn; se</th><th>unit</th><th>&tau; (h)</th>"
               "<th>A(0) fitted</th><th>frames</th><th>in fit</th><th>R&sup2; (ln A)</th>"
               "<th>t<sub>end</sub>/&tau;</th><th>A<sub>end</sub>/A(0)</th><th>tracker output</th></tr>")
    for r in rows:
        kind = r.get("kind", "")
        name = r.get("name", "")
        links = ""
        if kind == "measured":
            base = f"{link_prefix}/tracker/{name}"
            have = (lambda f: figures_dir is None or (Path(figures_dir) / "tracker" / name / f).exists())
            links = " ".join(f"<a href='{e(base)}/{f}'>{lab}</a>" for f, lab in
                             (("area_vs_time.png", "area plot"), ("overlay_montage.png", "overlays"),
                              ("fit.json", "fit.json"), ("area.csv", "area.csv")) if have(f))
        a0 = _num(r.get("A0"), 4)
        if a0 and r.get("A0_se") and _num(r.get("A0_se")):
            a0 += f" &plusmn; {_num(r.get('A0_se'), 2)}"
        unit_a0 = e(r.get("A0_units", ""))
        n_fit = r.get("n_fit", "")
        fit_lab = f"replicates: {n_fit}" if kind == "simulated" else str(n_fit)
        out.append(f"<tr><td>{e(r.get('label') or name)} <small>({e(kind)})</small></td>"
                   f"<td>{_num(r.get('tau'), 4)}</td><td>{_num(r.get('tau_se'), 2)}</td><td>{e(r.get('tau_units', ''))}</td>"
                   f"<td>{_num(r.get('tau_h'), 3)}</td><td>{a0} {unit_a0}</td><td>{e(str(r.get('n_frames', '')))}</td>"
                   f"<td>{e(fit_lab)}</td><td>{_num(r.get('r2'), 3)}</td><td>{_num(r.get('t_end_over_tau'), 3)}</td>"
                   f"<td>{_num(r.get('rel_end'), 3)}</td><td>{links}</td></tr>")
    out.append("</table>")
    return out


def scale_note(scale: str | None, spec: dict | None = None) -> str:
    """What the pipeline's ``scale`` means for the verdicts, in a sentence or three. ``spec``: the
    scale's entry of ``config/config.yaml`` ``scales`` (its ``held`` parameters and
    ``max_replicates``), used to name the cap."""
    if not scale:
        return ""
    if scale == "paper":
        return ("Scale paper: the paper's grids and replicate counts (config/config.yaml). These are the "
                "replication's verdicts.")
    spec = spec or {}
    held = spec.get("held") or {}
    bits = []
    if "t_max" in held:
        bits.append(f"runs stop at t_max = {float(held['t_max']):g} min")
    if "max_replicates" in spec:
        bits.append(f"at most {spec['max_replicates']} replicate(s) a point")
    if "N" in held:
        bits.append(f"N = {held['N']} cells")
    if spec.get("grids") or spec.get("thin"):
        bits.append("grids cut to a few values")
    how = f" ({'; '.join(bits)})" if bits else ""
    return (f"Scale {scale}: a reduced run{how}. It shows that the pipeline works; it is not the replication. "
            "A claim whose statistic the reduction decides (every run it compares censored at t_max, a "
            "grid with one value, or a test that could not reach p < 0.05 with this many replicates) is NOT "
            "RUN and says why; the other verdicts rest on few replicates and short runs. The replication's verdicts are those of scale paper (snakemake --profile "
            "config/profiles/default).")


def _test_html(cid: str) -> str:
    """The spec's test of ``cid`` as a collapsed block (bold markers kept, the rest escaped)."""
    text = test_text(cid)
    if not text:
        return ""
    body = html.escape(text)
    parts = body.split("**")
    body = "".join(f"<b>{x}</b>" if i % 2 else x for i, x in enumerate(parts))
    return f"<details><summary>spec's test</summary><div class='test'>{body}</div></details>"


def to_html(results: Sequence[ClaimResult], figures_dir: str | Path | None = None, link_prefix: str = "..",
            title: str = "woundheal: the paper's claims against the model", context: str = "",
            scale: str | None = None, scale_spec: dict | None = None) -> str:
    """The report page. ``link_prefix``: path from the page to ``results/`` (thumbnails link to
    ``<link_prefix>/<figure>/<figure>.png``); ``figures_dir``: the ``results/`` folder, used only to
    say which figures exist."""
    e = html.escape
    c = counts(results)
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title><style>",
           "body{font-family:sans-serif;margin:1.5em;max-width:1400px} table{border-collapse:collapse;width:100%}",
           "td,th{border:1px solid #d0d7de;padding:4px 6px;vertical-align:top;font-size:13px;overflow-wrap:anywhere}",
           "th{background:#f6f8fa} .v{font-weight:bold;color:#fff;text-align:center;white-space:nowrap}",
           "tr.variant td{background:#fff8c5;font-style:italic} img.thumb{max-width:260px;border:1px solid #ccc}",
           ".stat{font-family:monospace;font-size:12px} h2{margin-top:1.6em}",
           ".test{white-space:pre-wrap;font-size:12px} .scale{padding:8px 12px;border-left:6px solid #6e7781;background:#f6f8fa}",
           ".scale.reduced{border-color:#bf8700;background:#fff8c5}",
           "</style></head><body>", f"<h1>{e(title)}</h1>"]
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    note = scale_note(scale, scale_spec)
    if note:
        out.append(f"<p class='scale{'' if scale == 'paper' else ' reduced'}'><b>{e(note)}</b></p>")
    out.append(f"<p>{e(context)} Generated {stamp}. Each claim's statement and the spec's test for it are in "
               "its row (woundheal.claims.catalogue and woundheal.claims.spec_tests); how the checks "
               "work and where they deviate from the spec's tests: docs/claims.md. A FAIL means the model, as run "
               "here, does not reproduce the claim; the measured numbers are in the row.</p>")
    out.append("<h2>Headline</h2><table><tr><th>tier</th>" + "".join(f"<th>{v}</th>" for v in VERDICTS) + "<th>total</th></tr>")
    tot = dict.fromkeys(VERDICTS, 0)
    for tier, cc in c.items():
        out.append(f"<tr><td>tier {tier}</td>" + "".join(f"<td>{cc[v]}</td>" for v in VERDICTS) + f"<td>{sum(cc.values())}</td></tr>")
        for v in VERDICTS:
            tot[v] += cc[v]
    out.append("<tr><th>all</th>" + "".join(f"<th>{tot[v]}</th>" for v in VERDICTS) + f"<th>{sum(tot.values())}</th></tr></table>")
    prim = [r for r in results if not r.variant]
    val = [r for r in prim if r.id not in CALIBRATION_CLAIMS]
    vc = {v: sum(r.verdict == v for r in val) for v in VERDICTS}
    out.append(f"<p><b>Calibration claims are not evidence.</b> The default model is the calibrated reading "
               f"(docs/model.md, 'Readings'): its open choices were picked on the anchor claims "
               f"{', '.join(CALIBRATION_CLAIMS)} only (marked <i>used for calibration</i> below), on seeds of "
               f"their own. The other {len(val)} claims are validation, never tuned to: "
               + ", ".join(f"{vc[v]} {v}" for v in VERDICTS) + ". Rows labelled 'sensitivity variant: literal' "
               "re-evaluate a claim with the literal reading of Table 1.</p>")
    n_var = sum(1 for r in results if r.variant)
    if n_var:
        out.append(f"<p>{n_var} sensitivity-variant row(s) (highlighted) follow the claims they re-evaluate; "
                   "they are not counted above.</p>")
    groups: dict[str, list[ClaimResult]] = {}
    for r in results:
        groups.setdefault(r.figure or "methods", []).append(r)
    s12_rows = read_s12(figures_dir)
    if s12_rows is not None:
        groups.setdefault("s12", [])
    out.append("<p>Figures: " + " ".join(f"<a href='#{e(g)}'>{e(g)}</a>" for g in sorted(groups, key=_group_key)) + "</p>")
    for g in sorted(groups, key=_group_key):
        rows = groups[g]
        out.append(f"<h2 id='{e(g)}'>{e(g)}</h2>")
        if g == "s12" and s12_rows is not None:
            out.extend(s12_html(s12_rows, figures_dir, link_prefix))
            if not rows:
                continue
        elif g != "methods":
            png = f"{link_prefix}/{g}/{g}.png"
            exists = figures_dir is None or (Path(figures_dir) / g / f"{g}.png").exists()
            if exists:
                out.append(f"<p><a href='{e(png)}'><img class='thumb' src='{e(png)}' alt='{e(g)}'></a></p>")
            else:
                out.append(f"<p><i>{e(g)}: no figure drawn (results/{e(g)}/{e(g)}.png does not exist).</i></p>")
        out.append("<table><tr><th>id</th><th>tier</th><th>panel</th><th>statement</th><th>verdict</th>"
                   "<th>measured</th><th>threshold (spec test)</th><th>n</th><th>p</th><th>note</th></tr>")
        for r in rows:
            cls = " class='variant'" if r.variant else ""
            label = (e(r.id) + (f"<br>sensitivity variant: {e(r.variant)}" if r.variant else "")
                     + ("<br><i>used for calibration</i>" if r.id in CALIBRATION_CLAIMS else ""))
            out.append(f"<tr{cls}><td>{label}</td><td>{r.tier}</td><td>{e(r.panel)}</td><td>{e(r.statement)}{_test_html(r.id)}</td>"
                       f"<td class='v' style='background:{COLOURS.get(r.verdict, '#888')}'>{e(r.verdict)}</td>"
                       f"<td class='stat'>{e(r.statistic)}</td><td>{e(r.threshold)}</td><td>{e(str(r.n))}</td>"
                       f"<td>{_p(r.p)}</td><td>{e(r.note)}</td></tr>")
        out.append("</table>")
    out.append("</body></html>")
    return "\n".join(out)


def write_report(results: Sequence[ClaimResult], out_dir: str | Path, figures_dir: str | Path | None = None,
                 link_prefix: str = "..", context: str = "", scale: str | None = None,
                 scale_spec: dict | None = None) -> dict:
    """Write ``claims.csv`` and ``index.html`` to ``out_dir`` (atomically); returns their paths."""
    out_dir = Path(out_dir)
    return dict(csv=_atomic_write(out_dir / "claims.csv", to_csv(results)),
                html=_atomic_write(out_dir / "index.html", to_html(results, figures_dir, link_prefix, context=context,
                                                                    scale=scale, scale_spec=scale_spec)))


def build_report(results_dir: str | Path = "results", out_dir: str | Path | None = None,
                 figures: Iterable[str] | None = None, context: str = "", scale: str | None = None,
                 scale_spec: dict | None = None) -> list[ClaimResult]:
    """Evaluate every claim on the figure summaries under ``results_dir`` (whichever exist, or
    ``figures``) and write the report to ``out_dir`` (default ``results_dir/report``). ``scale``,
    ``scale_spec``: the pipeline's scale and its ``scales`` entry, named in the headline
    (:func:`scale_note`)."""
    results_dir = Path(results_dir)
    out_dir = Path(out_dir) if out_dir is not None else results_dir / "report"
    data = load_summaries(results_dir, figures)
    rows = evaluate(data)
    prefix = os.path.relpath(results_dir, out_dir)
    write_report(rows, out_dir, figures_dir=results_dir, link_prefix=prefix,
                 context=context or f"Figure summaries read: {', '.join(sorted(data)) or 'none'}.",
                 scale=scale, scale_spec=scale_spec)
    return rows
