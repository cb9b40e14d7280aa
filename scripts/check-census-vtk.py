"""See scripts/check-census-vtk: a census's two .vtu files through VTK's reader."""

import hashlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy

cli = sys.argv[1]
catalog = "catalog/v2/catalogue.bin"


def run(*args):
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    assert p.returncode in (0, 1), p.stderr
    return p.stdout


def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    return r.GetOutput()


def names(grid, array):
    """The names of the codes of `array`: the field-data annotations `<array>=<name>`."""
    fd = grid.GetFieldData()
    coded = {}
    for i in range(fd.GetNumberOfArrays()):
        key = fd.GetArrayName(i)
        if key.startswith(array + "="):
            coded[int(vtk_to_numpy(fd.GetArray(i))[0])] = key.split("=", 1)[1]
    assert sorted(coded) == list(range(len(coded))), coded
    return [coded[c] for c in range(len(coded))]


def decode(grid, data, name):
    table = names(grid, name)
    return [table[c] if c >= 0 else None for c in vtk_to_numpy(data.GetArray(name))]


def check(grid, data, rows):
    got = list(zip(*(decode(grid, data, n) for n in ("kind", "outcome", "jacobi_type", "entry", "class")),
                   vtk_to_numpy(data.GetArray("item")).tolist()))
    assert got == rows, (got[:3], rows[:3])


with tempfile.TemporaryDirectory() as d:
    d = Path(d)
    run("mesh", "generate", "grid", "--dims", "5,4,4", "--map", "float", "--seed", "5", "--out", d / "box.vtu")
    js = json.loads(run("classify", d / "box.vtu", "--fields", "f,g", "--catalog", catalog, "--json", "-q",
                        "--out", d / "census.vtu"))
    items = js["items"]

    def row(kind, i, it):
        sig = it["signature"]
        cls = "S-" + hashlib.sha256(sig.encode()).hexdigest()[:10] if sig else None
        return (kind, it["outcome"]["status"], it["jacobi_type"], it["outcome"].get("entry"), cls, i)

    mesh = read(d / "census.vtu")
    n = mesh.GetNumberOfPoints()
    assert mesh.GetNumberOfCells() == 6 * 5 * 4 * 4
    assert {mesh.GetCellType(c) for c in range(mesh.GetNumberOfCells())} == {vtk.VTK_TETRA}
    # Interior or boundary as the file says (tests/census_vtu.rs computes it); items from the JSON.
    want = [(k if k != "vertex" else "?", None, None, None, None, -1) for k in decode(mesh, mesh.GetPointData(), "kind")]
    for i, it in enumerate(items):
        if it["kind"] == "vertex":
            want[it["simplex"][0]] = row("vertex", i, it)
    assert all(w[0] != "?" for w in want)
    check(mesh, mesh.GetPointData(), want)

    jac = read(d / "census.jacobi.vtu")
    edges = [(i, it) for i, it in enumerate(items) if it["kind"] == "edge"]
    crossings = [(i, it) for i, it in enumerate(items) if it["kind"] == "crossing"]
    types = [jac.GetCellType(c) for c in range(jac.GetNumberOfCells())]
    assert types == [vtk.VTK_LINE] * len(edges) + [vtk.VTK_VERTEX] * (2 * len(crossings))
    vertex = vtk_to_numpy(jac.GetPointData().GetArray("vertex"))
    for c, (_, it) in enumerate(edges):
        ids = jac.GetCell(c).GetPointIds()
        assert [int(vertex[ids.GetId(k)]) for k in range(2)] == it["simplex"]
    check(jac, jac.GetCellData(),
          [row("edge", i, it) for i, it in edges] + [row("crossing", i, it) for i, it in crossings for _ in range(2)])
    print(f"VTK {vtk.vtkVersion.GetVTKVersion()} read census.vtu ({n} points, {mesh.GetNumberOfCells()} tetrahedra) "
          f"and census.jacobi.vtu ({len(edges)} Jacobi edges, {len(crossings)} crossings): all arrays agree with --json")
