"""Plots terradyn_sandbot's CSV files: speed vs omega per phi with the speed trace as an inset
(seed paper Fig. 2B), and the sensitivity study when present.

usage: plot_sandbot.py RESULTS_FOLDER [--docs DOCS_FOLDER] [--prefix NAME] [--title TEXT]
Reads speed_vs_omega.csv, speed_trace.csv (optional) and sensitivity.csv (optional); writes
NAME_speed.png and NAME_sensitivity.png (NAME: sandbot) into RESULTS_FOLDER (and copies into
DOCS_FOLDER).
"""
import sys
from collections import defaultdict

import plotting

plt = plotting.pyplot()


def speed_figure(rows, trace, out, title):
    by_phi = defaultdict(list)
    for r in rows:
        if r["finite"]:
            by_phi[r["phi"]].append((r["omega_rad_s"], 100 * r["speed_m_s"]))
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=120)
    phis = sorted(by_phi)
    colors = plt.cm.viridis([i / max(1, len(phis) - 1) for i in range(len(phis))])
    for color, phi in zip(colors, phis):
        w, v = zip(*sorted(by_phi[phi]))
        ax.plot(w, v, "o-", color=color, ms=3.5, lw=1.5, label=f"$\\phi$ = {phi:.3f}")
    ax.axhline(30, color="0.4", ls="--", lw=0.8)
    ax.text(0.98, 30, "paper: top speed ~30 cm/s ", fontsize=7, color="0.3", ha="right",
            va="top", transform=ax.get_yaxis_transform())
    ax.axhline(1, color="0.4", ls=":", lw=0.8)
    ax.text(0.5, 1.4, "paper: swimming ~1 cm/s", fontsize=7, color="0.3", ha="center",
            transform=ax.get_yaxis_transform())
    ax.set_xlabel("$\\omega$ (rad/s)")
    ax.set_ylabel("speed (cm/s)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.set_ylim(0, None)
    ax.legend(fontsize=7, loc="lower right")
    if trace:
        inset = ax.inset_axes([0.09, 0.6, 0.4, 0.34])
        traces = defaultdict(list)
        for r in trace:
            traces[(r["phi"], r["omega_rad_s"])].append((r["cycles"], 100 * r["vx_m_s"]))
        for (phi, omega), pts in sorted(traces.items()):
            c, v = zip(*pts)
            color = colors[phis.index(phi)] if phi in phis else None
            inset.plot(c, v, lw=1, color=color, label=f"$\\phi$ = {phi:.3f}")
        omega = sorted(traces)[0][1]
        inset.set_title(f"$\\omega$ = {omega:g} rad/s", fontsize=7)
        inset.set_xlabel("time (periods)", fontsize=7)
        inset.set_ylabel("speed (cm/s)", fontsize=7)
        inset.tick_params(labelsize=6)
        inset.legend(fontsize=5.5, loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def sensitivity_figure(rows, out):
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    phis = sorted({r["phi"] for r in rows})
    get = {(r["variant"], r["phi"]): 100 * r["speed_m_s"] for r in rows}
    fig, ax = plt.subplots(figsize=(7.5, 0.32 * len(variants) + 1.4), dpi=120)
    height = 0.8 / len(phis)
    colors = plt.cm.viridis([i / max(1, len(phis) - 1) for i in range(len(phis))])
    for k, (phi, color) in enumerate(zip(phis, colors)):
        y = [i + (k - (len(phis) - 1) / 2) * height for i in range(len(variants))]
        ax.barh(y, [get.get((v, phi), 0) for v in variants], height, color=color,
                label=f"$\\phi$ = {phi:.3f}")
    ax.set_yticks(range(len(variants)), variants, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("speed (cm/s)")
    omega = rows[0]["omega_rad_s"]
    ax.set_title(f"One assumption changed at a time, $\\omega$ = {omega:g} rad/s", fontsize=10)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main():
    parser = plotting.parser(__doc__)
    parser.add_argument("--prefix", default="sandbot")
    parser.add_argument("--title", default="SandBot on poppy seeds, model rft (cf. seed paper Fig. 2B)")
    args = parser.parse_args()
    try:
        rows = plotting.read_rows(args.results / "speed_vs_omega.csv")
        trace_path = args.results / "speed_trace.csv"
        trace = plotting.read_rows(trace_path) if trace_path.exists() else []
        sens_path = args.results / "sensitivity.csv"
        sens = (plotting.read_rows(sens_path, ("variant", "description"))
                if sens_path.exists() else [])
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_sandbot: error: cannot read the CSV files in {args.results}: {e}")
    if not rows:
        sys.exit(f"plot_sandbot: error: {args.results / 'speed_vs_omega.csv'} has no rows")
    outs = [args.results / f"{args.prefix}_speed.png"]
    speed_figure(rows, trace, outs[0], args.title)
    if sens:
        outs.append(args.results / f"{args.prefix}_sensitivity.png")
        sensitivity_figure(sens, outs[-1])
    plotting.publish(outs, args.docs)


if __name__ == "__main__":
    main()
