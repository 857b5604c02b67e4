"""Plots terradyn_drag's CSV files: drag force against displacement for two phi with the mean drag
against phi as an inset (seed paper Fig. 1D), and wedge lift and drag against alpha (Fig. 5A).

usage: plot_drag.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def plot_phi(results):
    mean = plotting.read_table(results / "mean_drag_vs_phi.csv")
    traces = sorted(results.glob("trace_phi_*.csv"))
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    for colour, path in zip(colours, traces):
        rows = plotting.read_table(path)
        phi = path.stem.replace("trace_phi_", "")
        ax.plot([100 * float(r["displacement_m"]) for r in rows],
                [-float(r["force_x_N"]) for r in rows], color=colour, lw=1.5, label=f"φ = {phi}")
    ax.set_xlabel("displacement (cm)")
    ax.set_ylabel("drag force $F_d$ (N)")
    m = mean[0]
    ax.set_title(f"Vertical plate dragged, model {m['model']}, {m['medium']} (cf. seed Fig. 1D)",
                 fontsize=9)
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower left")
    ax.grid(alpha=0.3)
    inset = ax.inset_axes([0.62, 0.12, 0.34, 0.34])
    inset.plot([float(r["phi"]) for r in mean], [float(r["mean_drag_N"]) for r in mean], "ko-",
               ms=3)
    inset.set_xlabel("φ", fontsize=7)
    inset.set_ylabel("⟨F_d⟩ (N)", fontsize=7)
    inset.tick_params(labelsize=6)
    fig.tight_layout()
    out = results / "drag.png"
    fig.savefig(out)
    return out


def plot_alpha(results):
    rows = plotting.read_table(results / "wedge_vs_alpha.csv")
    by_model = defaultdict(list)
    for r in rows:
        by_model[r["model"]].append((float(r["alpha_deg"]), float(r["drag_N"]), float(r["lift_N"])))
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    for model, pts in by_model.items():
        a, d, lift = zip(*sorted(pts))
        line, = ax.plot(a, lift, "o-", ms=3, lw=1.8, label=f"{model}: lift")
        ax.plot(a, d, "s--", ms=3, lw=1, color=line.get_color(), label=f"{model}: drag")
    ax.axhline(0, color="k", lw=0.6)
    ax.axvline(90, color="k", lw=0.6, ls=":")
    ax.set_xlabel("wedge angle α (deg): < 90 leading face overhangs, > 90 slopes back")
    ax.set_ylabel("force (N)")
    ax.set_title("Wedge heads dragged horizontally (cf. seed paper Fig. 5A)", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out = results / "wedge.png"
    fig.savefig(out)
    return out


def main():
    args = plotting.parser(__doc__).parse_args()
    outs = []
    try:
        if (args.results / "mean_drag_vs_phi.csv").exists():
            outs.append(plot_phi(args.results))
        if (args.results / "wedge_vs_alpha.csv").exists():
            outs.append(plot_alpha(args.results))
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"plot_drag: error: {e}")
    if not outs:
        sys.exit("plot_drag: error: no mean_drag_vs_phi.csv or wedge_vs_alpha.csv in "
                 f"{args.results}")
    plotting.publish(outs, args.docs)


if __name__ == "__main__":
    main()
