#!/usr/bin/python3
"""Fluid solver benchmark: the dam break at dx = 2.5 mm for 0.5 s simulated, on 1 and 2 threads.

Prints wall time, fluid particle-steps per second (fluid particles x acoustic steps per wall
second), pair interactions per second, the share of wall time in the neighbour search and the
peak memory per particle, as medians over --repeat runs. Asserts nothing: the machines are shared
and noisy; compare figures taken in one run of this script.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_once(binary, threads, end, dx):
    with tempfile.TemporaryDirectory() as out:
        cmd = [binary, "--scene", os.path.join(ROOT, "configs", "dambreak.yaml"), "--out", out,
               "--quiet", "--threads", str(threads), "--set", f"time.end={end}",
               "--set", f"resolution.dx={dx}", "--set", f"time.output_interval={end}",
               "--set", "time.probe_interval=0.01"]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "release", "bin",
                                                         "fluid_solver"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--end", type=float, default=0.5)
    parser.add_argument("--dx", type=float, default=0.0025)
    args = parser.parse_args()
    if not os.path.exists(args.binary):
        sys.exit(f"dambreak_bench: {args.binary} not built (bash scripts/build.sh)")

    print(f"dam break, dx = {args.dx} m, {args.end} s simulated, median of {args.repeat} runs")
    print(f"{'threads':>7} {'wall s':>8} {'Mpart-steps/s':>14} {'Mpairs/s':>9} "
          f"{'search %':>9} {'peak B/part':>12} {'acoustic':>9} {'advection':>9}")
    results = {}
    for threads in (1, 2):
        runs = [run_once(args.binary, threads, args.end, args.dx) for _ in range(args.repeat)]
        perf = [r["performance"] for r in runs]
        particles = sum(runs[0]["particles"].values())
        row = {
            "wall": statistics.median(r["wall_seconds"] for r in runs),
            "steps": statistics.median(p["fluid_particle_steps_per_second"] for p in perf),
            "pairs": statistics.median(p["pair_interactions_per_second"] for p in perf),
            "search": statistics.median(p["neighbour_search_share"] for p in perf),
            "memory": statistics.median(p["peak_rss_bytes"] for p in perf) / particles,
        }
        results[threads] = row
        print(f"{threads:>7} {row['wall']:>8.2f} {row['steps'] / 1e6:>14.2f} "
              f"{row['pairs'] / 1e6:>9.1f} {100 * row['search']:>9.1f} {row['memory']:>12.0f} "
              f"{runs[0]['steps']['acoustic']:>9} {runs[0]['steps']['advection']:>9}")
    print(f"fluid particles {runs[0]['particles']['water']}, wall particles "
          f"{runs[0]['particles']['tank']}; speed-up 1 -> 2 threads "
          f"{results[1]['wall'] / results[2]['wall']:.2f}x; goal 6.4 M fluid particle-steps/s "
          f"on 2 threads")


if __name__ == "__main__":
    main()
