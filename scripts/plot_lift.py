"""Plots terradyn_lift's CSV files: lift and drag bars (seed paper Fig. 4A) and the plate stress
against tangent angle (Fig. 4B).

usage: plot_lift.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def main():
    args = plotting.parser(__doc__).parse_args()
    try:
        lift = plotting.read_table(args.results / "lift.csv")
        stress = plotting.read_table(args.results / "plate_stress.csv")
    except OSError as e:
        sys.exit(f"plot_lift: error: {e}")

    models = list(dict.fromkeys(r["model"] for r in lift))
    shapes = list(dict.fromkeys(r["shape"] for r in lift))
    fig, axes = plt.subplots(1, len(shapes), figsize=(8, 3.6), dpi=120, sharey=True)
    for ax, shape in zip(axes, shapes):
        rows = {r["model"]: r for r in lift if r["shape"] == shape}
        x = range(len(models))
        ax.bar([i - 0.2 for i in x], [float(rows[m]["drag_N"]) for m in models], 0.4,
               label="drag", color="0.6")
        ax.bar([i + 0.2 for i in x], [float(rows[m]["lift_N"]) for m in models], 0.4,
               label="lift", color=["tab:blue" if float(rows[m]["lift_N"]) > 0 else "tab:red"
                                    for m in models])
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xticks(list(x), models)
        ax.set_title(shape)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("force (N)")
    axes[0].legend()
    fig.suptitle("Drag-induced lift (cf. seed paper Fig. 4A: cylinder up, half-cylinder down)")
    fig.tight_layout()
    out_a = args.results / "lift.png"
    fig.savefig(out_a)

    by_model = defaultdict(list)
    for r in stress:
        by_model[r["model"]].append((float(r["angle_deg"]),
                                     float(r["normal_stress_per_depth_N_per_m3"]) / 1e6,
                                     float(r["shear_stress_per_depth_N_per_m3"]) / 1e6))
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    for model, pts in by_model.items():
        a, s, t = zip(*pts)
        line, = ax.plot(a, s, lw=2, label=f"{model}: normal")
        ax.plot(a, t, lw=1.2, ls="--", color=line.get_color(), label=f"{model}: shear")
    ax.axvline(90, color="k", lw=0.6, ls=":")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("tangent angle a (deg): 0 normal up, 90 facing the motion, 180 down")
    ax.set_ylabel("stress per depth (N/cm$^3$)")
    ax.set_title("Plate dragged horizontally (cf. seed paper Fig. 4B)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out_b = args.results / "plate_stress.png"
    fig.savefig(out_b)
    plotting.publish([out_a, out_b], args.docs)


if __name__ == "__main__":
    main()
