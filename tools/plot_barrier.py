#!/usr/bin/python3
"""Plot where the barrier is stressed: the elastic energy per unit area of each shell element
(the paper's figure of the stretching energy in the net) from a run's barrier fields, as PNG.

usage: tools/plot_barrier.py RUN_DIR [--time T] [--part total|membrane|bending] [--out FILE.png]

The frame nearest T (default: the last one) of RUN_DIR/fields/barrier/ is drawn in the plane
of the barrier seen from upstream (y across the channel, z up), on its deformed shape, with a
logarithmic colour scale; the largest value and its element are printed.
"""
import argparse
import glob
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--time", type=float, help="simulated time [s] (default: the last frame)")
    ap.add_argument("--part", choices=("total", "membrane", "bending"), default="total")
    ap.add_argument("--out", help="PNG file (default RUN_DIR/barrier_energy.png)")
    args = ap.parse_args()
    frames = sorted(glob.glob(f"{args.run_dir}/fields/barrier/barrier_*.h5"))
    if not frames:
        sys.exit(f"plot_barrier: no barrier frames in {args.run_dir}/fields/barrier "
                 "(did the run have a barrier and shell_solver? set run.output_interval for more)")
    times = []
    for p in frames:
        with h5py.File(p, "r") as f:
            times.append(float(f.attrs["time"]))
    k = len(frames) - 1 if args.time is None else int(np.argmin(np.abs(np.array(times) - args.time)))
    name = {"total": "energy_density", "membrane": "membrane_energy_density",
            "bending": "bending_energy_density"}[args.part]
    with h5py.File(frames[k], "r") as f:
        pts = np.array(f["geometry/points"])
        tri = np.array(f["geometry/triangles"])
        e = np.array(f[f"cell_data/{name}"], dtype=float)
    positive = e[e > 0]
    floor = positive.max() * 1e-6 if positive.size else 1.0
    tr = Triangulation(pts[:, 1], pts[:, 2], tri)
    fig, ax = plt.subplots(figsize=(8, 4.8))
    pc = ax.tripcolor(tr, facecolors=np.maximum(e, floor), norm=LogNorm(vmin=floor, vmax=max(e.max(), floor * 10)),
                      cmap="inferno", edgecolors="none")
    fig.colorbar(pc, ax=ax, label=f"{args.part} elastic energy per unit area [J/m$^2$]")
    ax.set_aspect("equal")
    ax.set_xlabel("y [m] (across the channel)")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{args.run_dir}: barrier at t = {times[k]:.4g} s")
    out = args.out or f"{args.run_dir}/barrier_energy.png"
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    worst = int(np.argmax(e))
    c = pts[tri[worst]].mean(axis=0)
    print(f"plot_barrier: wrote {out}; t = {times[k]:.4g} s, largest {args.part} energy density "
          f"{e[worst]:.4g} J/m^2 in element {worst} at ({c[0]:.3g}, {c[1]:.3g}, {c[2]:.3g}) m")


if __name__ == "__main__":
    main()
