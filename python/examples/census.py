"""The census of a Freudenthal box with a smooth map, looked up in the catalogue."""
import sys
import numpy as np
import reebcat

catalog = reebcat.Catalog.load(sys.argv[1] if len(sys.argv) > 1 else None)  # None: the published catalogue
points, tetrahedra = reebcat.freudenthal_box(6, 6, 6)  # NumPy arrays: (343, 3) and (1296, 4)
x, y, z = points.T
noise = np.random.default_rng(1).random((2, len(points))) / 100  # general position
f, g = np.sin(x) + np.cos(z) + noise[0], np.cos(y) + np.sin(x + z) + noise[1]
census = reebcat.classify(points, tetrahedra, f, g, catalog=catalog)
for (kind, signature, outcome), count in census.counts().items():
    print(f"{count:>5}  {kind:<24} {outcome:<28} {signature}")
print(census)
