"""Plots terradyn_swimmer's CSV files: head and tail trajectories (seed paper Fig. 3C), speed
against frequency (Fig. 3D), eta against the number of segments (Fig. 3E) and the centre of mass's
height with wedge heads (Fig. 5B).

usage: plot_swimmer.py RESULTS_FOLDER [--docs DOCS_FOLDER]
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def main():
    args = plotting.parser(__doc__).parse_args()
    r = args.results
    try:
        traj = plotting.read_rows(r / "trajectory.csv")
        freq = plotting.read_rows(r / "speed_vs_frequency.csv")
        segs = plotting.read_rows(r / "eta_vs_segments.csv")
        heads = plotting.read_rows(r / "head_trajectories.csv")
    except OSError as e:
        sys.exit(f"plot_swimmer: error: {e}")

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), dpi=120)
    ax = axes[0]
    ax.plot([100 * p["head_x_m"] for p in traj], [100 * p["head_y_m"] for p in traj],
            color="tab:red", lw=1.5, label="head")
    ax.plot([100 * p["tail_x_m"] for p in traj], [100 * p["tail_y_m"] for p in traj],
            color="tab:blue", lw=1.5, label="tail")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_title(f"Head and tail, {traj[0]['frequency_hz']:g} Hz (cf. Fig. 3C)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)

    ax = axes[1]
    f = [p["frequency_hz"] for p in freq]
    ax.plot(f, [100 * p["speed_m_s"] for p in freq], "ko-", ms=4, label="forward speed")
    ax.plot(f, [100 * p["wave_speed_m_s"] for p in freq], "k:", lw=1, label="wave speed f λ")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("speed (cm/s)")
    ax2 = ax.twinx()
    ax2.plot(f, [p["eta"] for p in freq], "s--", color="tab:green", ms=3, label="η")
    ax2.set_ylim(0, 1)
    ax2.set_ylabel("η = v / (f λ)", color="tab:green")
    ax.set_title("Speed against frequency (cf. Fig. 3D)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)

    ax = axes[2]
    ax.plot([p["segments"] for p in segs], [p["eta"] for p in segs], "o-", color="tab:green")
    ax.axhline(0.34, color="tab:orange", ls="--", lw=1, label="robot 0.34 ± 0.02 (7 segments)")
    ax.axhline(0.5, color="0.4", ls=":", lw=1, label="sandfish 0.5")
    ax.set_xlabel("number of segments (fixed length)")
    ax.set_ylabel("wave efficiency η")
    ax.set_ylim(0, 1)
    ax.set_title("η against segments (cf. Fig. 3E)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out_a = r / "swimmer.png"
    fig.savefig(out_a)

    by_alpha = defaultdict(list)
    for p in heads:
        by_alpha[p["head_alpha_deg"]].append(p)
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    cmap = plt.get_cmap("coolwarm")
    alphas = sorted(by_alpha)
    for i, a in enumerate(alphas):
        pts = by_alpha[a]
        z0 = pts[0]["com_z_m"]
        ax.plot([p["com_x_m"] * 100 for p in pts], [100 * (p["com_z_m"] - z0) for p in pts],
                color=cmap(i / max(1, len(alphas) - 1)), lw=1.6, label=f"α = {a:g}°")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("centre of mass x (cm)")
    ax.set_ylabel("centre of mass height change (cm)")
    ax.set_title("Centre of mass with wedge heads (cf. Fig. 5B)", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out_b = r / "swimmer_heads.png"
    fig.savefig(out_b)
    plotting.publish([out_a, out_b], args.docs)


if __name__ == "__main__":
    main()
