#!/usr/bin/python3
"""The orientation of the broken faces of a 3D run against the load axis (docs/validation.md,
"The 3D cube").

usage: /usr/bin/python3 scripts/crack_orientation3d.py RUN_DIR [RUN_DIR ...]

Reads the last frame's broken faces (RUN_DIR/vtk/broken_faces_NNNNNN.vtp, the polygons of the
broken bonds' faces moved with their first cell) and prints, per run, the area-weighted share of
the broken face area whose plane lies within 30 degrees of the load axis y (|n_y| < sin 30 deg =
0.5: the steep faces of splitting parallel to the load) and the area-weighted mean angle between
the face planes and the load axis, asin |n_y| (0: a plane containing the load axis, 90: a plane
across it). A lattice whose faces broke regardless of their orientation gives the share of its
intact faces (printed as `lattice`, from the first frame's particles: every face of every cell,
each shared face counted from both sides), so the excess over it is the preference of the cracks.
Splitting parallel to the load (greased platens) raises the steep share above the lattice's; the
cones of dry platens hold it near or below. Units: degrees, m^2.
"""
import math
import sys
from pathlib import Path

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy
import vtk


def polygon_normals_and_areas(points, connectivity, offsets):
    """Newell's vector area of each polygon: (unit normal, area)."""
    normals, areas = [], []
    begin = 0
    for end in offsets:
        loop = points[connectivity[begin:end]]
        twice = np.cross(loop, np.roll(loop, -1, axis=0)).sum(axis=0)
        area = 0.5 * np.linalg.norm(twice)
        if area > 0.0:
            normals.append(twice / (2.0 * area))
            areas.append(area)
        begin = end
    return np.array(normals).reshape(-1, 3), np.array(areas)


def broken_faces(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()) if data.GetNumberOfPoints() else np.zeros((0, 3))
    polys = data.GetPolys()
    connectivity = vtk_to_numpy(polys.GetConnectivityArray())
    offsets = vtk_to_numpy(polys.GetOffsetsArray())[1:]
    return polygon_normals_and_areas(points, connectivity, offsets)


def lattice_faces(path):
    """Every face of every cell of a particles frame (VTK polyhedra): normals and areas."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    normals, areas = [], []
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        for f in range(cell.GetNumberOfFaces()):
            face = cell.GetFace(f)
            ids = [face.GetPointId(k) for k in range(face.GetNumberOfPoints())]
            loop = np.array([grid.GetPoint(i) for i in ids])
            twice = np.cross(loop, np.roll(loop, -1, axis=0)).sum(axis=0)
            area = 0.5 * np.linalg.norm(twice)
            if area > 0.0:
                normals.append(twice / (2.0 * area))
                areas.append(area)
    return np.array(normals).reshape(-1, 3), np.array(areas)


def statistics(normals, areas):
    ny = np.abs(normals[:, 1])
    steep = areas[ny < 0.5].sum() / areas.sum()
    mean_angle = float(np.degrees(np.sum(areas * np.arcsin(np.clip(ny, 0.0, 1.0))) / areas.sum()))
    return steep, mean_angle


def main(argv):
    if len(argv) < 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    print("run,broken_faces,broken_area_m2,steep_share,mean_angle_deg,lattice_steep_share,lattice_mean_angle_deg")
    for name in argv[1:]:
        vtk_dir = Path(name) / "vtk"
        faces = sorted(vtk_dir.glob("broken_faces_*.vtp"))
        particles = sorted(vtk_dir.glob("particles_*.vtu"))
        if not faces or not particles:
            print(f"{name}: no vtk/broken_faces_*.vtp or particles_*.vtu (output.vtk_every > 0?)", file=sys.stderr)
            return 1
        normals, areas = broken_faces(faces[-1])
        if len(areas) == 0:
            print(f"{name},0,0,,,,")
            continue
        steep, angle = statistics(normals, areas)
        lattice_steep, lattice_angle = statistics(*lattice_faces(particles[0]))
        print(f"{name},{len(areas)},{areas.sum():.6g},{steep:.3f},{angle:.1f},{lattice_steep:.3f},{lattice_angle:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
