#!/usr/bin/python3
"""Runs BM_SizeScan of several dem_bench binaries alternately (the host's speed drifts by 1.4x
within minutes: only alternating runs compare) and prints, per run, the cost per particle-step
at 10^5 grains relative to 10^3 and both rates.

    bench/dem/alternate_scan.py [--rounds 3] [--integrator 0|1] BINARY [BINARY ...]

integrator 0 = Gear, 1 = velocity Verlet. Each run takes ~1-2 min (set-up of seven packings).
"""
import argparse
import json
import subprocess
import sys


def scan(binary, integrator):
    out = subprocess.run(
        [binary, "--benchmark_format=json",
         f"--benchmark_filter=SizeScan/integrator:{integrator}"],
        check=True, capture_output=True, text=True).stdout
    b = json.loads(out)["benchmarks"][0]
    return b["cost_100000"], b["psteps_1000"], b["psteps_100000"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--integrator", type=int, choices=(0, 1), default=0)
    ap.add_argument("binaries", nargs="+")
    a = ap.parse_args()
    for r in range(a.rounds):
        for binary in a.binaries:
            cost, p3, p5 = scan(binary, a.integrator)
            print(f"round {r + 1}  {binary}: cost 1e5/1e3 {cost:.3f}  "
                  f"1e3 {p3 / 1e6:.2f}e6  1e5 {p5 / 1e6:.2f}e6 particle-steps/s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
