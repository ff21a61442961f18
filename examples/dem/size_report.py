#!/usr/bin/python3
"""Size effect and hypotheses of the IC structural yield (examples/dem/run_size.sh, run_hypotheses.sh).

  examples/dem/size_report.py [SIZE_DIR] [--hypotheses HYP_DIR]
      SIZE_DIR (default build/dem_size): nN_sS/ic_wW/summary.json -> SIZE_DIR/plots/size_effect.{md,png};
      nN_sS/csrETA_wW and nN_sS/ctcMPA_wW (run_size.sh N:SEED:WS:TESTS) -> SIZE_DIR/plots/paths.{md,png}
      --figures DIR: copies both plots to DIR (examples/dem/figures holds the REPORT's copies)
      HYP_DIR: VARIANT/ic_wW/summary.json -> HYP_DIR/plots/hypotheses.md; and the yield-definition
      variants, recomputed from the time series of HYP_DIR/base (and of the 1,500-sphere size runs)

Yields are the summaries' yield_macro / yield_micro (README.md, Metrics). The yield definition is
ported from src/analysis.cpp (checked here against the summaries: same value for the default bins).
Standard library and matplotlib only.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import statistics

from paper_targets import PAPER_CSR as _PAPER_CSR, PAPER_CTC_SLOPE, PAPER_IC as PAPER  # docs/physics.md 9

PAPER_CSR = {k: v[0] for k, v in _PAPER_CSR.items()}  # (eta, w): macro yield, MPa
WS = (0, 3, 6, 10)


def load(path):
    with open(path) as f:
        return json.load(f)


def stress(s, key):
    v = s.get(key)
    return None if v is None else v["stress_Pa"] / 1e6


# ---- the structural yield of src/analysis.cpp, with its knobs ----
def structural_yield(p, y, sign, p_min, log_axis=False, peaked=False, bin=0.025, half_window=4):
    lp = [math.log(a) for a in p if a >= p_min and a > 0]
    if not lp:
        return None
    lo, hi = min(lp), max(lp)
    if not (hi - lo > (2 * half_window + 8) * bin):
        return None
    n = int(math.ceil((hi - lo) / bin))
    s, c = [0.0] * n, [0] * n
    for a, v in zip(p, y):
        if not (a >= p_min and a > 0):
            continue
        b = min(n - 1, int((math.log(a) - lo) / bin))
        s[b] += v
        c[b] += 1
    mean = [0.0] * n
    last = -1
    for b in range(n):
        if c[b] == 0:
            continue
        mean[b] = s[b] / c[b]
        if last < 0:
            for k in range(b):
                mean[k] = mean[b]
        else:
            for k in range(last + 1, b):
                mean[k] = mean[last] + (mean[b] - mean[last]) * (k - last) / (b - last)
        last = b
    for k in range(last + 1, n):
        mean[k] = mean[last]
    smooth = []
    for b in range(n):
        a, z = max(0, b - half_window), min(n - 1, b + half_window)
        smooth.append(sum(mean[a:z + 1]) / (z - a + 1))
    first, last_bin = half_window + 1, n - 2 - half_window
    g = [-math.inf] * n
    best, gbest = -1, -math.inf
    for b in range(first, last_bin + 1):
        g[b] = sign * (smooth[b + 1] - smooth[b - 1]) / (2 * bin)
        if not log_axis:
            g[b] /= math.exp(lo + (b + 0.5) * bin)
        if g[b] > gbest:
            gbest, best = g[b], b
    if best < 0 or not gbest > 0 or best <= first + 1 or (best >= last_bin - 1 and not peaked):
        return None
    shift = 0.0
    a, z = max(first, best - half_window), min(last_bin, best + half_window)
    if z - a >= 2:
        S = [0.0] * 5
        T = [0.0] * 3
        for k in range(a, z + 1):
            u = k - best
            for m in range(5):
                S[m] += u ** m
                if m < 3:
                    T[m] += g[k] * u ** m

        def det3(a1, a2, a3, b1, b2, b3, c1, c2, c3):
            return a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1)
        d = det3(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4])
        c1 = det3(S[0], T[0], S[2], S[1], T[1], S[3], S[2], T[2], S[4]) / d
        c2 = det3(S[0], S[1], T[0], S[1], S[2], T[1], S[2], S[3], T[2]) / d
        if c2 < 0:
            shift = min(max(-c1 / (2 * c2), a - best), z - best)
    return math.exp(lo + (best + 0.5 + shift) * bin)


def bilinear_yield(p, e, p_min):
    """Intersection of two straight lines fitted to e(ln p') on either side of the best break point."""
    pts = [(math.log(a), v) for a, v in zip(p, e) if a >= p_min]
    n = len(pts)
    if n < 20:
        return None

    def fit(seg):
        m = len(seg)
        sx = sum(x for x, _ in seg); sy = sum(y for _, y in seg)
        sxx = sum(x * x for x, _ in seg); sxy = sum(x * y for x, y in seg)
        den = m * sxx - sx * sx
        if den == 0:
            return None
        k = (m * sxy - sx * sy) / den
        c = (sy - k * sx) / m
        return k, c, sum((y - c - k * x) ** 2 for x, y in seg)
    best = None
    for j in range(10, n - 10, max(1, n // 200)):
        f1, f2 = fit(pts[:j]), fit(pts[j:])
        if f1 and f2 and (best is None or f1[2] + f2[2] < best[0]):
            best = (f1[2] + f2[2], f1, f2)
    if best is None or best[1][0] == best[2][0]:
        return None
    (k1, c1, _), (k2, c2, _) = best[1], best[2]
    return math.exp((c2 - c1) / (k1 - k2))


def stress_at_breakage(p, b, level=0.5):
    for k in range(1, len(p)):
        if b[k - 1] < level <= b[k]:
            t = (level - b[k - 1]) / (b[k] - b[k - 1])
            return math.exp(math.log(p[k - 1]) + t * (math.log(p[k]) - math.log(p[k - 1])))
    return None


def loading_branch(run_dir):
    p, e, b = [], [], []
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        for r in csv.DictReader(f):
            if float(r["stage"]) != 2:
                continue
            p.append(float(r["p"])); e.append(float(r["e"])); b.append(float(r["breakage"]))
    k = max(range(len(p)), key=lambda i: p[i]) + 1
    return p[:k], e[:k], b[:k]


DEFINITIONS = [  # name, function(p, e, b, p_min) -> Pa or None
    ("default: bins 0.025, window +-4 (summary)", lambda p, e, b, m: structural_yield(p, e, -1, m)),
    ("window +-2", lambda p, e, b, m: structural_yield(p, e, -1, m, half_window=2)),
    ("window +-8", lambda p, e, b, m: structural_yield(p, e, -1, m, half_window=8)),
    ("bins 0.0125", lambda p, e, b, m: structural_yield(p, e, -1, m, bin=0.0125)),
    ("bins 0.05", lambda p, e, b, m: structural_yield(p, e, -1, m, bin=0.05)),
    ("from 4 x 200 kPa", lambda p, e, b, m: structural_yield(p, e, -1, 2 * m)),
    ("gradient against ln p'", lambda p, e, b, m: structural_yield(p, e, -1, m, log_axis=True)),
    ("bilinear e-ln p' (two lines)", lambda p, e, b, m: bilinear_yield(p, e, m)),
    ("micro: default", lambda p, e, b, m: structural_yield(p, b, +1, m)),
    ("micro: p' at B = 0.5", lambda p, e, b, m: stress_at_breakage(p, b, 0.5)),
]


def definitions_table(runs, title):
    """runs: {w: run_dir}. Every definition at every w, with the 10/0 ratio."""
    md = [f"### Yield definitions: {title}", "",
          "| definition | " + " | ".join(f"{w} wt%" for w in WS) + " | 10/0 | paper 10/0 |",
          "|---|" + "---|" * (len(WS) + 2)]
    data = {w: loading_branch(d) for w, d in runs.items()}
    for name, fn in DEFINITIONS:
        vals = {w: fn(*data[w], 4e5) for w in data}
        cells = [("-" if vals.get(w) is None else f"{vals[w] / 1e6:.2f}") for w in WS]
        ratio = (vals[10] / vals[0]) if vals.get(10) and vals.get(0) else None
        paper = PAPER[10][1] / PAPER[0][1] if name.startswith("micro") else PAPER[10][0] / PAPER[0][0]
        md.append(f"| {name} | " + " | ".join(cells) + f" | {'-' if ratio is None else f'{ratio:.2f}'} | {paper:.2f} |")
    # Check the port against the summaries.
    for w, d in runs.items():
        s = load(os.path.join(d, "summary.json"))
        mine = DEFINITIONS[0][1](*data[w], 4e5)
        ref = stress(s, "yield_macro")
        if ref is not None and mine is not None and abs(mine / 1e6 / ref - 1) > 2e-3:
            md.append(f"\n(port differs from summary.json at {w} wt%: {mine / 1e6:.4f} vs {ref:.4f} MPa)")
    return md


PACKINGS = ("dense", "e0_1.0", "base", "loose")  # run_hypotheses.sh: the same sample keys but the preparation friction


class E0Curve:
    """ln(yield) against e0 per salinity, piecewise linear through the 1,500-sphere preparations of
    run_hypotheses.sh (dense, e0_1.0, base, loose); factor(w, e0) moves a yield at e0 to e0 = 1.0."""

    def __init__(self, hyp_dir):
        self.pts = {}
        for w in WS:
            pts = []
            for v in PACKINGS:
                try:
                    s = load(os.path.join(hyp_dir, f"{v}/ic_w{w}/summary.json"))
                except OSError:
                    continue
                if stress(s, "yield_macro"):
                    pts.append((s["void_ratio_start"], math.log(stress(s, "yield_macro"))))
            if len(pts) >= 2:
                self.pts[w] = sorted(pts)

    def complete(self):
        return len(self.pts) == len(WS)

    def ln_yield(self, w, e):
        p = self.pts[w]
        k = 0 if e <= p[0][0] else len(p) - 2 if e >= p[-1][0] else max(i for i in range(len(p) - 1) if p[i][0] <= e)
        (e1, y1), (e2, y2) = p[k], p[k + 1]
        return y1 + (y2 - y1) * (e - e1) / (e2 - e1)

    def factor(self, w, e0):
        return math.exp(self.ln_yield(w, 1.0) - self.ln_yield(w, e0))

    def describe(self):
        return "; ".join(f"{w} wt%: " + ", ".join(f"e0 {e:.3f} -> {math.exp(y):.2f}" for e, y in self.pts[w]) for w in WS)


def mean_sd(v):
    """'mean +- sd' of the values (two decimals; the sd only for more than one), '-' for none."""
    if not v:
        return "-"
    return f"{statistics.mean(v):.2f}" + (f" +- {statistics.stdev(v):.2f}" if len(v) > 1 else "")


def errorbar_against_salinity(ax, values, shift, label):
    """values: {w: [one value per sample]}: mean against w + shift, error bar the sd (0 for one sample)."""
    ws = [w for w in WS if values.get(w)]
    if ws:
        ax.errorbar([w + shift for w in ws], [statistics.mean(values[w]) for w in ws],
                    yerr=[statistics.stdev(values[w]) if len(values[w]) > 1 else 0 for w in ws],
                    fmt="o-", capsize=3, label=label)


def size_report(size_dir, hyp_dir=None):
    rows = {}  # (N, seed) -> {w: (macro, micro, e0)}
    for f in sorted(glob.glob(os.path.join(size_dir, "n*_s*/ic_w*/summary.json"))):
        m = re.search(r"n(\d+)_s(\d+)/ic_w(\d+)/", f)
        n, seed, w = int(m.group(1)), int(m.group(2)), int(m.group(3))
        s = load(f)
        rows.setdefault((n, seed), {})[w] = (stress(s, "yield_macro"), stress(s, "yield_micro"), s["void_ratio_start"],
                                             s.get("cpu_time_s"), s.get("breakage_end"))
    sizes = sorted({n for n, _ in rows})
    md = ["## IC structural yield against sample size (geometric reading)", "",
          "Per sample (macro / micro, MPa; e0 = void ratio at the start of loading):", "",
          "| spheres | seed | e0 | " + " | ".join(f"{w} wt%" for w in WS) + " | 10/0 macro | CPU s (per run) |",
          "|---|---|---|" + "---|" * (len(WS) + 2)]
    for (n, seed), r in sorted(rows.items()):
        e0 = next(iter(r.values()))[2]
        cells = [(f"{r[w][0]:.2f} / {r[w][1]:.2f}" if w in r and r[w][0] and r[w][1] else ("running" if w not in r else "none"))
                 for w in WS]
        ratio = f"{r[10][0] / r[0][0]:.2f}" if 10 in r and 0 in r and r[10][0] and r[0][0] else "-"
        cpu = "/".join(f"{r[w][3]:.0f}" for w in WS if w in r and r[w][3])
        md.append(f"| {n} | {seed} | {e0:.3f} | " + " | ".join(cells) + f" | {ratio} | {cpu} |")
    md += ["", "Mean +- standard deviation over the samples (macro, MPa), and off the paper:", "",
           "| spheres | samples | " + " | ".join(f"{w} wt%" for w in WS) + " | 10/0 |",
           "|---|---|" + "---|" * (len(WS) + 1)]
    stats = {}
    for n in sizes:
        cells, per_w = [], {}
        for w in WS:
            v = [r[w][0] for (nn, _), r in rows.items() if nn == n and w in r and r[w][0]]
            if v:
                mu = statistics.mean(v)
                sd = statistics.stdev(v) if len(v) > 1 else None
                per_w[w] = (mu, sd, len(v))
                cells.append(mean_sd(v) + f" ({100 * (mu / PAPER[w][0] - 1):+.0f} %)")
            else:
                cells.append("-")
        stats[n] = per_w
        k = max((v[2] for v in per_w.values()), default=0)
        ratios = [r[10][0] / r[0][0] for (nn, _), r in rows.items() if nn == n and 10 in r and 0 in r and r[10][0] and r[0][0]]
        rt = mean_sd(ratios)
        md.append(f"| {n} | {k} | " + " | ".join(cells) + f" | {rt} |")
    md.append("| paper (~40,000) | | " + " | ".join(f"{PAPER[w][0]:.2f}" for w in WS) + f" | {PAPER[10][0] / PAPER[0][0]:.2f} |")
    curve = E0Curve(hyp_dir) if hyp_dir else None
    sens = curve if curve and curve.complete() else None
    if sens:
        md += ["", "Moved to the paper's e0 = 1.0 along the measured ln(yield)-e0 curve (1,500 spheres, seed 1, "
               "preparation friction 0.2 / 0.4 / 0.5 / 1.0, piecewise linear; " + sens.describe() +
               " MPa), per sample, then mean +- sd (macro, MPa):", "",
               "| spheres | " + " | ".join(f"{w} wt%" for w in WS) + " | 10/0 |", "|---|" + "---|" * (len(WS) + 1)]
        for n in sizes:
            cells, rat = [], []
            for w in WS:
                v = [r[w][0] * sens.factor(w, r[w][2]) for (nn, _), r in rows.items() if nn == n and w in r and r[w][0]]
                cells.append("-" if not v else mean_sd(v) + f" ({100 * (statistics.mean(v) / PAPER[w][0] - 1):+.0f} %)")
            for (nn, _), r in rows.items():
                if nn == n and 0 in r and 10 in r and r[0][0] and r[10][0]:
                    rat.append(r[10][0] * sens.factor(10, r[10][2]) / (r[0][0] * sens.factor(0, r[0][2])))
            md.append(f"| {n} | " + " | ".join(cells) + (f" | {statistics.mean(rat):.2f} |" if rat else " | - |"))
    out = os.path.join(size_dir, "plots")
    os.makedirs(out, exist_ok=True)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        panels = [("as run", None)] + ([("moved to e0 = 1.0 (measured yield-e0 curve)", sens)] if sens else [])
        fig, axes = plt.subplots(1, len(panels), figsize=(6.4 * len(panels), 4.4), squeeze=False)
        for ax, (title, corr) in zip(axes[0], panels):
            ax.plot(WS, [PAPER[w][0] for w in WS], "ks-", label="paper (~40,000 spheres, e0 = 1.0)")
            for k, n in enumerate(sizes):
                values = {w: [r[w][0] * (corr.factor(w, r[w][2]) if corr else 1.0)
                              for (nn, _), r in rows.items() if nn == n and w in r and r[w][0]] for w in WS}
                if any(values.values()):
                    e0s = sorted({round(next(iter(r.values()))[2], 3) for (nn, _), r in rows.items() if nn == n})
                    errorbar_against_salinity(ax, values, 0.15 * (k - 1),
                                              f"{n:,} spheres, {max(len(v) for v in values.values())} sample(s), "
                                              f"e0 {e0s[0]:.2f}" + (f"-{e0s[-1]:.2f}" if len(e0s) > 1 else ""))
            ax.set_xlabel("salinity w (wt% NaCl)"); ax.set_ylabel("IC structural yield, macro (MPa)")
            ax.set_title(f"geometric L, {title}", fontsize=10)
            ax.set_ylim(0, None); ax.legend(fontsize=8)
        fig.suptitle("IC structural yield against sample size (error bars: sd over samples)", fontsize=11)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "size_effect.png"), dpi=120)
        md += ["", "Plot: size_effect.png"]
    except ImportError:
        pass
    runs1500 = {w: os.path.join(size_dir, f"n1500_s1/ic_w{w}") for w in WS}
    if all(os.path.exists(os.path.join(d, "timeseries.csv")) for d in runs1500.values()):
        md += [""] + definitions_table(runs1500, "1,500 spheres, seed 1 (size runs)")
    with open(os.path.join(out, "size_effect.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


def lsq_slope(xs, ys):
    if len(xs) < 2:
        return None
    mx, my = statistics.mean(xs), statistics.mean(ys)
    den = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / den if den else None


def paths_report(size_dir):
    """CSR structural yield and CTC peak / residual deviator against size, from run_size.sh TESTS runs."""
    runs = {}  # (test, case, N) -> {w: [summaries]}
    for f in sorted(glob.glob(os.path.join(size_dir, "n*_s*/*_w*/summary.json"))):
        m = re.search(r"n(\d+)_s(\d+)/(csr|ctc)([0-9.]+)_w(\d+)/summary.json$", f)
        if not m:
            continue
        n, test, case, w = int(m.group(1)), m.group(3), float(m.group(4)), int(m.group(5))
        runs.setdefault((test, case, n), {}).setdefault(w, []).append(load(f))
    if not runs:
        return
    md = ["## CSR and CTC against sample size (geometric reading)", "",
          "CSR: macro structural yield (MPa), mean +- sd over samples (count), and off the paper:", "",
          "| eta | spheres | " + " | ".join(f"{w} wt%" for w in WS) + " | 10/0 | CPU s per run |",
          "|---|---|" + "---|" * (len(WS) + 2)]
    for (test, case, n), per_w in sorted(runs.items()):
        if test != "csr":
            continue
        cells, cpu = [], []
        for w in WS:
            v = [stress(s, "yield_macro") for s in per_w.get(w, []) if s.get("yield_macro")]
            cpu += [s["cpu_time_s"] for s in per_w.get(w, []) if s.get("cpu_time_s")]
            paper = PAPER_CSR.get((round(case, 2), w))
            cells.append("-" if not v else mean_sd(v) + f" ({len(v)})" +
                         (f" ({100 * (statistics.mean(v) / paper - 1):+.0f} %)" if paper else ""))
        r0 = [stress(s, "yield_macro") for s in per_w.get(0, []) if s.get("yield_macro")]
        r10 = [stress(s, "yield_macro") for s in per_w.get(10, []) if s.get("yield_macro")]
        ratio = f"{statistics.mean(r10) / statistics.mean(r0):.2f}" if r0 and r10 else "-"
        md.append(f"| {case:g} | {n} | " + " | ".join(cells) + f" | {ratio} | "
                  f"{'-' if not cpu else f'{min(cpu):.0f}-{max(cpu):.0f}'} |")
    for eta in sorted({c for t, c, _ in runs if t == "csr"}):
        md.append(f"| {eta:g} | paper | " + " | ".join(f"{PAPER_CSR[(round(eta, 2), w)]:.2f}" for w in WS) +
                  f" | {PAPER_CSR[(round(eta, 2), 10)] / PAPER_CSR[(round(eta, 2), 0)]:.2f} | |")
    md += ["", "CTC: peak deviator q (MPa), mean +- sd over samples (count); slope per +1 wt% by least squares "
           f"over the runs (paper: peak {PAPER_CTC_SLOPE[0]}, residual {PAPER_CTC_SLOPE[1]} MPa/wt%):", "",
           "| sigma3 MPa | spheres | " + " | ".join(f"{w} wt%" for w in WS) +
           " | peak slope | residual slope | CPU s per run |", "|---|---|" + "---|" * (len(WS) + 3)]
    for (test, case, n), per_w in sorted(runs.items()):
        if test != "ctc":
            continue
        cells, xs, yp, yr, cpu = [], [], [], [], []
        for w in WS:
            v = [s["peak_q_Pa"] / 1e6 for s in per_w.get(w, [])]
            cpu += [s["cpu_time_s"] for s in per_w.get(w, []) if s.get("cpu_time_s")]
            for s in per_w.get(w, []):
                xs.append(w); yp.append(s["peak_q_Pa"] / 1e6); yr.append(s["residual_q_Pa"] / 1e6)
            cells.append("-" if not v else mean_sd(v) + f" ({len(v)})")
        sp, sr = lsq_slope(xs, yp), lsq_slope(xs, yr)
        md.append(f"| {case:g} | {n} | " + " | ".join(cells) +
                  f" | {'-' if sp is None else f'{sp:.3f}'} | {'-' if sr is None else f'{sr:.3f}'} | "
                  f"{'-' if not cpu else f'{min(cpu):.0f}-{max(cpu):.0f}'} |")
    out = os.path.join(size_dir, "plots")
    os.makedirs(out, exist_ok=True)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        etas = sorted({c for t, c, _ in runs if t == "csr"})
        s3s = sorted({c for t, c, _ in runs if t == "ctc"})
        cols = max(len(etas), len(s3s), 1)
        fig, axes = plt.subplots(2, cols, figsize=(4.2 * cols, 7.6), squeeze=False)
        for row, (test, cases, key, label) in enumerate(
                [("csr", etas, "yield_macro", "CSR structural yield, macro (MPa)"),
                 ("ctc", s3s, "peak_q_Pa", "CTC peak deviator q (MPa)")]):
            for col in range(cols):
                ax = axes[row][col]
                if col >= len(cases):
                    ax.axis("off")
                    continue
                case = cases[col]
                if test == "csr":
                    ax.plot(WS, [PAPER_CSR[(round(case, 2), w)] for w in WS], "ks-", label="paper (~40,000)")
                sizes = sorted({n for t, c, n in runs if t == test and c == case})
                for k, n in enumerate(sizes):
                    per_w = runs[(test, case, n)]
                    values = {w: [a for a in ((stress(x, key) if key == "yield_macro" else x[key] / 1e6)
                                              for x in per_w.get(w, [])) if a] for w in WS}
                    cnt = max(len(per_w.get(w, [])) for w in WS)
                    errorbar_against_salinity(ax, values, 0.15 * (k - 0.5), f"{n:,} spheres, {cnt} sample(s)")
                ax.set_title(f"eta = {case:g}" if test == "csr" else f"sigma3 = {case:g} MPa", fontsize=10)
                ax.set_xlabel("salinity w (wt% NaCl)"); ax.set_ylabel(label); ax.set_ylim(0, None)
                ax.legend(fontsize=7)
        fig.suptitle("CSR and CTC against sample size, geometric L (error bars: sd over samples)", fontsize=11)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "paths.png"), dpi=110)
        md += ["", "Plot: paths.png"]
    except ImportError:
        pass
    with open(os.path.join(out, "paths.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


def start_coordination(run_dir):
    """Z_m (all contacts) and Z_m of the intact bonds at the first row of the loading stage."""
    try:
        with open(os.path.join(run_dir, "timeseries.csv")) as f:
            for r in csv.DictReader(f):
                if float(r["stage"]) == 2:
                    return float(r["zm"]), float(r["zm_bonded"])
    except OSError:
        pass
    return None, None


def hypotheses_report(hyp_dir):
    variants = {}
    for f in sorted(glob.glob(os.path.join(hyp_dir, "*/ic_w*/summary.json"))):
        m = re.search(r"([^/]+)/ic_w(\d+)/summary.json$", f)
        s = load(f)
        variants.setdefault(m.group(1), {})[int(m.group(2))] = (stress(s, "yield_macro"), stress(s, "yield_micro"),
                                                                s["void_ratio_start"], s["bond_compressive_strength_Pa"],
                                                                s["bond_tensile_strength_Pa"])
    base = variants.get("base", {})
    md = ["## Hypotheses (1,500 spheres, seed 1, geometric; macro / micro yield in MPa, change against base)", "",
          "| variant | e0 | Z_m / Z_m bonds (0 wt%) | " + " | ".join(f"{w} wt%" for w in WS) +
          " | 10/0 macro | 10/0 micro | sigma_c / sigma_t 10/0 |",
          "|---|---|---|" + "---|" * (len(WS) + 3)]
    for name in ["base"] + sorted(v for v in variants if v != "base"):
        r = variants[name]
        e0 = next(iter(r.values()))[2]
        cells = []
        for w in WS:
            if w not in r:
                cells.append("running")
                continue
            if r[w][0] is None:
                cells.append("none / " + ("none" if r[w][1] is None else f"{r[w][1]:.2f}"))
                continue
            d = f" ({100 * (r[w][0] / base[w][0] - 1):+.0f} %)" if name != "base" and w in base and base[w][0] else ""
            u = "none" if r[w][1] is None else f"{r[w][1]:.2f}"
            du = (f" ({100 * (r[w][1] / base[w][1] - 1):+.0f} %)"
                  if name != "base" and r[w][1] and w in base and base[w][1] else "")
            cells.append(f"{r[w][0]:.2f}{d} / {u}{du}")
        rm = f"{r[10][0] / r[0][0]:.2f}" if 10 in r and 0 in r and r[10][0] and r[0][0] else "-"
        ru = f"{r[10][1] / r[0][1]:.2f}" if 10 in r and 0 in r and r[10][1] and r[0][1] else "-"
        rs = f"{r[10][3] / r[0][3]:.2f} / {r[10][4] / r[0][4]:.2f}" if 10 in r and 0 in r else "-"
        z, zb = start_coordination(os.path.join(hyp_dir, name, "ic_w0"))
        zs = "-" if z is None else f"{z:.2f} / {zb:.2f}"
        md.append(f"| {name} | {e0:.3f} | {zs} | " + " | ".join(cells) + f" | {rm} | {ru} | {rs} |")
    md.append("| paper | 1.0 | | " + " | ".join(f"{PAPER[w][0]:.2f}" for w in WS) +
              f" | {PAPER[10][0] / PAPER[0][0]:.2f} | {PAPER[10][1] / PAPER[0][1]:.2f} | |")
    runs = {w: os.path.join(hyp_dir, f"base/ic_w{w}") for w in WS}
    if all(os.path.exists(os.path.join(d, "timeseries.csv")) for d in runs.values()):
        md += [""] + definitions_table(runs, "base")
    out = os.path.join(hyp_dir, "plots")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "hypotheses.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("size_dir", nargs="?", default="build/dem_size")
    ap.add_argument("--hypotheses", metavar="HYP_DIR")
    ap.add_argument("--figures", metavar="DIR", help="also copy the plots here (examples/dem/figures, kept with the REPORT)")
    a = ap.parse_args()
    if os.path.isdir(a.size_dir):
        size_report(a.size_dir, a.hypotheses)
        paths_report(a.size_dir)
        if a.figures:
            import shutil
            os.makedirs(a.figures, exist_ok=True)
            for name in ("size_effect.png", "paths.png"):
                src = os.path.join(a.size_dir, "plots", name)
                if os.path.exists(src):
                    shutil.copyfile(src, os.path.join(a.figures, name))
    if a.hypotheses:
        hypotheses_report(a.hypotheses)


if __name__ == "__main__":
    main()
