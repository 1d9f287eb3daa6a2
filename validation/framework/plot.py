#!/usr/bin/env python3
"""The project's one plotting path: draws every figure described in a JSON list (see report.cpp).

Each entry: png, title, xlabel, ylabel, logx, logy, series [{label, csv, x, y, style}].
CSV files have one header row naming each column; lines starting with '#' are skipped.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLES = {"line": dict(ls="-"), "dashed": dict(ls="--"), "dotted": dict(ls=":"),
          "points": dict(ls="none", marker="o", ms=4)}


def read_columns(path):
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}


def draw(spec):
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=100)
    for s in spec["series"]:
        cols = read_columns(s["csv"])
        ax.plot(cols[s["x"]], cols[s["y"]], label=s["label"], **STYLES.get(s["style"], {}))
    ax.set_xscale("log" if spec["logx"] else "linear")
    ax.set_yscale("log" if spec["logy"] else "linear")
    ax.set_title(spec["title"], fontsize=10)
    ax.set_xlabel(spec["xlabel"])
    ax.set_ylabel(spec["ylabel"])
    ax.grid(True, which="both", alpha=0.3)
    if any(s["label"] for s in spec["series"]):
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = spec["png"] + ".tmp.png"
    fig.savefig(tmp, metadata={"Software": None})
    plt.close(fig)
    os.replace(tmp, spec["png"])


def main():
    with open(sys.argv[1]) as fh:
        for spec in json.load(fh):
            draw(spec)


if __name__ == "__main__":
    main()
