#!/usr/bin/python3
"""Plot best / average / worst fitness per generation from `wmrnav tune --log` CSVs.

The paper's Fig. 15 b/d: blue = best, green = average, red = worst fitness per generation.
Several CSVs (e.g. G = 20 and G = 100, or several seeds) become side-by-side panels.

  python/plot_ga.py run.csv [more.csv ...] -o fitness.png [--title TEXT] [--best-ever]
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = {"generation", "best", "average", "worst"}
    if not rows or not need.issubset(rows[0].keys()):
        sys.exit(f"{path}: not a GA log (need columns {sorted(need)})")
    cols = {k: [] for k in ("generation", "best", "average", "worst", "best_ever")}
    for r in rows:
        cols["generation"].append(int(r["generation"]))
        for k in ("best", "average", "worst"):
            cols[k].append(float(r[k]))
        cols["best_ever"].append(float(r.get("best_ever", r["best"]) or "nan"))
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("csv", nargs="+")
    ap.add_argument("-o", "--output", required=True, help="PNG file")
    ap.add_argument("--title", default=None)
    ap.add_argument("--labels", nargs="*", help="panel titles (default: file names)")
    ap.add_argument("--best-ever", action="store_true", help="also draw the best-so-far curve")
    a = ap.parse_args()

    n = len(a.csv)
    cols = min(n, 2)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6 * cols, 3.8 * rows), squeeze=False)
    for i, path in enumerate(a.csv):
        d = read_log(path)
        ax = axes[i // cols][i % cols]
        ax.plot(d["generation"], d["best"], color="tab:blue", label="best")
        ax.plot(d["generation"], d["average"], color="tab:green", label="average")
        ax.plot(d["generation"], d["worst"], color="tab:red", label="worst")
        if a.best_ever:
            ax.plot(d["generation"], d["best_ever"], color="black", ls="--", lw=0.8,
                    label="best so far")
        ax.set_xlabel("generation")
        ax.set_ylabel("fitness 1/(1+cost)")
        label = a.labels[i] if a.labels and i < len(a.labels) else path.split("/")[-1]
        ax.set_title(label)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
    for j in range(n, rows * cols):
        axes[j // cols][j % cols].axis("off")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)


if __name__ == "__main__":
    main()
