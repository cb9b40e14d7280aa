#!/usr/bin/env python3
"""Writes fixtures/vtk/* with meshio (an independent VTK writer) from the thesis's
Figure 9.2 example (fixtures/thesis_fig9_2.rsd), so the Rust readers are tested
against files reebcat did not write. Run once: `pip install meshio` then
`python3 scripts/make-vtk-fixtures.py`. The outputs are committed."""
import os
import meshio
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
toks = []
for line in open(os.path.join(root, "fixtures", "thesis_fig9_2.rsd")):
    line = line.split("#")[0]
    toks += line.split()
nv, nt = int(toks[0]), int(toks[1])
vals = toks[2:]
pts = np.array([float(x) for x in vals[: 3 * nv]]).reshape(nv, 3)
rng = np.array([float(x) for x in vals[3 * nv : 5 * nv]]).reshape(nv, 2)
tets = np.array([int(x) for x in vals[5 * nv :]]).reshape(nt, 4)
out = os.path.join(root, "fixtures", "vtk")
os.makedirs(out, exist_ok=True)
mesh = meshio.Mesh(pts, [("tetra", tets)], point_data={"f": rng[:, 0], "g": rng[:, 1]})
mesh.write(os.path.join(out, "cube_ascii.vtu"), file_format="vtu", binary=False)
mesh.write(os.path.join(out, "cube_zlib.vtu"), file_format="vtu", binary=True, compression="zlib")
mesh.write(os.path.join(out, "cube_base64.vtu"), file_format="vtu", binary=True, compression=None)
mesh.write(os.path.join(out, "cube_ascii42.vtk"), file_format="vtk42", binary=False)
mesh.write(os.path.join(out, "cube_binary42.vtk"), file_format="vtk42", binary=True)


hexa = meshio.Mesh(pts, [("hexahedron", np.array([[0, 4, 6, 2, 1, 5, 7, 3]]))])
hexa.write(os.path.join(out, "hexahedron.vtu"), file_format="vtu", binary=False)
hexa.write(os.path.join(out, "hexahedron.vtk"), file_format="vtk42", binary=False)
