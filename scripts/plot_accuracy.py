"""Plots terradyn_accuracy's CSVs: error against cost (wall time per simulated second) per family,
one marker per knob, the Pareto front drawn, the plugin defaults circled.

usage: plot_accuracy.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import sys

import plotting

plt = plotting.pyplot()
from matplotlib.ticker import NullFormatter  # noqa: E402 (after the Agg back end is chosen)

FAMILIES = ["penetration", "drag", "lift", "sandbot", "swimmer"]
MARKERS = {"default": "*", "element_size": "o", "timestep": "s", "regularization_speed": "^",
           "static_support": "D"}
COLOURS = {"Euler": "tab:blue", "implicitfast": "tab:orange", "RK4": "tab:green"}


def main():
    args = plotting.parser(__doc__).parse_args()
    present = [f for f in FAMILIES if (args.results / f"{f}.csv").exists()]
    if not present:
        sys.exit(f"plot_accuracy: error: no family CSV in {args.results}")
    fig, axes = plt.subplots(1, len(present), figsize=(4.2 * len(present), 3.8), dpi=110)
    if len(present) == 1:
        axes = [axes]
    for ax, family in zip(axes, present):
        rows = [r for r in plotting.read_table(args.results / f"{family}.csv")
                if r["finite"] == "1"]
        floor = 1e-7
        points = []
        for r in rows:
            cost, error = float(r["wall_s_per_sim_s"]), max(float(r["relative_error"]), floor)
            if r["knob"] != "static_support":  # kept off the front, as in docs/accuracy.md
                points.append((cost, error))
            ax.loglog(cost, error, MARKERS[r["knob"]], color=COLOURS.get(r["integrator"], "k"),
                      ms=9 if r["knob"] == "default" else 5, alpha=0.85,
                      mec="k" if r["knob"] == "default" else "none")
        front = plotting.pareto(points)
        ax.loglog(*zip(*front), "k--", lw=0.8)
        ax.set_title(family, fontsize=9)
        ax.set_xlabel("wall s per simulated s")
        ax.xaxis.set_minor_formatter(NullFormatter())  # log axes within a decade: no clutter
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("relative error")
    handles = [plt.Line2D([], [], ls="", marker=m, color="gray", label=k)
               for k, m in MARKERS.items()]
    handles += [plt.Line2D([], [], ls="", marker="s", color=c, label=i)
                for i, c in COLOURS.items()]
    axes[-1].legend(handles=handles, fontsize=7, loc="best")
    fig.suptitle("Error against cost (dashed: Pareto front, static support on; star: plugin "
                 "defaults)", fontsize=9)
    fig.tight_layout()
    out = args.results / "accuracy.png"
    plotting.save(fig, out, args.docs)


if __name__ == "__main__":
    main()
