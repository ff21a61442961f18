#!/usr/bin/python3
"""Tables and plots of reference-DEM runs beside the paper (docs/physics.md section 9).

    plot.py RUNS_DIR [--table-only] [--markdown] [--summary]

RUNS_DIR holds one folder per run (each with summary.json and timeseries.csv, as thmc_dem writes
them). Prints the structural-yield tables (IC, CSR) and the CTC strengths, grouped by L
normalisation, and writes PNG figures mirroring the paper's Figs. 17-24 to RUNS_DIR/plots.
Needs only the standard library for the tables; numpy and matplotlib (Debian's python3) for plots.
"""
import csv
import json
import sys
from pathlib import Path

# The paper's results (structural yield, MPa, macro and micro; CTC slopes): docs/physics.md section 9.
from paper_targets import PAPER_CSR, PAPER_CTC_SLOPE, PAPER_IC  # noqa: E402
STAGE_LOAD = 2  # Stage::load


def load_runs(root):
    runs = []
    for summary in sorted(Path(root).glob("*/summary.json")):
        s = json.loads(summary.read_text())
        s["dir"] = summary.parent
        runs.append(s)
    return runs


def series(run, stage=STAGE_LOAD):
    with open(run["dir"] / "timeseries.csv") as f:
        rows = [r for r in csv.DictReader(f) if float(r["stage"]) == stage]
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def mpa(x):
    return None if x is None else x / 1e6


def yield_mpa(run, key):
    y = run.get(key)
    return None if y is None else y["stress_Pa"] / 1e6


def fmt(x, digits=2):
    return "-" if x is None else f"{x:.{digits}f}"


def off(x, ref):
    return "-" if x is None else f"{100 * (x - ref) / ref:+.0f}%"


def print_table(title, header, rows, markdown):
    print()
    if markdown:
        print(f"**{title}**\n")
        print("| " + " | ".join(header) + " |")
        print("|" + "|".join("---" for _ in header) + "|")
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        print(title)
        widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(header)] if rows else []
        print("  ".join(h.rjust(w) for h, w in zip(header, widths)))
        for r in rows:
            print("  ".join(c.rjust(w) for c, w in zip(r, widths)))




def summary(runs, markdown=False):
    """One screen: every target of the paper beside this model's value for each reading of L."""
    norms = [n for n in ("geometric", "published", "exact") if any(r.get("normalisation") == n for r in runs)]
    pick = lambda test, norm, **kv: [r for r in runs if r["test"] == test and r.get("hydrate")  # noqa: E731
                                     and r["normalisation"] == norm
                                     and all(abs(r.get(k, -1) - v) < 1e-9 for k, v in kv.items())]
    rows = []

    def row(test, w, paper, values, unit="MPa"):
        cells = [test, w, f"{paper:g} {unit}"]
        for v in values:
            cells += [fmt(v, 3 if unit != "MPa" else 2), off(v, paper) if v is not None else "-"]
        rows.append(cells)

    def structural(r):  # the e-p' knee where the breakage curve has one too; else no structural yield
        return yield_mpa(r, "yield_macro") if r.get("yield_micro") else None

    ran = {r["test"] for r in runs if r.get("hydrate")}  # the tests of these runs: rows for those only
    for w in (0, 3, 6, 10) if "ic" in ran else ():
        row("IC macro yield", f"{w}", PAPER_IC[w][0],
            [next((structural(r) for r in pick("ic", n, salinity_wt_percent=w)), None) for n in norms])
    for eta in (0.3, 0.6, 0.9) if "csr" in ran else ():
        for w in (0, 3, 6, 10):
            row(f"CSR {eta:g} macro yield", f"{w}", PAPER_CSR[(eta, w)][0],
                [next((structural(r) for r in pick("csr", n, salinity_wt_percent=w, stress_ratio=eta)),
                      None) for n in norms])
    for s3 in (1e6, 3e6, 5e6) if "ctc" in ran else ():
        for k, key in enumerate(("peak_q_Pa", "residual_q_Pa")):
            values = []
            for n in norms:
                group = pick("ctc", n, confining_stress_Pa=s3)
                values.append(slope(group, key) if len(group) >= 2 else None)
            row(f"CTC {s3 / 1e6:g} MPa {'peak' if k == 0 else 'residual'} q", "slope", PAPER_CTC_SLOPE[k], values,
                "MPa/wt%")
    header = ["test", "w wt%", "paper"]
    for n in norms:
        header += [f"{n}", "off"]
    print_table("Summary: this model beside the paper (macro yield; CTC: change per +1 wt%, least squares)",
                header, rows, markdown)
    print("\n- : no structural yield in the range (no knee of the breakage curve below 40 MPa), or no run.")


def tables(runs, markdown=False):
    by_norm = sorted({r["normalisation"] for r in runs if r.get("hydrate")})
    for norm in by_norm:
        ic = sorted((r for r in runs if r["test"] == "ic" and r["hydrate"] and r["normalisation"] == norm),
                    key=lambda r: r["salinity_wt_percent"])
        if ic:
            rows = []
            for r in ic:
                w = r["salinity_wt_percent"]
                pm, pu = PAPER_IC.get(int(w), (None, None))
                ma, mi = yield_mpa(r, "yield_macro"), yield_mpa(r, "yield_micro")
                rows.append([f"{w:g}", fmt(ma), fmt(pm), off(ma, pm) if pm else "-", fmt(mi), fmt(pu),
                             off(mi, pu) if pu else "-", f"{r['breakage_end']:.2f}",
                             f"{r['breakage_compressed_end']:.2f}", f"{r['breakage_compression_end']:.2f}",
                             f"{r['void_ratio_start']:.3f}", f"{r['particles']}", f"{r['wall_time_s']:.0f}"])
            print_table(f"IC structural yield, L normalisation '{norm}' (MPa; paper: docs/physics.md 9)",
                        ["w wt%", "macro", "paper", "off", "micro", "paper", "off", "B(40MPa)",
                         "B compressed", "B compr. side", "e0", "N", "wall s"], rows, markdown)
        csr = sorted((r for r in runs if r["test"] == "csr" and r["hydrate"] and r["normalisation"] == norm),
                     key=lambda r: (r["stress_ratio"], r["salinity_wt_percent"]))
        if csr:
            rows = []
            for r in csr:
                eta, w = r["stress_ratio"], r["salinity_wt_percent"]
                pm, pu = PAPER_CSR.get((round(eta, 2), int(w)), (None, None))
                ma, mi = yield_mpa(r, "yield_macro"), yield_mpa(r, "yield_micro")
                rows.append([f"{eta:g}", f"{w:g}", fmt(ma), fmt(pm), off(ma, pm) if pm else "-", fmt(mi), fmt(pu),
                             off(mi, pu) if pu else "-", f"{r['breakage_end']:.2f}",
                             fmt(mpa(r["mean_stress_end_Pa"])), f"{r['axial_strain_end']:.2f}"])
            print_table(f"CSR structural yield, L normalisation '{norm}' (MPa)",
                        ["eta", "w wt%", "macro", "paper", "off", "micro", "paper", "off", "B end", "p' end",
                         "eps_a end"], rows, markdown)
        ctc = sorted((r for r in runs if r["test"] == "ctc" and r["hydrate"] and r["normalisation"] == norm),
                     key=lambda r: (r["confining_stress_Pa"], r["salinity_wt_percent"]))
        if ctc:
            rows = [[fmt(mpa(r["confining_stress_Pa"]), 0), f"{r['salinity_wt_percent']:g}", fmt(mpa(r["peak_q_Pa"])),
                     f"{r['peak_axial_strain']:.3f}", fmt(mpa(r["residual_q_Pa"])), fmt(mpa(r["e50_Pa"]), 0),
                     f"{r['breakage_end']:.2f}", f"{r['breakage_compressed_end']:.2f}"] for r in ctc]
            print_table(f"CTC strength, L normalisation '{norm}' (MPa; paper: peak -0.3, residual -0.06 MPa per wt%)",
                        ["sigma3", "w wt%", "peak q", "at eps_a", "residual q", "E50", "B end", "B compressed"],
                        rows, markdown)
            slopes = []
            for s3 in sorted({r["confining_stress_Pa"] for r in ctc}):
                group = [r for r in ctc if r["confining_stress_Pa"] == s3]
                if len(group) >= 2:
                    slopes.append([fmt(mpa(s3), 0), fmt(slope(group, "peak_q_Pa"), 3),
                                   fmt(slope(group, "residual_q_Pa"), 3)])
            if slopes:
                print_table(f"CTC: change per +1 wt% (least squares), '{norm}' (MPa/wt%; paper -0.3 / -0.06)",
                            ["sigma3", "peak", "residual"], slopes, markdown)
    sand = [r for r in runs if not r.get("hydrate")]
    if sand:
        def case(r):
            if r["test"] == "csr":
                return f"eta {r['stress_ratio']:g}"
            return f"sigma3 {r['confining_stress_Pa'] / 1e6:g} MPa" if r["test"] == "ctc" else ""
        # summary.json has only the keys of its test: a CSR its stress ratio, a CTC its confining
        # stress, the shear tests their strengths.
        rows = [[r["test"], case(r), fmt(mpa(r.get("peak_q_Pa"))), fmt(mpa(r.get("residual_q_Pa"))),
                 f"{r['void_ratio_start']:.3f}", f"{r['void_ratio_end']:.3f}"]
                for r in sorted(sand, key=lambda r: (r["test"], r.get("stress_ratio", 0),
                                                     r.get("confining_stress_Pa", 0)))]
        print_table("pure sand (no bonds)", ["test", "case", "peak q", "residual q", "e start", "e end"], rows,
                    markdown)


def slope(group, key):
    xs = [r["salinity_wt_percent"] for r in group]
    ys = [r[key] / 1e6 for r in group]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else None


# ------------------------------------------------------------------------------------------ plots

def plots(runs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    colours = {0: "tab:blue", 3: "tab:green", 6: "tab:orange", 10: "tab:red"}

    def colour(r):
        return colours.get(int(r["salinity_wt_percent"]), "k") if r["hydrate"] else "k"

    def label(r):
        return f"w = {r['salinity_wt_percent']:g} wt%" if r["hydrate"] else "pure sand"

    written = []
    for norm in sorted({r["normalisation"] for r in runs}):
        group = [r for r in runs if r["normalisation"] == norm or not r["hydrate"]]
        ic = sorted((r for r in group if r["test"] == "ic"), key=lambda r: (r["hydrate"], r["salinity_wt_percent"]))
        if ic:
            # Fig. 17: compression curves and breakage ratios.
            fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
            for r in ic:
                s = series(r)
                p = [x / 1e6 for x in s["p"]]
                ax[0].plot(p, s["e"], color=colour(r), label=label(r))
                y = yield_mpa(r, "yield_macro")
                if y:
                    ax[0].axvline(y, color=colour(r), ls=":", lw=0.8)
                if r["hydrate"]:
                    ax[1].plot(p, s["breakage"], color=colour(r), label=label(r) + " total")
                    ax[1].plot(p, s["breakage_compressed"], color=colour(r), ls="--", lw=0.9)
                    ax[1].plot(p, s["breakage_compression"], color=colour(r), ls=":", lw=0.9)
            for a in ax:
                a.set_xlabel("p' (MPa)")
                a.set_xlim(0, 40)
            ax[0].set_ylabel("void ratio e")
            ax[1].set_ylabel("bond breakage ratio")
            ax[0].legend(fontsize=8)
            ax[1].legend(fontsize=8)
            fig.suptitle(f"IC, L: {norm}. Left: dotted = macro yield. Right: solid total, dashed broken "
                         "while compressed, dotted on the envelope's compression side", fontsize=10)
            written.append(save(fig, out / f"fig17_ic_{norm}.png"))
            # Fig. 18: coordination numbers and stress components.
            fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
            for r in ic:
                s = series(r)
                p = [x / 1e6 for x in s["p"]]
                ax[0].plot(p, s["zm"], color=colour(r), label=label(r))
                if r["hydrate"]:
                    ax[0].plot(p, s["zm_bonded"], color=colour(r), ls="--")
                    ax[1].plot(p, [x / 1e6 for x in s["p_bond"]], color=colour(r), ls="--")
                ax[1].plot(p, [x / 1e6 for x in s["p_grain"]], color=colour(r), label=label(r))
            ax[0].set_ylabel("Z_m (solid), Z_m bonded (dashed)")
            ax[1].set_ylabel("mean stress of grain (solid) / bond (dashed) part, MPa")
            for a in ax:
                a.set_xlabel("p' (MPa)")
                a.legend(fontsize=8)
            fig.suptitle(f"IC: mechanical coordination and stress components, eq. 25 (L: {norm})")
            written.append(save(fig, out / f"fig18_ic_{norm}.png"))
            # Yield against salinity beside the paper.
            bonded = [r for r in ic if r["hydrate"]]
            if bonded:
                fig, ax = plt.subplots(figsize=(5.5, 4))
                ws = [r["salinity_wt_percent"] for r in bonded]
                ax.plot(ws, [yield_mpa(r, "yield_macro") or float("nan") for r in bonded], "o-", label="DEM macro")
                ax.plot(ws, [yield_mpa(r, "yield_micro") or float("nan") for r in bonded], "s--", label="DEM micro")
                ax.plot(list(PAPER_IC), [v[0] for v in PAPER_IC.values()], "k^-", label="paper macro")
                ax.plot(list(PAPER_IC), [v[1] for v in PAPER_IC.values()], "kv--", label="paper micro")
                ax.set_xlabel("salinity w (wt% NaCl)")
                ax.set_ylabel("IC structural yield p' (MPa)")
                ax.legend(fontsize=8)
                ax.set_title(f"L: {norm}")
                written.append(save(fig, out / f"yield_ic_{norm}.png"))
        ctc = sorted((r for r in group if r["test"] == "ctc"),
                     key=lambda r: (r["confining_stress_Pa"], r["hydrate"], r["salinity_wt_percent"]))
        for s3 in sorted({r["confining_stress_Pa"] for r in ctc}):
            sub = [r for r in ctc if r["confining_stress_Pa"] == s3]
            # Figs. 19-22: stress-strain, void ratio, breakage, coordination, stress components.
            fig, ax = plt.subplots(2, 3, figsize=(14, 7.5))
            for r in sub:
                s = series(r)
                eps = [100 * x for x in s["eps_a"]]
                ax[0, 0].plot(eps, [x / 1e6 for x in s["q"]], color=colour(r), label=label(r))
                ax[0, 1].plot(eps, s["e"], color=colour(r))
                ax[1, 0].plot(eps, s["zm"], color=colour(r))
                if r["hydrate"]:
                    ax[0, 2].plot(eps, s["breakage"], color=colour(r))
                    ax[0, 2].plot(eps, s["breakage_compressed"], color=colour(r), ls="--", lw=0.9)
                    ax[1, 0].plot(eps, s["zm_bonded"], color=colour(r), ls="--")
                    ax[1, 1].plot(eps, [x / 1e6 for x in s["q_bond"]], color=colour(r), ls="--")
                ax[1, 1].plot(eps, [x / 1e6 for x in s["q_grain"]], color=colour(r))
            titles = ["q (MPa)", "void ratio e", "breakage (- - compressed)", "Z_m (- - bonded)",
                      "q of grain (solid) / bond (dashed) part, MPa"]
            for a, t in zip(ax.flat, titles):
                a.set_xlabel("axial strain (%)")
                a.set_ylabel(t)
            ax[0, 0].legend(fontsize=8)
            bonded = sorted((r for r in sub if r["hydrate"]), key=lambda r: r["salinity_wt_percent"])
            if bonded:
                ws = [r["salinity_wt_percent"] for r in bonded]
                ax[1, 2].plot(ws, [r["peak_q_Pa"] / 1e6 for r in bonded], "o-", label="peak")
                ax[1, 2].plot(ws, [r["residual_q_Pa"] / 1e6 for r in bonded], "s--", label="residual")
                ax[1, 2].set_xlabel("salinity w (wt%)")
                ax[1, 2].set_ylabel("q (MPa)")
                ax[1, 2].legend(fontsize=8)
            fig.suptitle(f"CTC at sigma3 = {s3 / 1e6:g} MPa (L: {norm})")
            fig.tight_layout()
            written.append(save(fig, out / f"fig19-22_ctc{s3 / 1e6:g}_{norm}.png"))
        csr = sorted((r for r in group if r["test"] == "csr"),
                     key=lambda r: (r["stress_ratio"], r["hydrate"], r["salinity_wt_percent"]))
        if csr:
            # Figs. 23-24: compression curves and breakage per stress ratio; yields against salinity.
            etas = sorted({r["stress_ratio"] for r in csr})
            fig, ax = plt.subplots(2, len(etas) + 1, figsize=(4.5 * (len(etas) + 1), 7.5), squeeze=False)
            for k, eta in enumerate(etas):
                for r in (r for r in csr if r["stress_ratio"] == eta):
                    s = series(r)
                    p = [x / 1e6 for x in s["p"]]
                    ax[0, k].plot(p, s["e"], color=colour(r), label=label(r))
                    if r["hydrate"]:
                        ax[1, k].plot(p, s["breakage"], color=colour(r))
                ax[0, k].set_title(f"eta = {eta:g}")
                for a in ax[:, k]:
                    a.set_xlabel("p' (MPa)")
                ax[0, k].set_ylabel("void ratio e")
                ax[1, k].set_ylabel("breakage ratio")
            ax[0, 0].legend(fontsize=8)
            for eta in etas:
                bonded = sorted((r for r in csr if r["hydrate"] and r["stress_ratio"] == eta),
                                key=lambda r: r["salinity_wt_percent"])
                ws = [r["salinity_wt_percent"] for r in bonded]
                ax[0, -1].plot(ws, [yield_mpa(r, "yield_macro") or float("nan") for r in bonded], "o-",
                               label=f"DEM eta {eta:g}")
                paper = sorted((w, v[0]) for (e, w), v in PAPER_CSR.items() if abs(e - eta) < 1e-9)
                ax[0, -1].plot([w for w, _ in paper], [v for _, v in paper], "k^--", lw=0.8)
                ax[1, -1].plot(ws, [r["breakage_end"] for r in bonded], "o-", label=f"eta {eta:g}")
            ax[0, -1].set_ylabel("macro yield p' (MPa); paper black")
            ax[1, -1].set_ylabel("breakage ratio at the end")
            for a in ax[:, -1]:
                a.set_xlabel("salinity w (wt%)")
                a.legend(fontsize=7)
            fig.suptitle(f"CSR (L: {norm})")
            fig.tight_layout()
            written.append(save(fig, out / f"fig23-24_csr_{norm}.png"))
    return written


def save(fig, path):
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return path


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    root = Path(argv[1])
    runs = load_runs(root)
    if not runs:
        print(f"plot.py: no runs (*/summary.json) under {root}", file=sys.stderr)
        return 1
    if "--summary" in argv:
        summary(runs, markdown="--markdown" in argv)
        return 0
    summary(runs, markdown="--markdown" in argv)
    tables(runs, markdown="--markdown" in argv)
    if "--table-only" not in argv:
        try:
            written = plots(runs, root / "plots")
        except ImportError as e:
            print(f"plot.py: no plots ({e}); use Debian's /usr/bin/python3 with python3-matplotlib", file=sys.stderr)
            return 0
        print("\nplots:", *(str(p) for p in written), sep="\n  ")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
