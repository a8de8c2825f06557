#!/usr/bin/python3
"""Plot time series of a run (RUN_DIR/series.h5) as PNG.

usage: tools/plot_series.py RUN_DIR [SOURCE.FIGURE ...] [--out FILE.png]

Without figures it plots the force on the barrier (orchestrator.barrier_force_x/y/z) when the
run had a barrier, with the mass it retains (orchestrator.retained_mass, and its grain and fluid
parts) in a second panel; else every figure of the first source.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("figures", nargs="*", help="SOURCE.FIGURE, e.g. shell.force_x")
    ap.add_argument("--out", help="PNG file (default RUN_DIR/series.png)")
    args = ap.parse_args()
    path = f"{args.run_dir}/series.h5"
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.exit(f"plot_series: cannot open {path}: {e}")
    if not list(f.keys()):
        sys.exit(f"plot_series: {path} holds no time series (did the run stop before its first window?)")
    figures = args.figures
    if not figures:
        if "orchestrator" in f:
            figures = [f"orchestrator.{k}" for k in ("barrier_force_x", "barrier_force_y", "barrier_force_z")
                       if k in f["orchestrator"]]
        else:
            src = next(iter(f.keys()))
            figures = [f"{src}.{k}" for k in f[src].keys() if k != "time"]
    panels = [figures]
    if not args.figures and "orchestrator" in f and "retained_mass" in f["orchestrator"]:
        retained = ["orchestrator.retained_mass"]
        retained += [n for n in ("dem.retained_grain_mass", "lbm.retained_fluid_mass")
                     if n.split(".")[0] in f and n.split(".")[1] in f[n.split(".")[0]]]
        panels.append(retained)
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 4.5 * len(panels)), squeeze=False)
    for ax, names in zip(axes[:, 0], panels):
        plot_panel(ax, f, names, path)
    axes[0, 0].set_title(args.run_dir)
    out = args.out or f"{args.run_dir}/series.png"
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot_series: wrote {out}")


def plot_panel(ax, f, figures, path):
    for name in figures:
        source, _, key = name.partition(".")
        if source not in f or key not in f[source]:
            known = ", ".join(f"{s}.{k}" for s in f for k in f[s] if k != "time")
            sys.exit(f"plot_series: no figure '{name}' in {path}; known: {known}")
        ds = f[source][key]
        unit = ds.attrs.get("unit", "")
        if isinstance(unit, bytes):
            unit = unit.decode()
        ax.plot(f[source]["time"][:], ds[:], label=f"{name}" + (f" [{unit}]" if unit else ""))
    ax.set_xlabel("time [s]")
    ax.grid(True, alpha=0.3)
    ax.legend()


if __name__ == "__main__":
    main()
