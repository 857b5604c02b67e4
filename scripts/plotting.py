"""What the scripts that turn the experiments' CSV files into figures (plot_*.py) and into
docs/results.md (write_results.py, results_*.py) share: reading a CSV file, the plot scripts'
command line, matplotlib set up to write files, saving a figure with its copy into the docs
folder, and, for the SandBot sections of docs/results.md, the speed table, the nearest grid
value and the least-squares slope; the Pareto front of (cost, error) points (plot_accuracy.py,
write_accuracy.py).

matplotlib is imported by pyplot() only, so that the results scripts run without it.
"""
import argparse
import csv
import shutil
from pathlib import Path


def read_table(path):
    """The rows of the CSV file at path, as dicts from column name to the text in it."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_rows(path, text=()):
    """The rows of the CSV file at path, as dicts from column name to float; the columns named in
    text keep their text. Raises ValueError where another column holds no number."""
    return [{k: (v if k in text else float(v)) for k, v in r.items()} for r in read_table(path)]


def pyplot():
    """matplotlib.pyplot on the Agg back end (files only, no display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def parser(doc):
    """The command line of a plot script whose docstring is doc: RESULTS_FOLDER (a Path) and
    --docs DOCS_FOLDER (a Path, or None). A script adds its own options before parse_args()."""
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("results", type=Path)
    p.add_argument("--docs", type=Path)
    return p


def publish(outs, docs):
    """Prints "Wrote A and B ..." for the files outs and, when docs is given, copies each into
    the folder docs (made when missing) under its own name."""
    print("Wrote " + " and ".join(str(p) for p in outs))
    if docs:
        docs.mkdir(parents=True, exist_ok=True)
        for p in outs:
            shutil.copy(p, docs / p.name)


def save(fig, out, docs):
    """Writes fig to the file out, then publish([out], docs)."""
    fig.savefig(out)
    publish([out], docs)


def near(values, x):
    """The one of values closest to x."""
    return min(values, key=lambda a: abs(a - x))


def speed_table(v, phis, omegas):
    """Markdown lines of a table of speed in cm/s, a row per phi and a column per omega, from v:
    (phi, omega) -> speed in m/s; "–" where v has no entry."""
    lines = [
        "| φ \\ ω (rad/s) | " + " | ".join(f"{w:g}" for w in omegas) + " |",
        "|---|" + "---|" * len(omegas),
    ]
    for phi in phis:
        cells = [f"{100 * v[(phi, w)]:.1f}" if (phi, w) in v else "–" for w in omegas]
        lines.append(f"| {phi:.3f} | " + " | ".join(cells) + " |")
    return lines


def pareto(points):
    """Points (cost, error) not beaten in both by another point, by increasing cost."""
    front, best = [], float("inf")
    for cost, error in sorted(points):
        if error < best:
            front.append((cost, error))
            best = error
    return front


def slope(points):
    """The least-squares slope of y against x through the points (x, y)."""
    mx = sum(x for x, _ in points) / len(points)
    my = sum(y for _, y in points) / len(points)
    return sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points)
