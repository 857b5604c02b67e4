"""Plots the penetration experiment (seed paper Fig. 1C) from terradyn_penetration's CSV files.

usage: plot_penetration.py RESULTS_FOLDER [--docs DOCS_FOLDER]
Writes RESULTS_FOLDER/penetration.png (and a copy into DOCS_FOLDER when given).
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def main():
    args = plotting.parser(__doc__).parse_args()
    try:
        curves = plotting.read_rows(args.results / "force_vs_depth.csv")
        alphas = plotting.read_rows(args.results / "alpha_vs_phi.csv")
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_penetration: error: cannot read the CSV files in {args.results}: {e}")

    by_phi = defaultdict(list)
    for row in curves:
        by_phi[row["phi"]].append((row["depth_m"] * 100, row["force_N"]))
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=120)
    colors = plt.cm.coolwarm([i / max(1, len(by_phi) - 1) for i in range(len(by_phi))])
    for color, (phi, pts) in zip(colors, sorted(by_phi.items())):
        z, f = zip(*pts)
        ax.plot(z, f, color=color, lw=2, label=f"$\\phi$ = {phi:.2f}")
    ax.set_xlabel("depth z (cm)")
    ax.set_ylabel("penetration force $F_p$ (N)")
    ax.set_title("Plate penetration into poppy seeds (cf. seed paper Fig. 1C)")
    ax.legend(loc="lower right")
    ax.grid(alpha=0.3)

    inset = ax.inset_axes([0.11, 0.56, 0.36, 0.36])
    phi = [r["phi"] for r in alphas]
    inset.plot(phi, [r["alpha_p_measured_N_per_m3"] / 1e6 for r in alphas], "ko", ms=4,
               label="simulation")
    inset.plot(phi, [r["alpha_p_medium_N_per_m3"] / 1e6 for r in alphas], "r-", lw=1,
               label="medium preset")
    inset.set_xlabel("$\\phi$", fontsize=8)
    inset.set_ylabel("$\\alpha_p$ (N/cm$^3$)", fontsize=8)
    inset.tick_params(labelsize=7)
    inset.legend(fontsize=6, loc="upper left")

    out = args.results / "penetration.png"
    fig.tight_layout()
    plotting.save(fig, out, args.docs)
    if args.docs:
        print(f"Copied to {args.docs / 'penetration.png'}")


if __name__ == "__main__":
    main()
