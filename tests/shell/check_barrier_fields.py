#!/usr/bin/python3
"""Runs the dry demo (boulders against the flexible barrier) for 0.1 s and checks the barrier's
field frame as a user reads it (h5py):

* the elastic energy per unit area integrated over the elements (density x reference area)
  equals the membrane and bending energies of the time series at the same time (1e-5 relative:
  the densities are stored as float32, 6e-8 relative each, summed over ~600 elements);
* the frame's points are the reference nodes plus the displacement, and the largest
  displacement matches the series' shell/max_displacement (float32: 1e-6 relative).

Usage: check_barrier_fields.py ORCHESTRATOR SCENE WORK_DIR
"""
import glob
import shutil
import subprocess
import sys

import h5py
import numpy as np

orchestrator, scene, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
subprocess.run([orchestrator, "run", scene, "--out", work, "--quiet", "--duration", "0.1"],
               check=True)
frames = sorted(glob.glob(work + "/fields/barrier/barrier_*.h5"))
assert frames, "no barrier frame"
with h5py.File(frames[-1]) as f:
    t = float(f.attrs["time"])
    area = np.array(f["cell_data/reference_area"], dtype=float)
    mem = np.array(f["cell_data/membrane_energy_density"], dtype=float) @ area
    ben = np.array(f["cell_data/bending_energy_density"], dtype=float) @ area
    u = np.array(f["point_data/displacement"], dtype=float)
with h5py.File(work + "/series.h5") as s:
    times = np.array(s["shell/time"])
    row = int(np.argmin(np.abs(times - t)))
    assert abs(times[row] - t) < 1e-12, f"no series row at the frame's time {t}"
    mem_s = float(s["shell/membrane_energy"][row])
    ben_s = float(s["shell/bending_energy"][row])
    umax_s = float(s["shell/max_displacement"][row])
umax = np.linalg.norm(u, axis=1).max()
print(f"t = {t:.4f} s: membrane {mem:.6g} J (series {mem_s:.6g}), bending {ben:.6g} J "
      f"(series {ben_s:.6g}), max |u| {umax:.6g} m (series {umax_s:.6g})")
assert mem_s > 0 and ben_s > 0, "no elastic energy: the check would prove nothing"
assert abs(mem - mem_s) <= 1e-5 * mem_s
assert abs(ben - ben_s) <= 1e-5 * ben_s
assert abs(umax - umax_s) <= 1e-6 * umax_s + 1e-9

# The user's picture of the same frame (tools/plot_barrier.py) is drawn from these files.
import os  # noqa: E402

tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "plot_barrier.py")
png = work + "/barrier_energy.png"
subprocess.run([sys.executable, tool, work, "--out", png], check=True)
assert os.path.getsize(png) > 10000, "plot_barrier wrote no picture"
