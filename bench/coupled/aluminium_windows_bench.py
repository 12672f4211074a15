#!/usr/bin/python3
"""The aluminium baffle of tests/stability (E = 68.95 GPa in the dam break, dx = 5 mm,
`subcycled`) over coupling windows that do and do not resolve its first bending mode.

Each case is one `fsi run` to --end: the scene's windows, steady windows capped by
coupling.max_window, and alternating windows made by output times (the policy lands on each:
a full window, then the rest). Prints the energy the coupling created (J/m, the solid's
probes/coupling_energy.csv), the interface damping's share of it, and the tip's largest
|u_x| (its quasi-static deflection is ~0.6 um; the rigid-baffle control peaks at 2.05 um).
Asserts nothing; tests/stability holds the criteria. --fsi points at another build for a
before/after comparison.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ALUMINIUM = ["resolution.dx=0.005", "coupling.scheme=subcycled",
             "solids[0].material={model: linear_elastic, density: 2700, youngs_modulus: 68.95e9,"
             " poisson_ratio: 0.33}",
             "probes=[{name: tip, type: displacement, solver: solid, body: baffle,"
             " point: [0.29375, 0.07875], components: [x, y]}]"]
CASES = [("scene's (0.48 ms)", []), ("steady 0.41 ms", ["coupling.max_window=0.00041"]),
         ("steady 0.33 ms", ["coupling.max_window=0.00033"]),
         ("steady 0.25 ms", ["coupling.max_window=0.00025"]),
         ("steady 0.10 ms", ["coupling.max_window=0.0001"]),
         ("0.48/0.41 ms", ["time.output_interval=0.00089"]),
         ("0.48/0.25 ms", ["time.output_interval=0.00073"]),
         ("max_speed 2.0", ["fluids[0].max_speed=2.0"])]


def column(path, name):
    with open(path) as f:
        return [float(r[name]) for r in csv.DictReader(f) if r.get(name) not in (None, "")]


def run(fsi, end, sets, threads):
    with tempfile.TemporaryDirectory() as out:
        cmd = [fsi, "run", os.path.join(ROOT, "configs", "dambreak_elastic_baffle.yaml"), "--out",
               out, "--overwrite", "--quiet", "--no-plots", "--threads", str(threads),
               "--set", f"time.end={end}", "--set", f"time.output_interval={end}"]
        for s in ALUMINIUM + sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        probes = os.path.join(out, "solid", "probes")
        energy = os.path.join(probes, "coupling_energy.csv")
        created = sum(column(energy, "created"))
        with open(energy) as f:
            damping = sum(float(r.get("interface_damping_work") or 0.0)
                          for r in csv.DictReader(f))
        dts = column(energy, "dt")
        tip = max(abs(u) for u in column(os.path.join(probes, "tip.csv"), "ux"))
        return created, damping, min(dts), max(dts), len(dts), tip


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fsi", default=os.path.join(ROOT, "build", "release", "bin", "fsi"))
    parser.add_argument("--end", type=float, default=0.4)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    if not os.path.exists(args.fsi):
        sys.exit(f"aluminium_windows_bench: {args.fsi} not built")
    print(f"aluminium baffle to {args.end} s ({args.fsi})")
    print(f"{'windows':>18} {'n':>5} {'dt min-max ms':>14} {'created J/m':>12} "
          f"{'damping J/m':>12} {'tip max um':>10}")
    for name, sets in CASES:
        created, damping, lo, hi, n, tip = run(args.fsi, args.end, sets, args.threads)
        print(f"{name:>18} {n:>5} {1e3 * lo:>6.3f}-{1e3 * hi:<7.3f} {created:>12.3e} "
              f"{damping:>12.3e} {1e6 * tip:>10.2f}")


if __name__ == "__main__":
    main()
