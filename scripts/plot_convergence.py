"""Plots terradyn_convergence's CSV: force error against element size per case and model.

usage: plot_convergence.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import argparse
import csv
import shutil
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--docs", type=Path)
    args = parser.parse_args()
    try:
        with open(args.results / "convergence.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_convergence: error: {e}")
    cases = list(dict.fromkeys(r["case"] for r in rows))
    fig, axes = plt.subplots(1, len(cases), figsize=(4 * len(cases), 3.6), dpi=110, sharey=True)
    for ax, case in zip(axes, cases):
        series = defaultdict(list)
        for r in rows:
            if r["case"] == case:
                series[r["model"]].append((float(r["element_size_m"]) * 1e3,
                                           max(float(r["relative_difference"]), 1e-7)))
        for model, pts in series.items():
            h, e = zip(*sorted(pts))
            ax.loglog(h, e, "o-", ms=3, label=model)
        ax.axvline(5, color="k", ls=":", lw=1)
        ax.axhline(0.01, color="r", ls="--", lw=0.8)
        ax.set_title(case, fontsize=8)
        ax.set_xlabel("element size (mm)")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("|F - F(0.5 mm)| / |F(0.5 mm)|")
    axes[0].legend(fontsize=7)
    fig.suptitle("Net force against element size (dotted: default 5 mm; dashed: 1%)", fontsize=9)
    fig.tight_layout()
    out = args.results / "convergence.png"
    fig.savefig(out)
    print(f"Wrote {out}")
    if args.docs:
        args.docs.mkdir(parents=True, exist_ok=True)
        shutil.copy(out, args.docs / out.name)


if __name__ == "__main__":
    main()
