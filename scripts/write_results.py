"""Writes docs/results.md from the experiments' CSV files under the results folder.

usage: write_results.py RESULTS_FOLDER OUTPUT_MD
"""
import csv
import sys
from pathlib import Path


def rows(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def penetration_section(results):
    alphas = rows(results / "penetration" / "alpha_vs_phi.csv")
    lines = [
        "## Fig. 1C: vertical penetration",
        "",
        "A 5 cm × 5 cm plate (3 mm thick; size assumed) driven down at 1 cm/s by a velocity servo",
        "(`scenes/penetration.xml`, `terradyn_penetration`), model `yield`, medium `poppy_seeds`.",
        "α_p is the least-squares slope of F against A z over depths 1–8 cm.",
        "",
        "![Penetration force vs depth](figures/penetration.png)",
        "",
        "| φ | α_p fitted (N/cm³) | α_p of the medium (N/cm³) | relative difference | R² of F = α_p A z |",
        "|---|---|---|---|---|",
    ]
    for r in alphas:
        rel = (r["alpha_p_measured_N_per_m3"] - r["alpha_p_medium_N_per_m3"]) / r[
            "alpha_p_medium_N_per_m3"]
        lines.append(f"| {r['phi']:.2f} | {r['alpha_p_measured_N_per_m3'] / 1e6:.4f} | "
                     f"{r['alpha_p_medium_N_per_m3'] / 1e6:.4f} | {rel:+.1e} | {r['r2']:.6f} |")
    rising = all(b["alpha_p_measured_N_per_m3"] > a["alpha_p_measured_N_per_m3"]
                 for a, b in zip(alphas, alphas[1:]))
    linear = all(r["r2"] > 0.999 for r in alphas)
    lo, hi = alphas[0], alphas[-1]
    ratio = hi["alpha_p_measured_N_per_m3"] / lo["alpha_p_measured_N_per_m3"]
    lines += [
        "",
        "| the paper's claim | our result | match |",
        "|---|---|---|",
        f"| F_p = α_p A z, linear in depth | R² ≥ {min(r['r2'] for r in alphas):.6f} at every φ | "
        f"{'match' if linear else 'miss'} |",
        f"| α_p rises monotonically with φ over 0.58–0.64 | "
        f"{'strictly rising' if rising else 'not monotonic'}, ×{ratio:.2f} from φ = {lo['phi']:.2f} "
        f"to {hi['phi']:.2f} | {'match' if rising else 'miss'} |",
        f"| F_p larger at φ = 0.63 than at 0.58 (Fig. 1C curves) | see figure | "
        f"{'match' if rising else 'miss'} |",
        "",
        "What this does and does not show: the yield model is built so that a horizontal plate feels",
        "exactly α_p A z, so the fit recovering the medium's α_p to ~1e-8 checks the whole chain",
        "(elements, clipping, kinematics, `mj_applyFT`, servo) rather than the physics. The seed paper",
        "gives the law's form and its monotonic rise, not α_p values; the values are Li et al. 2013's",
        "loosely and closely packed poppy-seed rows placed at φ = 0.58 and 0.62, which is an",
        "assumption, as is the straight line between and beyond them.",
    ]
    return lines


def lift_section(results):
    with open(results / "lift" / "lift.csv", newline="") as f:
        lift = list(csv.DictReader(f))
    with open(results / "lift" / "plate_stress.csv", newline="") as f:
        stress = list(csv.DictReader(f))
    get = {(r["shape"], r["model"]): r for r in lift}
    models = list(dict.fromkeys(r["model"] for r in lift))
    lines = [
        "",
        "## Fig. 4A: drag-induced lift on a cylinder and a half-cylinder",
        "",
        "A cylinder (r = 1.5 cm, 10 cm long; sizes assumed) and a half-cylinder with its curved face",
        "up, axis horizontal 5 cm deep (the half-cylinder's flat face at 5 cm), dragged sideways at",
        "0.1 m/s through `glass_beads_3mm` (`terradyn_lift`). Mean forces over the drag.",
        "",
        "![Lift and drag](figures/lift.png)",
        "",
        "| model | cylinder drag (N) | cylinder lift (N) | half-cylinder drag (N) | "
        "half-cylinder lift (N) | paper: cylinder up, half down and smaller |",
        "|---|---|---|---|---|---|",
    ]
    for m in models:
        c, h = get[("cylinder", m)], get[("half-cylinder", m)]
        cl, hl = float(c["lift_N"]), float(h["lift_N"])
        ok = cl > 0 and hl < 0 and abs(hl) < abs(cl)
        why = "match" if ok else (
            "miss: half-cylinder lift up" if hl >= 0 else
            "miss: cylinder lift down" if cl <= 0 else "miss: half-cylinder lift larger in magnitude")
        lines.append(f"| `{m}` | {float(c['drag_N']):.2f} | {cl:+.2f} (L/D {cl / float(c['drag_N']):+.2f}) | "
                     f"{float(h['drag_N']):.2f} | {hl:+.2f} (L/D {hl / float(h['drag_N']):+.2f}) | {why} |")
    lines += [
        "",
        "Which model reproduces which sign is a result, not a tuning: Li 2013's plate coefficients,",
        "applied face by face to a closed body, push the half-cylinder up (the physics reference",
        "predicts L/D ≈ +0.44 for it); the 3D-RFT of Agarwal 2023, fitted to continuum simulations",
        "of bulky shapes, gives both signs right. The yield model gets both signs but not the",
        "magnitudes' order.",
        "",
        "## Fig. 4B: stress on a plate against its tangent angle",
        "",
        "A 2 cm × 10 cm plate, 1 mm thick, centre 5 cm deep, dragged along +x; a is the angle of its",
        "leading face's tangent (0: normal up, 90: facing the motion, 180: normal down). Stress per",
        "depth from the net force on the plate (its thin edges included).",
        "",
        "![Plate stress vs angle](figures/plate_stress.png)",
        "",
        "| model | σ(45°) | σ(90°) | σ(135°) | σ(135°)/σ(45°) | peak of σ at | asymmetric about 90° (paper) |",
        "|---|---|---|---|---|---|---|",
    ]
    for m in models:
        pts = {int(float(r["angle_deg"])): float(r["normal_stress_per_depth_N_per_m3"]) / 1e6
               for r in stress if r["model"] == m}
        peak = max(pts, key=pts.get)
        ratio = pts[135] / pts[45] if pts[45] else float("inf")
        asym = abs(ratio - 1) > 0.05
        lines.append(f"| `{m}` | {pts[45]:.4f} | {pts[90]:.4f} | {pts[135]:.4f} | {ratio:.2f} | "
                     f"{peak}° | {'match' if asym else 'miss: symmetric'} |")
    lines += [
        "",
        "Units N/cm³. The paper's Fig. 4B states the asymmetry (normal stress rising fast at small",
        "angle and falling before 90° on the side it measures from) without numbers we could read; the",
        "ratio σ(135°)/σ(45°) is our measure of it. `rft` shows a negative (tensile) normal stress at",
        "small a: Li's coefficients give lift on a nearly horizontal plate moving in its plane.",
    ]
    return lines


def convergence_section(results):
    with open(results / "convergence" / "convergence.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    lines = [
        "",
        "## Element-size convergence",
        "",
        "Net force on three geoms against element size, for each model, relative to 0.5 mm elements",
        "(`terradyn_convergence`, through the plugin). The default is 5 mm.",
        "",
        "![Convergence](figures/convergence.png)",
        "",
        "| case | model | difference at 5 mm | at 2.5 mm |",
        "|---|---|---|---|",
    ]
    for r5 in rows:
        if abs(float(r5["element_size_m"]) - 0.005) > 1e-12:
            continue
        r25 = next(r for r in rows if r["case"] == r5["case"] and r["model"] == r5["model"]
                   and abs(float(r["element_size_m"]) - 0.0025) < 1e-12)
        lines.append(f"| {r5['case']} | `{r5['model']}` | "
                     f"{100 * float(r5['relative_difference']):.2f}% | "
                     f"{100 * float(r25['relative_difference']):.2f}% |")
    worst = max(float(r["relative_difference"]) for r in rows
                if abs(float(r["element_size_m"]) - 0.005) < 1e-12)
    lines += ["", f"Worst case at the default: {100 * worst:.2f}% (the issue asks for under 1%)."]
    return lines


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    results, out = Path(sys.argv[1]), Path(sys.argv[2])
    text = [
        "# Results: the seed paper's experiments re-run",
        "",
        "Generated by `scripts/docs.sh` from the CSV files under `results/`; do not edit by hand.",
        "Each row: the paper's claim, our number, match or miss, and the model and settings used.",
        "",
    ]
    text += penetration_section(results)
    if (results / "lift" / "lift.csv").exists():
        text += lift_section(results)
    if (results / "convergence" / "convergence.csv").exists():
        text += convergence_section(results)
    out.write_text("\n".join(text) + "\n")
    print(f"Wrote {out}")


if __name__ == "__main__":
    main()
