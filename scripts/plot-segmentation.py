#!/usr/bin/env python3
"""Draws domain segmentations (`reebcat reeb-space --segmentation FILE.vtu`) as
ParaView's Slice filter shows them: the cross-section of every cell (a whole
tetrahedron or a tetrahedron of a cut one's piece) with the plane `axis = value`,
coloured by `SheetId` (grey: -1 or -2, no sheet). One panel per file, side by side.

Usage: scripts/plot-segmentation.py OUT.png --slice z=2.5 SEG.vtu [SEG2.vtu ...] [--titles "a|b"]
Needs numpy, meshio and matplotlib (pip install numpy meshio matplotlib)."""

import argparse
import sys

import numpy as np


def section(points, tets, axis, value):
    """Per cell: the polygon of its cross-section (in the other two coordinates), or None."""
    others = [k for k in range(3) if k != axis]
    out = []
    for cell in tets:
        p = points[cell]
        d = p[:, axis] - value
        pts = []
        for i in range(4):
            for j in range(i + 1, 4):
                if (d[i] < 0) != (d[j] < 0):
                    t = d[i] / (d[i] - d[j])
                    pts.append(p[i] + t * (p[j] - p[i]))
        if len(pts) < 3:
            out.append(None)
            continue
        q = np.array(pts)[:, others]
        c = q.mean(axis=0)
        order = np.argsort(np.arctan2(q[:, 1] - c[1], q[:, 0] - c[0]))
        out.append(q[order])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("files", nargs="+")
    ap.add_argument("--slice", default="z=0.5", help="axis=value, e.g. z=2.5")
    ap.add_argument("--titles", default=None, help="panel titles separated by |")
    a = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    import meshio

    axis_name, value = a.slice.split("=")
    axis = "xyz".index(axis_name.strip())
    value = float(value)
    titles = a.titles.split("|") if a.titles else a.files
    fig, axes = plt.subplots(1, len(a.files), figsize=(5.2 * len(a.files), 5), squeeze=False)
    # tab20 without its two greys (grey is "no sheet").
    palette = [plt.get_cmap("tab20")(i) for i in range(20) if i not in (14, 15)]
    for ax, path, title in zip(axes[0], a.files, titles):
        grid = meshio.read(path)
        tets = np.concatenate([b.data for b in grid.cells if b.type == "tetra"])
        sheet = np.concatenate([grid.cell_data["SheetId"][k].ravel() for k, b in enumerate(grid.cells) if b.type == "tetra"])
        polys, colours = [], []
        for poly, s in zip(section(grid.points, tets, axis, value), sheet):
            if poly is None:
                continue
            polys.append(poly)
            colours.append((0.8, 0.8, 0.8, 1.0) if s < 0 else palette[int(s) % len(palette)])
        ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="none"))
        ax.autoscale()
        ax.set_aspect("equal")
        n = len({int(s) for s in sheet if s >= 0})
        ax.set_title(f"{title}: {n} sheets with volume")
        others = [c for c in "xyz" if c != axis_name.strip()]
        ax.set_xlabel(others[0])
        ax.set_ylabel(others[1])
    fig.suptitle(f"domain segmentation, slice {a.slice} (colour: SheetId)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    sys.exit(main())
