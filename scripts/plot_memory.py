"""Plots the runs of granular memory and dilatancy: the drag oscillations above the critical
packing (seed paper Fig. 1D; terradyn_drag --dilatancy on) and, through plot_sandbot.py, SandBot's
speed with medium memory (Fig. 2B; terradyn_sandbot --sweep --memory on).

usage: plot_memory.py RESULTS_FOLDER [--docs DOCS_FOLDER]
Reads RESULTS_FOLDER/drag_dilatancy/{trace_phi_*.csv, mean_drag_vs_phi.csv}; writes
drag_dilatancy.png there (and copies it into DOCS_FOLDER).
"""
import sys

import plotting

plt = plotting.pyplot()


def drag_figure(folder, out, width, depth):
    means = plotting.read_table(folder / "mean_drag_vs_phi.csv")
    traces = sorted(folder.glob("trace_phi_*.csv"))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.6, 4.0), dpi=120,
                                 gridspec_kw={"width_ratios": [1.6, 1]})
    colors = {0: "tab:blue", 1: "tab:red", 2: "tab:green"}
    alpha_d = {float(r["phi"]): float(r["alpha_d_medium_N_per_m3"]) for r in means}
    for k, path in enumerate(traces):
        phi = float(path.stem.split("_")[-1])
        rows = plotting.read_table(path)
        x = [100 * float(r["displacement_m"]) for r in rows]
        f = [-float(r["force_x_N"]) for r in rows]
        c = colors.get(k, None)
        ax.plot(x, f, lw=1.2, color=c, label=f"$\\phi$ = {phi:.2f}")
        law = alpha_d[min(alpha_d, key=lambda p: abs(p - phi))] * width * depth ** 2
        ax.axhline(law, color=c, ls="--", lw=0.8)
    ax.set_xlabel("displacement (cm)")
    ax.set_ylabel("drag force (N)")
    ax.set_title("Plate drag with dilatancy (cf. seed paper Fig. 1D);\n"
                 "dashed: $F_d = \\alpha_d w z^2$", fontsize=9)
    ax.grid(alpha=0.3)
    ax.set_ylim(0, None)
    ax.legend(fontsize=8, loc="lower right")
    phis = [float(r["phi"]) for r in means]
    measured = [float(r["alpha_d_measured_N_per_m3"]) / 1e6 for r in means]
    std = [float(r["drag_std_N"]) / (width * depth ** 2) / 1e6 for r in means]
    medium = [float(r["alpha_d_medium_N_per_m3"]) / 1e6 for r in means]
    bx.errorbar(phis, measured, yerr=std, fmt="o", ms=4, capsize=3,
                label="mean drag / ($w z^2$), bars: std")
    bx.plot(phis, medium, "k-", lw=1, label="medium's $\\alpha_d$")
    bx.set_xlabel("$\\phi$")
    bx.set_ylabel("$\\alpha_d$ (N/cm$^3$)")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main():
    parser = plotting.parser(__doc__)
    parser.add_argument("--width", type=float, default=0.0381, help="plate width, m")
    parser.add_argument("--depth", type=float, default=0.0698, help="plate depth, m")
    args = parser.parse_args()
    folder = args.results / "drag_dilatancy"
    try:
        out = folder / "drag_dilatancy.png"
        drag_figure(folder, out, args.width, args.depth)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_memory: error: cannot read the CSV files in {folder}: {e}")
    plotting.publish([out], args.docs)


if __name__ == "__main__":
    main()
