#!/usr/bin/env python3
"""Scaling of pair thmc on paper: memory per rank and ghost-layer traffic per step.

From figures measured by bench2025.sh on the benchmark deck (inputs/in.bench.lmp) and the deck's
geometry, for N force-carrying contacts on R ranks, each rank owning a cube of the sample:

  grains            N / (contacts per grain)
  owned per rank    grains / R, in a cube of side s = (owned / n)^(1/3), n = grains per m^3
  ghosts per rank   n ((s + 2 c)^3 - s^3), c = LAMMPS's ghost cutoff (pair cutoff + skin, from the log)
  memory per rank   (N / R) x bytes per contact (measured: pair thmc's states, fix neigh/history's
                    copies, the neighbour list) + (owned + ghosts) x bytes per atom
  traffic per step  ghosts x (forward: x, v, omega, 9 doubles; reverse, newton on: f, torque,
                    6 doubles); exchange and borders at reneighbouring steps left out
  compute per step  (N / R) x ns per contact and step (measured, 1 rank)

Usage: examples/lammps/scaling.py [--bytes B] [--ns T] [--cutoff C] [--markdown]
"""
import argparse
import math

# The benchmark deck: FCC lattice, neighbours 0.985 mm apart, 4 grains per cubic cell of side
# 0.985 mm x sqrt(2); 141778 force-carrying contacts on 27436 grains (bench2025.sh 19 cells).
SPACING = 0.985e-3
CELL = SPACING * math.sqrt(2.0)
GRAINS_PER_M3 = 4.0 / CELL**3
CONTACTS_PER_GRAIN = 141778 / 27436
# Per atom, atom_style sphere: x, v, f, omega, torque (15 doubles), radius, rmass (2), tag, type,
# mask, image (4 ints), the map (1 int), fix neigh/history's partner count and two pointers.
BYTES_PER_ATOM = 15 * 8 + 2 * 8 + 4 * 4 + 4 + 4 + 2 * 8
FORWARD_BYTES = 9 * 8
REVERSE_BYTES = 6 * 8


def table(bytes_per_contact, ns_per_contact, cutoff):
    rows = []
    for contacts in (1e6, 1e7, 1e8):
        grains = contacts / CONTACTS_PER_GRAIN
        for ranks in (1, 2, 4, 8, 16, 32, 64):
            owned = grains / ranks
            side = (owned / GRAINS_PER_M3) ** (1.0 / 3.0)
            ghosts = GRAINS_PER_M3 * ((side + 2.0 * cutoff) ** 3 - side**3)
            memory = contacts / ranks * bytes_per_contact + (owned + ghosts) * BYTES_PER_ATOM
            traffic = ghosts * (FORWARD_BYTES + REVERSE_BYTES)
            compute_ms = contacts / ranks * ns_per_contact * 1e-6
            rows.append([f"{contacts:.0e}", f"{ranks}", f"{owned:,.0f}", f"{ghosts / owned:.2f}",
                         f"{memory / 2**20:,.0f}", f"{traffic / 2**20:.2f}", f"{compute_ms:.1f}"])
    return ["contacts", "ranks", "grains per rank", "ghosts / owned", "MiB per rank",
            "MiB sent per step and rank", "ms of pair compute per step and rank"], rows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bytes", type=float, default=753.0, help="bytes per force-carrying contact (bench2025.sh)")
    p.add_argument("--ns", type=float, default=87.1, help="ns per contact and step on 1 rank (bench2025.sh)")
    p.add_argument("--cutoff", type=float, default=1.3e-3,
                   help="ghost cutoff in m (LAMMPS log: 'ghost atom cutoff'); pair cutoff + skin")
    p.add_argument("--markdown", action="store_true")
    a = p.parse_args()
    for name, value in (("--bytes", a.bytes), ("--ns", a.ns), ("--cutoff", a.cutoff)):
        if not value > 0:
            p.error(f"{name} must be positive, got {value}")
    header, rows = table(a.bytes, a.ns, a.cutoff)
    if a.markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(header)]
        print("  ".join(h.rjust(w) for h, w in zip(header, widths)))
        for r in rows:
            print("  ".join(c.rjust(w) for c, w in zip(r, widths)))


if __name__ == "__main__":
    main()
