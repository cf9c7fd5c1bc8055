"""`polycrack generate` of a 3D box and cylinder, read back with VTK's own XML readers
(docs/model.md section 11): the particle and bond counts the program prints, VTK_POLYHEDRON
cells, and the total volume, both as the file's `volume` field and recomputed here from the
faces stream (the divergence theorem over each face's fan, an oracle independent of the C++
mass properties), against the box volume (1e-12) and the faceted cylinder (its closed form).

Usage: generate_vtk_test.py POLYCRACK_BINARY WORK_DIR (exit 0 pass, 1 fail, 77 no vtk module)."""
import math
import os
import re
import shutil
import subprocess
import sys

try:
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:  # pragma: no cover
    print("python3-vtk9 is not installed: skipped")
    sys.exit(77)

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def face_stream_volumes(grid):
    """Volume of every polyhedron cell from its faces: sum over faces of fan triangles (x0, xk, xk+1)
    of x0 . (xk x xk+1) / 6."""
    points = vtk_to_numpy(grid.GetPoints().GetData())
    volumes = np.empty(grid.GetNumberOfCells())
    faces = vtk.vtkIdList()
    for c in range(grid.GetNumberOfCells()):
        grid.GetFaceStream(c, faces)
        stream = [faces.GetId(k) for k in range(faces.GetNumberOfIds())]
        at, total = 1, 0.0
        origin = points[stream[2]]  # a vertex of the cell: terms of the cell's size
        for _ in range(stream[0]):
            n = stream[at]
            loop = points[stream[at + 1:at + 1 + n]] - origin
            at += 1 + n
            for k in range(1, n - 1):
                total += np.dot(loop[0], np.cross(loop[k], loop[k + 1]))
        volumes[c] = total / 6.0
    return volumes


def generate(binary, work, name, config):
    toml = os.path.join(work, name + ".toml")
    with open(toml, "w") as f:
        f.write(config)
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)
    done = subprocess.run([binary, "generate", toml, "--out", out], capture_output=True, text=True)
    check(done.returncode == 0, f"{name}: status {done.returncode}: {done.stderr}")
    match = re.search(r"specimen: (\d+) particles .*?, (\d+) bonds", done.stdout)
    check(match is not None, f"{name}: no counts in: {done.stdout}")
    return out, int(match.group(1)), int(match.group(2))


def read_and_check(name, out, particles, bonds, expected_volume):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, "specimen.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    check(grid.GetNumberOfCells() == particles, f"{name}: {grid.GetNumberOfCells()} cells, printed {particles}")
    types = {grid.GetCellType(c) for c in range(grid.GetNumberOfCells())}
    check(types == {vtk.VTK_POLYHEDRON}, f"{name}: cell types {types}")
    field = vtk_to_numpy(grid.GetCellData().GetArray("volume"))
    check(abs(field.sum() / expected_volume - 1.0) < 1e-12, f"{name}: field volume {field.sum()} vs {expected_volume}")
    recomputed = face_stream_volumes(grid)
    check(np.all(recomputed > 0.0), f"{name}: a cell with faces turned inwards")
    check(np.max(np.abs(recomputed - field)) < 1e-12 * np.max(field), f"{name}: faces stream and field disagree")
    check(abs(recomputed.sum() / expected_volume - 1.0) < 1e-12, f"{name}: faces volume {recomputed.sum()}")

    lines = vtk.vtkXMLPolyDataReader()
    lines.SetFileName(os.path.join(out, "specimen_bonds.vtp"))
    lines.Update()
    poly = lines.GetOutput()
    check(poly.GetNumberOfLines() == bonds, f"{name}: {poly.GetNumberOfLines()} lines, printed {bonds}")
    check(poly.GetNumberOfPoints() == particles, f"{name}: {poly.GetNumberOfPoints()} bond points")
    area = vtk_to_numpy(poly.GetCellData().GetArray("face_area"))
    check(area.size == bonds and np.all(area > 0.0), f"{name}: face_area")


def main():
    binary, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    # Box 3 x 3.5 x 2.5 cm of 2.5 mm cells: 12 x 14 x 10 = 1680 cells.
    out, particles, bonds = generate(binary, work, "box", "[specimen]\ndimensions = 3\nwidth = 0.03\n"
                                     "height = 0.035\ndepth = 0.025\nparticle_size = 0.0025\nseed = 4\n")
    check(particles == 1680, f"box: {particles} particles, expected 12 x 14 x 10")
    read_and_check("box", out, particles, bonds, 0.03 * 0.035 * 0.025)
    # Cylinder D 3 cm, h 4 cm of 2.5 mm cells: the prism over the regular 64-gon.
    out, particles, bonds = generate(binary, work, "cylinder", "[specimen]\ndimensions = 3\nshape = \"cylinder\"\n"
                                     "diameter = 0.03\nheight = 0.04\nparticle_size = 0.0025\nseed = 4\n")
    n, r, h = 64, 0.015, 0.04
    faceted = 0.5 * n * r * r * math.sin(2.0 * math.pi / n) * h
    check(abs(faceted / (math.pi * r * r * h) - 1.0) < 0.005, "cylinder: facets too coarse")
    read_and_check("cylinder", out, particles, bonds, faceted)
    if FAILURES:
        sys.exit(1)
    print("generate_vtk_test: pass")


if __name__ == "__main__":
    main()
