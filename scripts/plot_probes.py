#!/usr/bin/python3
"""Draws every probe time history of a run as a PNG (OUT/plots/NAME.png).

A probe in the scene may name published data to draw with it:

    reference:
      file: reference/dambreak_front_martin_moyce_1952.csv
      columns: [T, Z]            # reference columns: the x axis, then one or more curves
      scale: [11.59, 6.849]      # t and the probe's first column are multiplied by these
      series: series             # optional: a column that splits the file into curves
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in (rows[0].keys() if rows else [])}


def probe_specs(scene_path):
    if not scene_path:
        return {}
    with open(scene_path) as f:
        scene = yaml.safe_load(f) or {}
    return {p.get("name"): p for p in scene.get("probes", []) or []}


def plot_probe(csv_path, spec, root, plots):
    data = read_csv(csv_path)
    if not data or "t" not in data:
        return None
    name = os.path.splitext(os.path.basename(csv_path))[0]
    t = [float(v) for v in data["t"]]
    columns = [c for c in data if c != "t"]
    ref = (spec or {}).get("reference")
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    if ref:
        sx, sy = ref.get("scale", [1.0, 1.0])
        xcol, ycols = ref["columns"][0], ref["columns"][1:]
        y = [float(v) * sy for v in data[columns[0]]]
        ax.plot([v * sx for v in t], y, "-", label="this run")
        ref_data = read_csv(os.path.join(root, ref["file"]))
        groups = {}
        for ycol in ycols:
            keys = ref_data.get(ref.get("series", ""), [ycol] * len(ref_data[xcol]))
            for k, x, yy in zip(keys, ref_data[xcol], ref_data[ycol]):
                if yy == "":
                    continue
                groups.setdefault(k, ([], []))
                groups[k][0].append(float(x))
                groups[k][1].append(float(yy))
        for k, (x, yy) in groups.items():
            ax.plot(x, yy, "o" if len(x) < 40 else "--", ms=4, label=k)
        ax.set_xlabel(xcol)
        ax.set_ylabel(", ".join(ycols) if len(ycols) == 1 else columns[0])
        ax.set_xlim(0, max(v * sx for v in t))
        top = max(max(y), max(max(v) for _, v in groups.values()) if groups else 0.0)
        bottom = min(min(y), min(min(v) for _, v in groups.values()) if groups else 0.0)
        ax.set_ylim(min(0.0, 1.15 * bottom), 1.15 * top)
    else:
        for c in columns:
            ax.plot(t, [float(v) for v in data[c]], label=c)
        ax.set_xlabel("t [s]")
    ax.set_title(name)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = os.path.join(plots, name + ".png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="output directory of a run")
    parser.add_argument("--scene", help="the scene file, for reference data")
    parser.add_argument("--root", default=".", help="directory reference paths are relative to")
    args = parser.parse_args()
    probes = os.path.join(args.run, "probes")
    if not os.path.isdir(probes):
        sys.exit(f"plot_probes: no probes directory in {args.run}")
    plots = os.path.join(args.run, "plots")
    os.makedirs(plots, exist_ok=True)
    specs = probe_specs(args.scene)
    for name in sorted(os.listdir(probes)):
        if name.endswith(".csv"):
            out = plot_probe(os.path.join(probes, name), specs.get(name[:-4]), args.root, plots)
            if out:
                print(f"plot_probes: wrote {out}")


if __name__ == "__main__":
    main()
