#!/usr/bin/python3
"""One-mode model of the explicit coupling on a stiff plate: why the window's length decides
whether the fluid pumps energy into a mode the window does not resolve.

The plate's first mode is an oscillator (m, omega) integrated in sub-steps under the window's
constant load. The fluid answers the velocity it was sent with a radiation load F = -Z v_sent,
with v_sent the last window's mean velocity (`previous_mean`). With `--damping` the mode also
feels, within the window, -Z (v - v_ref), with v_ref the last window's mean plus half its trend
(solid_solver/solid_coupled_run_damping.hpp). Prints the amplitude's growth per window (above 1:
the coupling feeds the mode) for a set of steady and alternating windows.

Defaults: the aluminium baffle of tests/stability (1.5 kHz dry first mode; m and Z per m of
depth: modal mass ~1/4 of 2700 kg/m^3 x 0.012 m x 0.08 m, Z ~1/4 of rho c L = 1000 x 33.85 x
0.08). Measured on the real baffle (coupler/README.md): steady 0.41, 0.33, 0.25 ms windows rang,
0.48 ms barely, 0.1 ms not; the model: 1.03, 1.12, 1.06, 1.003, 0.97 per window.
"""
import argparse
import math


def growth(dts, damping, f=1530.0, m=0.65, z=680.0, windows=3000, substeps=100):
    omega = 2 * math.pi * f
    k = m * omega**2
    x, v = 1e-6, 0.0
    mean, older, last_dt, centres = 0.0, 0.0, 0.0, 0.0
    amplitude = []
    for w in range(windows):
        dt = dts[w % len(dts)]
        load = -z * mean
        h = dt / substeps
        gain = (m / h) * (1 - math.exp(-z * h / m)) if damping else 0.0
        slope = 0.5 * (mean - older) / centres if centres > 0 else 0.0
        start = x
        for s in range(substeps):
            reference = mean + slope * ((s + 0.5) * h + 0.5 * last_dt)
            force = load - gain * (v - reference)
            v += 0.5 * h * (force - k * x) / m
            x += h * v
            v += 0.5 * h * (force - k * x) / m
        centres = 0.5 * (last_dt + dt)
        last_dt = dt
        older, mean = mean, (x - start) / dt
        amplitude.append(math.hypot(x, v / omega))
    half = windows // 2
    return (amplitude[-1] / amplitude[half]) ** (1.0 / (windows - half))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frequency", type=float, default=1530.0, help="Hz, the dry mode")
    args = parser.parse_args()
    cases = [[0.48e-3], [0.45e-3], [0.41e-3], [0.33e-3], [0.25e-3], [0.15e-3], [0.1e-3],
             [0.48e-3, 0.41e-3], [0.48e-3, 0.25e-3]]
    print(f"{'windows (ms)':>14} {'omega dt':>9} {'growth':>8} {'with damping':>13}")
    for dts in cases:
        label = "/".join(f"{1e3 * d:.2f}" for d in dts)
        theta = 2 * math.pi * args.frequency * dts[0]
        print(f"{label:>14} {theta:>9.2f} {growth(dts, False, args.frequency):>8.4f} "
              f"{growth(dts, True, args.frequency):>13.4f}")


if __name__ == "__main__":
    main()
