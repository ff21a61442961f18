#!/usr/bin/env python3
"""The paper's reported DEM results, read from docs/physics.md section 9, where they are written once.

  PAPER_IC[w] = (macro, micro)            IC structural yield stress, MPa, w in wt% NaCl
  PAPER_CSR[(eta, w)] = (macro, micro)    CSR structural yield stress, MPa
  PAPER_CTC_SLOPE = (peak, residual)      CTC change of the deviator per +1 wt%, MPa

Run as a script it prints what it read (and fails on a table it cannot read): the check that the
scripts of this directory (plot.py, size_report.py, calibrate.py) see the documented values.
"""
import re
from pathlib import Path

DOCS = Path(__file__).resolve().parents[2] / "docs" / "physics.md"


def _section(text, number):
    start = re.search(rf"^## {number}\. ", text, re.M)
    end = re.search(rf"^## {number + 1}\. ", text, re.M)
    if not start or not end:
        raise ValueError(f"{DOCS}: section {number} not found")
    return text[start.start():end.start()]


def _rows(section, header_start):
    """The rows (lists of cells) of the table whose header row starts with header_start."""
    lines = section.splitlines()
    for k, line in enumerate(lines):
        if line.startswith(header_start):
            rows = [[c.strip() for c in line.strip("|").split("|")]]
            for row in lines[k + 2:]:
                if not row.startswith("|"):
                    break
                rows.append([c.strip() for c in row.strip("|").split("|")])
            return rows
    raise ValueError(f"{DOCS}: no table starting '{header_start}' in section 9")


def read(path=DOCS):
    s9 = _section(path.read_text(), 9)
    ic = _rows(s9, "| w (wt%) | 0 |")
    ws = [int(w) for w in ic[0][1:]]
    macro = next(r for r in ic if r[0].startswith("macro"))
    micro = next(r for r in ic if r[0].startswith("micro"))
    paper_ic = {w: (float(a), float(b)) for w, a, b in zip(ws, macro[1:], micro[1:])}

    csr = _rows(s9, "| w (wt%) | eta =")
    etas = [float(h.split("=")[1]) for h in csr[0][1:]]
    paper_csr = {}
    for row in csr[1:]:
        for eta, cell in zip(etas, row[1:]):
            m = re.fullmatch(r"([0-9.]+) \(([0-9.]+)\)", cell)
            if not m:
                raise ValueError(f"{DOCS}: CSR cell '{cell}' is not 'macro (micro)'")
            paper_csr[(eta, int(row[0]))] = (float(m.group(1)), float(m.group(2)))

    m = re.search(r"peak deviator falls by about ([0-9.]+) MPa and the residual by about ([0-9.]+) MPa\s+per \+1 wt%",
                  s9)
    if not m:
        raise ValueError(f"{DOCS}: the CTC salinity slopes of section 9 not found")
    return paper_ic, paper_csr, (-float(m.group(1)), -float(m.group(2)))


PAPER_IC, PAPER_CSR, PAPER_CTC_SLOPE = read()

if __name__ == "__main__":
    if sorted(PAPER_IC) != [0, 3, 6, 10] or len(PAPER_CSR) != 12:
        raise SystemExit(f"paper_targets: unexpected tables: IC {PAPER_IC}, CSR {PAPER_CSR}")
    print("IC (macro, micro) MPa:", PAPER_IC)
    print("CSR (eta, w): (macro, micro) MPa:", PAPER_CSR)
    print("CTC peak, residual MPa per wt%:", PAPER_CTC_SLOPE)
    print("paper targets read from", DOCS)
