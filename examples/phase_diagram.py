"""The methane-hydrate stability field on the T-P plane, as the thmc library computes it.

One panel per salinity (0, 3, 6, 10 wt% NaCl): the zones (I: nearer the hydrate-liquid-water
branch, II: nearer the hydrate-ice branch, III: outside the field), contours of the stability
distance L (eqs. 21/22), the paper's equilibrium curve (eqs. 15/18), the Zone I/II boundary, and
the pure-water anchors of docs/physics.md section 10: the Moridis (2003) curve and the experimental
points. Every value comes from thmc (the C++ library); this script only draws.

    .venv/bin/python examples/phase_diagram.py [output.png] [--normalisation geometric|published|exact]

The PNG goes to the path given, by default build/phase_diagram.png under the repository root.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import thmc  # noqa: E402

SALINITIES = (0.0, 3.0, 6.0, 10.0)  # wt% NaCl
# Pure-water experimental points (T [K], P [MPa]), docs/physics.md section 10.
EXPERIMENT = [(190.15, 0.089), (243.15, 0.983), (262.4, 1.840), (278.1, 4.249),
              (283.8, 7.579), (289.4, 14.414), (294.7, 28.866), (302.1, 74.291)]
T_RANGE = (240.0, 305.0)  # K
P_RANGE = (0.5e6, 100e6)  # Pa
MPa = 1e6


def panel(ax, w, normalisation):
    T = np.linspace(*T_RANGE, 400)
    P = np.geomspace(*P_RANGE, 400)
    TT, PP = np.meshgrid(T, P)
    zone = thmc.stability_zone(TT, PP, w)
    L = thmc.stability_distance(TT, PP, w, normalisation)

    colours = ListedColormap(["#cfe8cf", "#cfdff2", "#eeeeee"])  # Zone I, II, III
    ax.pcolormesh(TT, PP / MPa, zone, cmap=colours, vmin=-0.5, vmax=2.5, shading="auto", rasterized=True)
    levels = [0.02, 0.05, 0.1, 0.2, 0.3, 0.5] if normalisation != "geometric" else [0.005, 0.01, 0.02, 0.05]
    for z in (thmc.Zone.I, thmc.Zone.II):  # per zone: L jumps across the I/II boundary (docs/physics.md 6)
        contours = ax.contour(TT, PP / MPa, np.where(zone == z, L, np.nan), levels=levels, colors="#2f5d8a",
                              linewidths=0.8)
        ax.clabel(contours, fmt=lambda v: f"L={v:g}", fontsize=7)

    ax.plot(T, thmc.equilibrium_pressure(T, w) / MPa, color="black", lw=1.8, label="P_eq, paper (eq. 18)")
    T_kink = thmc.kink_temperature(w)
    below = T[T < T_kink]
    ax.plot(below, thmc.zone_boundary_pressure(below, w) / MPa, color="black", lw=1.0, ls="--",
            label="Zone I / II boundary")
    ax.plot([T_kink], [thmc.equilibrium_pressure(T_kink, w) / MPa], "o", color="black", ms=4)

    T_moridis = np.linspace(max(T_RANGE[0], 190.0), min(T_RANGE[1], 305.0), 300)
    ax.plot(T_moridis, thmc.equilibrium_pressure(T_moridis, 0.0, curve="moridis") / MPa, color="#c0392b", lw=1.2,
            label="pure water, Moridis 2003")
    Te, Pe = np.array(EXPERIMENT).T
    ax.plot(Te, Pe, "s", color="#c0392b", ms=4, mfc="white", label="pure water, experiments")

    for z, (Tz, Pz) in {"I": (297.0, 60.0), "II": (246.0, 1.6), "III": (295.0, 1.2)}.items():
        ax.text(Tz, Pz, f"Zone {z}", fontsize=9, ha="center", color="#333333")
    ax.set_yscale("log")
    ax.set_xlim(*T_RANGE)
    ax.set_ylim(P_RANGE[0] / MPa, P_RANGE[1] / MPa)
    ax.set_title(f"w = {w:g} wt% NaCl (T0(w) = {T_kink:.2f} K)", fontsize=10)
    ax.set_xlabel("temperature T [K]")
    ax.set_ylabel("pore pressure P [MPa]")


def main():
    root = pathlib.Path(__file__).resolve().parents[1]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default=str(root / "build" / "phase_diagram.png"))
    parser.add_argument("--normalisation", default="geometric", choices=["published", "exact", "geometric"])
    args = parser.parse_args()

    fig, axes = plt.subplots(2, 2, figsize=(11, 9), sharex=True, sharey=True, constrained_layout=True)
    for ax, w in zip(axes.flat, SALINITIES):
        panel(ax, w, args.normalisation)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, bbox_to_anchor=(0.5, -0.04))
    fig.suptitle(f"Methane-hydrate stability field and stability distance L ({args.normalisation} "
                 "normalisation, eqs. 21/22)")
    output = pathlib.Path(args.output)
    output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(output, dpi=130, bbox_inches="tight")
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
