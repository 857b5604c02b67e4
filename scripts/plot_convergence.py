"""Plots terradyn_convergence's CSV: force error against element size per case and model.

usage: plot_convergence.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def main():
    args = plotting.parser(__doc__).parse_args()
    try:
        rows = plotting.read_table(args.results / "convergence.csv")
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
    plotting.save(fig, out, args.docs)


if __name__ == "__main__":
    main()
