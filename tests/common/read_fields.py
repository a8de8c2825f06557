#!/usr/bin/python3
"""Reads the field frames that fields_test.cpp (Fields.H5pyReadsTheFrames) wrote into DIR, the
way an engineer would: h5py for the data, and the XDMF parsed as XML with every heavy-data
reference resolved. Exits non-zero with the reason on the first mismatch."""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def check(cond, what):
    if not cond:
        sys.exit("read_fields.py: " + what)


def main(directory):
    with h5py.File(os.path.join(directory, "grains", "grains_00000004.h5"), "r") as f:
        check(f.attrs["time"] == 0.4, "time %r" % f.attrs["time"])
        check(f.attrs["topology"] in (b"points", "points"), "topology %r" % f.attrs["topology"])
        check(f["geometry/points"].shape == (2, 3), "points shape")
        v = f["point_data/velocity"]
        check(v.shape == (2, 3) and v.dtype == np.float32, "velocity %s %s" % (v.shape, v.dtype))
        check(np.array_equal(v[1], [4, 5, 6]), "velocity of grain 1: %s" % v[1])
        unit = v.attrs["unit"]
        check((unit.decode() if isinstance(unit, bytes) else unit) == "m/s", "unit %r" % unit)
        check(f["point_data/id"].dtype == np.float64, "id stored as float64")
    with h5py.File(os.path.join(directory, "fluid", "fluid_00000000.h5"), "r") as f:
        d = f["cell_data/density"][...]
        check(d.shape == (2, 3, 4), "density shape %s (nz, ny, nx)" % (d.shape,))
        check(d[1, 2, 3] == 3 + 4 * 2 + 12 * 1, "density[k=1, j=2, i=3] = %s" % d[1, 2, 3])
        check(list(f["geometry"].attrs["cells"]) == [4, 3, 2], "cells attribute")

    for name in ("grains", "fluid"):
        root = ET.parse(os.path.join(directory, name + ".xdmf")).getroot()
        check(root.tag == "Xdmf" and root.get("Version") == "3.0", "root element")
        items = [e for e in root.iter("DataItem") if e.get("Format") == "HDF"]
        check(items, "no HDF data items in " + name)
        for item in items:
            file, path = item.text.strip().split(":", 1)
            with h5py.File(os.path.join(directory, file), "r") as f:
                dims = tuple(int(n) for n in item.get("Dimensions").split())
                check(path in f and f[path].shape == dims,
                      "%s:%s shape differs from Dimensions %s" % (file, path, dims))
                check(f[path].dtype.itemsize == int(item.get("Precision")), "precision " + path)


if __name__ == "__main__":
    main(sys.argv[1])
