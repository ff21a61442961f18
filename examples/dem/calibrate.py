#!/usr/bin/python3
"""Calibrate one reference-DEM parameter against target values, and write a report.

Writes OUT/calib.cfg, runs thmc_dem_calibrate on it (progress on stderr; every DEM run is cached in
OUT/../cache or --cache, keyed by its full parameter text), then OUT/report.md and OUT/calibration.png.

  examples/dem/calibrate.py --targets paper-ic --out build/calibrate/ic          # the paper's IC yields
  examples/dem/calibrate.py --targets 0:8.39e6,10:2.3e6 --parameter hydrate.alpha_s --bracket 10 100 \\
      --seeds 1 2 3 --fit both --set sample.particles=1500 --out build/calibrate/mine
  examples/dem/calibrate.py --targets 0:4.2e6,10:2.9e6 --metric peak_q_Pa --scene examples/dem/scenes/ctc.cfg \\
      --set load.confining_stress=1e6 --out build/calibrate/ctc            # a user's own peak strengths
  examples/dem/calibrate.py --report-only --out build/calibrate/ic                # redo report and plot

Only the Python standard library and matplotlib (Debian's python3-matplotlib) are used.
"""
import argparse
import json
import math
import os
import subprocess
import sys

from paper_targets import PAPER_IC  # docs/physics.md section 9, IC structural yield (MPa)

PAPER = {  # as targets, Pa
    "paper-ic": ",".join(f"{w}:{macro:g}e6" for w, (macro, _) in PAPER_IC.items()),
    "paper-ic-micro": ",".join(f"{w}:{micro:g}e6" for w, (_, micro) in PAPER_IC.items()),
}


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="output directory (calib.cfg, result.json, report.md, png)")
    ap.add_argument("--targets", help="W:VALUE,W:VALUE,... or " + " | ".join(PAPER))
    ap.add_argument("--parameter", default="hydrate.alpha_s")
    ap.add_argument("--bracket", nargs=2, type=float, default=[10, 100])
    ap.add_argument("--metric", default=None, help="summary.json key (default yield_macro, yield_micro for paper-ic-micro)")
    ap.add_argument("--vary", default="hydrate.salinity")
    ap.add_argument("--seeds", nargs="+", type=int, default=[1])
    ap.add_argument("--fit", default="both", choices=["each", "all", "both"])
    ap.add_argument("--tolerance", type=float, default=0.02)
    ap.add_argument("--max-iterations", type=int, default=8)
    ap.add_argument("--scatter", type=float, default=0.0,
                    help="sd of ln(metric) of one sample, for the uncertainty when only one seed is run")
    ap.add_argument("--scene", default="examples/dem/scenes/ic.cfg")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="thmc_dem key (repeatable)")
    ap.add_argument("--cache", default=None, help="run cache (default: OUT/../cache, shared by calibrations)")
    ap.add_argument("--exe", default=os.environ.get("THMC_DEM_CALIBRATE", "build/release/examples/dem/thmc_dem_calibrate"))
    ap.add_argument("--report-only", action="store_true", help="only rewrite report.md and the plot from result.json")
    return ap.parse_args()


def write_config(a):
    targets = PAPER.get(a.targets, a.targets)
    if not targets:
        sys.exit("calibrate.py: --targets is required")
    metric = a.metric or ("yield_micro" if a.targets == "paper-ic-micro" else "yield_macro")
    cache = a.cache or os.path.join(os.path.dirname(os.path.abspath(a.out.rstrip("/"))), "cache")
    sets = list(a.set)
    if a.scene.endswith("ic.cfg") and not any(s.startswith("hydrate.normalisation=") for s in sets):
        sets.append("hydrate.normalisation=geometric")
    lines = [
        "# written by examples/dem/calibrate.py",
        f"calibrate.scene = {a.scene}",
        f"calibrate.parameter = {a.parameter}",
        f"calibrate.bracket = {a.bracket[0]:g} {a.bracket[1]:g}",
        f"calibrate.metric = {metric}",
        f"calibrate.vary = {a.vary}",
        "calibrate.targets = " + " ".join(t.strip() for t in targets.split(",")),
        "calibrate.seeds = " + " ".join(str(s) for s in a.seeds),
        f"calibrate.fit = {a.fit}",
        f"calibrate.tolerance = {a.tolerance:g}",
        f"calibrate.max_iterations = {a.max_iterations}",
        f"calibrate.scatter = {a.scatter:g}",
        f"calibrate.cache = {cache}",
    ] + [s.replace("=", " = ", 1) for s in sets]
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "calib.cfg")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def fmt(v, d=3):
    return "-" if v is None else f"{v:.{d}g}"


def report(out):
    with open(os.path.join(out, "result.json")) as f:
        r = json.load(f)
    par, metric, vary = r["parameter"], r["metric"], r["vary"]
    scale, unit = (1e-6, "MPa") if ("yield" in metric or metric.endswith("_Pa")) else (1.0, "")
    targets = {t["vary"]: t["target"] for t in r["targets"]}
    md = [f"# Calibration of `{par}` against `{metric}`", ""]
    md += [f"- targets ({vary}: {metric}, {unit}): " + ", ".join(f"{w:g}: {v * scale:.3g}" for w, v in targets.items()),
           f"- bracket {r['bracket'][0]:g} .. {r['bracket'][1]:g}, sample seeds {' '.join(map(str, r['seeds']))}, "
           f"tolerance {r['tolerance']:g}" + (f", one-sample scatter (sd ln) given: {r['scatter_given']:g}"
                                               if r.get("scatter_given") else ""),
           f"- DEM keys: {' '.join(r['overrides']) or '(scene only)'}",
           f"- runs: {r['runs']} new, {r['cached']} from the cache ({r['cache']})", ""]
    md += ["| fit | " + vary + " | " + par + " | sigma (ln) | range (1 sigma) | slope d ln m / d ln p | rms ln misfit | converged | note |",
           "|---|---|---|---|---|---|---|---|---|"]
    for f in r["fits"]:
        v, s = f["value"], f["sigma_ln"]
        rng = f"{v * math.exp(-s):.3g} .. {v * math.exp(s):.3g}" if (v is not None and s is not None) else "-"
        md.append(f"| {f['kind']} | {fmt(f['vary'])} | {fmt(v, 4)} | {fmt(s, 2)} | {rng} | {fmt(f['slope'], 2)} | "
                  f"{fmt(f['residual_rms_ln'], 2)} | {'yes' if f['converged'] else 'no'} | {f['note']} |")
    md += ["", f"Evaluated points ({metric} in {unit}, per seed):", "",
           f"| {vary} | {par} | mean | per seed | scatter (ln) |", "|---|---|---|---|---|"]
    for p in r["points"]:
        vals = " / ".join("-" if x is None else f"{x * scale:.3g}" for x in p["values"])
        md.append(f"| {p['vary']:g} | {p['parameter']:g} | {fmt(p['mean'] and p['mean'] * scale)} | {vals} | {fmt(p['scatter_ln'], 2)} |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, (w, t) in enumerate(sorted(targets.items())):
            c = colours[k % len(colours)]
            pts = sorted((p["parameter"], p["mean"]) for p in r["points"] if p["vary"] == w and p["mean"] is not None)
            if pts:
                ax1.plot([x for x, _ in pts], [y * scale for _, y in pts], "o-", color=c, label=f"{vary.split('.')[-1]} = {w:g}")
            for p in r["points"]:
                if p["vary"] == w:
                    ax1.plot([p["parameter"]] * len(p["values"]), [x * scale for x in p["values"] if x is not None] +
                             [math.nan] * sum(x is None for x in p["values"]), ".", color=c, alpha=0.4)
            ax1.axhline(t * scale, color=c, ls=":", lw=1)
        ax1.set_xscale("log"); ax1.set_yscale("log")
        ax1.set_xlabel(par); ax1.set_ylabel(f"{metric} ({unit})"); ax1.legend(fontsize=8)
        ax1.set_title("evaluated points (dots: seeds), targets dotted")
        each = [f for f in r["fits"] if f["kind"] == "each" and f["value"] is not None]
        if each:
            ax2.errorbar([f["vary"] for f in each], [f["value"] for f in each],
                         yerr=[[f["value"] * (1 - math.exp(-(f["sigma_ln"] or 0))) for f in each],
                               [f["value"] * (math.exp(f["sigma_ln"] or 0) - 1) for f in each]],
                         fmt="o-", capsize=3, label="fit per target")
        for f in r["fits"]:
            if f["kind"] == "all" and f["value"] is not None:
                ax2.axhline(f["value"], color="k", ls="--", lw=1, label=f"one value for all: {f['value']:.3g}")
        ax2.set_xlabel(vary); ax2.set_ylabel(par); ax2.legend(fontsize=8); ax2.set_title(f"fitted {par}")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "calibration.png"), dpi=120)
        md += ["", "![calibration](calibration.png)"]
    except ImportError:
        md += ["", "(matplotlib not available: no plot)"]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md[:12 + len(r["fits"])]))


def main():
    a = parse_args()
    if not a.report_only:
        cfg = write_config(a)
        cmd = [a.exe, cfg, "--output", os.path.join(a.out, "result.json")]
        print("+", " ".join(cmd), file=sys.stderr)
        rc = subprocess.call(cmd)
        if rc != 0:
            sys.exit(f"calibrate.py: thmc_dem_calibrate failed (exit {rc})")
    report(a.out)


if __name__ == "__main__":
    main()
