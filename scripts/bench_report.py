#!/usr/bin/python3
"""bench.html and figures/ of `ikbench bench` from DIR/bench.json (run with Debian's python3 and
python3-matplotlib). Usage: bench_report.py DIR. The scores and picks are bench.json's (computed by
ikbench, docs/benchmark.md); this script only draws them."""
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

UNIT = {"max_error_m": ("peak error [mm]", 1e3), "mean_error_reachable_m": ("mean error while reachable [mm]", 1e3),
        "max_rotation_error_rad": ("peak rotation error [mrad]", 1e3), "solve_rate": ("targets reached [%]", 100)}


def family_figure(family, tolerance, out):
    """Per solver: the median of the family's metric with its p10-p90 bar, and the success rate."""
    rows = family["ranking"]
    label, scale = UNIT.get(family["metric"], (family["metric"], 1))
    names = [r["solver"] for r in rows]
    y = range(len(rows))
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 0.35 * len(rows) + 1.4), sharey=True)
    med = [(r["median_error"] or math.nan) * scale for r in rows]
    lo = [(r["error_p10"] or math.nan) * scale for r in rows]
    hi = [(r["error_p90"] or math.nan) * scale for r in rows]
    a.plot(med, list(y), "o", color="#4477aa")
    a.axvline(tolerance * scale, color="#cc3311", linestyle="--", label=f"tolerance {tolerance * scale:g}")
    a.legend(loc="lower right", fontsize="small")
    a.errorbar(med, list(y), xerr=[[max(0, m - l) for m, l in zip(med, lo)], [max(0, h - m) for m, h in zip(med, hi)]],
               fmt="none", ecolor="black", capsize=3)
    positive = [v for v in lo + med if v > 0 and math.isfinite(v)]
    if family["metric"] != "solve_rate" and positive and max(positive) / min(positive) > 100:
        a.set_xscale("log")
    a.set_xlabel(label + " (median, p10-p90 over cases)")
    a.set_yticks(list(y))
    a.set_yticklabels(names)
    a.invert_yaxis()
    b.barh(list(y), [100 * r["success_rate"] for r in rows], color="#228833")
    b.set_xlim(0, 100)
    b.set_xlabel("cases that succeed [%]")
    fig.suptitle(family["family"])
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def table(family):
    label, scale = UNIT.get(family["metric"], (family["metric"], 1))

    def cell(v, s=1.0, f="{:.2f}"):
        return "–" if v is None else f.format(v * s)

    head = ("<tr><th>rank</th><th>solver</th><th>success</th><th>median " + html.escape(label) +
            "</th><th>p10–p90</th><th>peak θ̇/θ̇max</th><th>KE [J]</th><th>time [ns]</th></tr>")
    body = "".join(
        f"<tr><td>{r['rank']}</td><td>{html.escape(r['solver'])}</td><td>{r['succeeded']}/{r['cases']}</td>"
        f"<td>{cell(r['median_error'], scale)}</td><td>{cell(r['error_p10'], scale)}–{cell(r['error_p90'], scale)}</td>"
        f"<td>{cell(r['peak_speed_ratio'])}</td><td>{cell(r['median_kinetic_energy_J'], 1, '{:.4f}')}</td>"
        f"<td>{cell(r['solve_time_sgm_ns'], 1, '{:.0f}')}</td></tr>" for r in family["ranking"])
    return f"<table>{head}{body}</table>"


def main():
    d = sys.argv[1]
    with open(os.path.join(d, "bench.json"), encoding="utf-8") as f:
        b = json.load(f)
    os.makedirs(os.path.join(d, "figures"), exist_ok=True)
    rules = {r["family"]: r for r in b["rules"]}
    parts = [f"<h1>ikbench bench {html.escape(b['robot'])}</h1>",
             f"<p>ikbench {html.escape(b['version'])}; reach {b['placement']['reach_m']:.3f} m; "
             f"{len(b['results'])} cases in {b['wall_time_s']:.0f} s. The rule: docs/benchmark.md.</p>",
             "<table><tr><th>path</th><th>family</th><th>scale</th><th>margin [m]</th><th>postures</th><th>note</th></tr>" +
             "".join(f"<tr><td>{p['path']}</td><td>{p['family']}</td><td>{p['scale']}</td><td>{p['margin_m'] or 0:.3f}</td>"
                     f"<td>{p['postures']}</td><td>{html.escape(p['note'])}</td></tr>" for p in b["paths"]) + "</table>"]
    for fam in b["scores"]:
        name = f"figures/{fam['family']}.png"
        rule = rules[fam["family"]]
        family_figure(fam, rule["tolerance"], os.path.join(d, name))
        parts.append(f"<h2>{html.escape(fam['family'])}</h2><p><b>Pick {html.escape(fam['pick'])}.</b></p>"
                     f"<p>Success: no divergence, no limit left, <code>{rule['metric']}</code> within "
                     f"{rule['tolerance']} ({html.escape(rule['why'])}).</p>{table(fam)}"
                     f"<p><img src=\"{name}\" alt=\"{fam['family']}\"></p>")
    page = ("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>ikbench bench " + html.escape(b["robot"]) +
            "</title><style>body{font-family:sans-serif;max-width:60em;margin:auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:2px 6px}img{max-width:100%}</style></head><body>" +
            "".join(parts) + "</body></html>\n")
    with open(os.path.join(d, "bench.html"), "w", encoding="utf-8") as f:
        f.write(page)


if __name__ == "__main__":
    main()
