#!/usr/bin/python3
"""A/B speed of two solid_solver binaries on one scene at 1 and 2 threads, interleaved in one run.

Each repeat runs A and B at 1 thread, then A and B at 2 threads (the order of A and B swapped
on every other repeat), so that a change of the machine's load hits both binaries alike. Prints
per binary and thread count the median wall and CPU time (user + sys of the child) and the
solid particle-steps per CPU second, and the B/A ratios: of the medians, and the median of the
ratios of the pairs run back to back, and of the smallest CPU times (other users only ever add
to a run's time, so with many short runs the minimum is the steadiest figure). Asserts nothing;
the run itself is bench/fluid/ab_bench.py's.

  bench/solid/solid_ab.py --a /work/main/build/release/bin/solid_solver \\
      --b build/release/bin/solid_solver --scene configs/oscillating_plate.yaml --end 0.2
  bench/solid/solid_ab.py --a A --b B --scene bench/solid/oscillating_beam_sphinxsys.yaml \\
      --end 0.2 --set 'solids[0].effects={hourglass_control: {coefficient: 10}}'
"""
import argparse
import os
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "bench", "fluid"))
from ab_bench import run_once  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--a", required=True, help="reference binary (e.g. main's)")
    parser.add_argument("--b", required=True, help="binary under test")
    parser.add_argument("--scene", default=os.path.join(ROOT, "configs", "oscillating_plate.yaml"))
    parser.add_argument("--end", type=float, default=0.2, help="override time.end")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--set", action="append", default=[], help="scene override for both")
    args = parser.parse_args()
    for b in (args.a, args.b):
        if not os.path.exists(b):
            sys.exit(f"solid_ab: {b} not found")
    scene = args.scene if os.path.isabs(args.scene) else os.path.join(ROOT, args.scene)
    runs = {(name, t): [] for name in "AB" for t in args.threads}
    for r in range(args.repeat):
        for t in args.threads:
            order = (("A", args.a), ("B", args.b)) if r % 2 == 0 else (("B", args.b), ("A", args.a))
            for name, binary in order:
                runs[(name, t)].append(run_once(binary, scene, args.end, t, args.set))
    print(f"{os.path.basename(scene)} {' '.join(args.set)}, end {args.end}, "
          f"median of {args.repeat} interleaved runs")
    for t in args.threads:
        med = {}
        for name, binary in (("A", args.a), ("B", args.b)):
            r = runs[(name, t)]
            med[name] = (statistics.median(x["wall"] for x in r),
                         statistics.median(x["cpu"] for x in r))
            each = ", ".join(f"{x['cpu']:.2f}" for x in r)
            print(f"  {t} thread(s) {name} {binary}: wall {med[name][0]:.2f} s, CPU {med[name][1]:.2f}"
                  f" s (runs {each}), {statistics.median(x['rate'] for x in r) / 1e6:.2f} M "
                  f"particle-steps per CPU s, steps {r[0]['acoustic']}")
        paired = statistics.median(b["cpu"] / a["cpu"]
                                   for a, b in zip(runs[("A", t)], runs[("B", t)]))
        fastest = {name: min(x["cpu"] for x in runs[(name, t)]) for name in "AB"}
        print(f"  {t} thread(s) B/A: wall {med['B'][0] / med['A'][0]:.3f}, CPU "
              f"{med['B'][1] / med['A'][1]:.3f}, CPU of back-to-back pairs {paired:.3f}, "
              f"smallest CPU {fastest['B'] / fastest['A']:.3f} ({fastest['A']:.2f} / "
              f"{fastest['B']:.2f} s)")


if __name__ == "__main__":
    main()
