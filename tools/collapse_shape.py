#!/usr/bin/python3
"""The deposit of a granular column collapse (scenes/granular_collapse.yaml) from its grain
fields: the column before the gate is lifted and the deposit at the end.

    tools/collapse_shape.py RUN_DIR [--gate-time S] [--png FILE] [--check]

Reads RUN_DIR/fields/grains/*.h5 with h5py. The column: the last frame at or before the gate
time (walls[].removed_at of the scene, default 0.45 s); L_0 its length (largest x + r) and H_0
its height (largest z + r). The deposit: the last frame; its front L_f is that of the connected
deposit (grains sorted by x, walking from the back wall while the gap to the next grain is
below one largest diameter, so that a lone grain that bounced ahead does not count); H_f its
height. Prints a = H_0/L_0, the runout (L_f - L_0)/L_0 and H_f/H_0, writes a PNG of the
column and the deposit (side view) beside the published quasi-2D experiments, and with
--check exits non-zero unless the runout lies within the experiments' band widened by twice
the spread of one realization (--spread, relative standard deviation of the runout over
realizations that differ only in the grains' random radii and placement: 0.08 for the shipped
430-grain scene, measured over 8 seeds; the front of a deposit a few grains wide is a matter
of a few grains, so one run's runout scatters as much; docs/dem.md)."""
import argparse
import glob
import os
import sys

import h5py
import numpy as np


def frames(run_dir):
    out = []
    for path in sorted(glob.glob(os.path.join(run_dir, "fields", "grains", "grains_*.h5"))):
        with h5py.File(path, "r") as f:
            out.append((float(f.attrs["time"]), path))
    if not out:
        sys.exit("collapse_shape.py: no grain frames in %s/fields/grains" % run_dir)
    return sorted(out)


def grains(path):
    with h5py.File(path, "r") as f:
        return f["geometry/points"][...], f["point_data/radius"][...]


def connected_front(x, r):
    order = np.argsort(x)
    xs, rs = x[order], r[order]
    gap = 2.0 * rs.max()
    front = xs[0] + rs[0]
    for k in range(1, len(xs)):
        if xs[k] - xs[k - 1] > gap:
            break
        front = max(front, xs[k] + rs[k])
    return front


# Quasi-2D experiments (Lube et al. 2005, Phys. Rev. E 72, 041301; Lajeunesse et al. 2005,
# Phys. Fluids 17, 103302; Balmforth & Kerswell 2005, J. Fluid Mech. 538): the runout grows
# linearly, (L_f - L_0)/L_0 = c a with c from 1.2 to 1.9 depending on the grains' friction,
# for a up to about 2-3, and more slowly (~a^(2/3)) beyond.
def band(a):
    return 1.2 * a, 1.9 * a


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--gate-time", type=float, default=0.45)
    ap.add_argument("--png", default=None, help="default RUN_DIR/collapse.png")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--spread", type=float, default=0.08,
                    help="relative standard deviation of one realization's runout")
    args = ap.parse_args()
    fr = frames(args.run_dir)
    before = [p for t, p in fr if t <= args.gate_time * (1 + 1e-9)]
    if not before:
        sys.exit("collapse_shape.py: no frame at or before the gate time %g s" % args.gate_time)
    p0, r0 = grains(before[-1])
    p1, r1 = grains(fr[-1][1])
    l0, h0 = (p0[:, 0] + r0).max(), (p0[:, 2] + r0).max()
    lf, hf = connected_front(p1[:, 0], r1), (p1[:, 2] + r1).max()
    a, runout = h0 / l0, (lf - l0) / l0
    lo, hi = band(a)
    print("column: L0 = %.4g m, H0 = %.4g m, a = %.3f (%d grains)" % (l0, h0, a, len(r0)))
    print("deposit at t = %.3g s: Lf = %.4g m, Hf = %.4g m" % (fr[-1][0], lf, hf))
    print("runout (Lf - L0)/L0 = %.3f (experiments: %.2f to %.2f); Hf/H0 = %.3f"
          % (runout, lo, hi, hf / h0))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 3.2))
        ax.scatter(p0[:, 0], p0[:, 2], s=4, c="0.6", label="column (t = %.2f s)" % args.gate_time)
        ax.scatter(p1[:, 0], p1[:, 2], s=4, c="C0", label="deposit (t = %.2f s)" % fr[-1][0])
        for x, style, text in ((l0 * (1 + lo), ":", "experiments, low"),
                               (l0 * (1 + hi), "--", "experiments, high")):
            ax.axvline(x, color="C3", linestyle=style, label=text)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
        ax.set_aspect("equal")
        ax.set_title("granular column collapse: a = %.2f, runout %.2f" % (a, runout))
        ax.legend(fontsize=7, loc="upper right")
        png = args.png or os.path.join(args.run_dir, "collapse.png")
        fig.tight_layout()
        fig.savefig(png, dpi=120)
        print("wrote " + png)
    except ImportError:
        print("matplotlib missing: no PNG (tools/setup installs python3-matplotlib)")
    tol = 2.0 * args.spread * runout
    if args.check and not lo - tol <= runout <= hi + tol:
        sys.exit("collapse_shape.py: runout %.3f outside the experiments' band [%.2f, %.2f] "
                 "widened by twice one realization's spread (+-%.2f)" % (runout, lo, hi, tol))
    if args.check:
        print("runout within the experiments' band widened by +-%.2f (2 x %.0f %% spread)"
              % (tol, 100 * args.spread))


if __name__ == "__main__":
    main()
