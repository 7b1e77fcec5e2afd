#!/usr/bin/env python3
"""Plot the stage table of fix plantcell/drying (its CSV) against the normalised moisture, like
Figure 5 of the unit-cell paper: A/A0, D/D0, P/P0, R/R0 with the paper's Table 2 (seven cells and
unit cell) beside them, and the gauge turgor.

  plot_stages.py STAGES.csv [MORE.csv ...] --out PNG

Columns are read by name (plantcell_columns.h: STAGE_COLUMNS). Needs matplotlib (Debian's
python3-matplotlib; tools/install-deps.sh installs it).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_drying import METRICS, SEED_SEVEN, SEED_UNIT  # noqa: E402  (the paper's Table 2)


def stages(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", nargs="+")
    p.add_argument("--out", required=True)
    args = p.parse_args()
    tables = [(os.path.basename(c).replace(".csv", ""), stages(c)) for c in args.csv]
    fig, axes = plt.subplots(1, 5, figsize=(17, 3.6))
    xs = sorted(SEED_SEVEN, reverse=True)
    for i, (ax, m) in enumerate(zip(axes, METRICS)):
        ax.plot(xs, [SEED_SEVEN[x][i] for x in xs], "k-o", ms=4, label="paper, seven cells")
        ax.plot(xs, [SEED_UNIT[x][i] for x in xs], "k--s", ms=4, mfc="none", label="paper, unit cell")
    for name, rows in tables:
        x = [float(r["x"]) for r in rows]
        for ax, m in zip(axes, METRICS + ["turgor"]):
            ax.plot(x, [float(r[m]) for r in rows], "-^", ms=4, label=name)
    for ax, m in zip(axes, METRICS + ["gauge turgor (kPa)"]):
        ax.set_xlabel("X/X0")
        ax.set_ylabel(m)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(args.out)


if __name__ == "__main__":
    main()
