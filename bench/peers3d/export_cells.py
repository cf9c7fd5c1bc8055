#!/usr/bin/python3
"""Export polycrack's voro++ cells (DIR/specimen.vtu of `polycrack generate`) to the 3D peers.

usage: export_cells.py SPECIMEN.vtu OUTDIR [--rounding 0.01] [--gap 0]

Writes into OUTDIR:
  cells.json   every cell's vertices (world, m), faces (outward, counter-clockwise), centroid,
               volume, mass and inertia about the centroid, and the run's parameters (below):
               the input of yade_polyhedra.py.
  cells.data   the same cells as a LAMMPS data file for atom_style body rounded/polyhedron, in
               the lj units of in.polyhedra (length 1 mm, mass 1 g, time 1 ms: force 1 N); faces
               split into triangles and quads (the version's limit: 4 vertices a face); each
               cell's faces moved inward by (rounding + gap / 2) x a (a the lattice cell) and
               the cell rounded by a sphere of radius rounding x a: with gap 0 the rounded cells
               touch as the cells do, with gap > 0 two neighbours start gap x a apart.
  cells.lmp    LAMMPS variables of the run (stiffness, damping, time step, strain rate, Nmax).

Parameters, those of examples/cube3d.toml (docs/config.md): density 2400 kg/m^3, contact modulus
k = 4.375e9 Pa, loading velocity 1 m/s of the upper platen along y on a 0.1 m cube. polycrack's
contact law F_n = k V / l (docs/model.md section 12, l = r_i + r_j, r = (3 V_cell / 4 pi)^(1/3))
is YADE's volumetric law F_n = k_n V with k_n = k / l at the mean l. LAMMPS's law is a spring
per contact point, F = k_n delta: k_n is set to the pressed face's stiffness k A / l at the mean
shared face area A (the face of a pair is met by several points, so LAMMPS's pair is stiffer by
about their number).

The time step of a contact-only packing at this stiffness: section 6's bound restricted to the
translation rows of the normal springs, omega_i^2 = 2 sum_faces (k A_f / l_f) / m_i, and
dt = 0.5 x 2 / max omega (cube3d's time_step_safety 0.5). polycrack's own dt also counts its bonds
(E_b = 1.75e10 Pa, four times k, and their shear and rotation rows), hence it is smaller.
"""
import json, math, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

DENSITY = 2400.0        # kg/m^3
CONTACT_MODULUS = 4.375e9  # Pa, material.contact_stiffness
VELOCITY = 1.0          # m/s, loading.velocity
SAFETY = 0.5            # run.time_step_safety of cube3d
GAMMA = 1.0e5           # 1/s, material.normal_damping


def read_cells(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
    cells = []
    for c in range(g.GetNumberOfCells()):
        cell = g.GetCell(c)
        faces = []
        for f in range(cell.GetNumberOfFaces()):
            face = cell.GetFace(f)
            faces.append([face.GetPointId(k) for k in range(face.GetNumberOfPoints())])
        used = sorted({p for f in faces for p in f})
        local = {p: i for i, p in enumerate(used)}
        cells.append({"global": used, "verts": pts[used], "faces": [[local[p] for p in f] for f in faces]})
    return cells


def mass_properties(verts, faces):
    """Volume, centroid and the second moment C = int x x^T dV about the centroid (tetrahedra from
    an interior point to each face's fan; C of a tetrahedron (0, a, b, c): det/120 (J S J^T),
    S = [[2,1,1],[1,2,1],[1,1,2]], J = [a b c])."""
    o = verts.mean(axis=0)
    S = np.array([[2.0, 1, 1], [1, 2, 1], [1, 1, 2]])
    vol, mom, cov = 0.0, np.zeros(3), np.zeros((3, 3))
    for f in faces:
        for k in range(1, len(f) - 1):
            J = np.column_stack([verts[f[0]] - o, verts[f[k]] - o, verts[f[k + 1]] - o])
            d = np.linalg.det(J)
            vol += d / 6.0
            mom += d / 24.0 * J.sum(axis=1)
            cov += d / 120.0 * J @ S @ J.T
    cen = mom / vol
    cov_c = cov - vol * np.outer(cen, cen)   # parallel axes to the centroid
    return vol, cen + o, cov_c


def area_vector(p):
    """Twice the vector area of the planar polygon p (Newell: sum p_k x p_k+1)."""
    n = np.zeros(3)
    for k in range(len(p)):
        n += np.cross(p[k], p[(k + 1) % len(p)])
    return n


def orient_outward(verts, faces, centroid):
    return [f if np.dot(area_vector(verts[f]), verts[f].mean(axis=0) - centroid) > 0 else f[::-1]
            for f in faces]


def face_area(p):
    return 0.5 * np.linalg.norm(area_vector(p))


def split_face(f):
    """A convex face as a fan of quads and triangles of at most 4 vertices (LAMMPS's limit)."""
    parts, k = [], 1
    while k < len(f) - 1:
        if k + 2 < len(f):
            parts.append([f[0], f[k], f[k + 1], f[k + 2]])
            k += 2
        else:
            parts.append([f[0], f[k], f[k + 1]])
            k += 1
    return parts


def offset_cell(rel, faces, d):
    """The cell (vertices rel to its centroid) with every face plane moved inward by d: the
    intersection of the half-spaces n . x <= h - d (scipy's Qhull), its faces the hull's
    coplanar triangles merged, each ordered counter-clockwise seen from outside. None where the
    centroid is not inside the offset cell (d above its inradius)."""
    from scipy.spatial import ConvexHull, HalfspaceIntersection
    hs = []
    for f in faces:
        p = rel[f]
        n = area_vector(p)
        n /= np.linalg.norm(n)
        h = float(np.dot(n, p.mean(axis=0)))
        if h - d <= 0:
            return None
        hs.append(np.append(n, -(h - d)))
    verts = HalfspaceIntersection(np.array(hs), np.zeros(3)).intersections
    hull = ConvexHull(verts)
    verts = verts[hull.vertices]
    hull = ConvexHull(verts)
    groups = {}
    for simplex, eq in zip(hull.simplices, hull.equations):
        key = tuple(np.round(eq[:3], 6))
        groups.setdefault(key, set()).update(simplex.tolist())
    out = []
    for key, ids in groups.items():
        ids = list(ids)
        n = np.array(key)
        c = verts[ids].mean(axis=0)
        u = verts[ids[0]] - c
        u /= np.linalg.norm(u)
        w = np.cross(n, u)
        ang = [math.atan2(np.dot(verts[i] - c, w), np.dot(verts[i] - c, u)) for i in ids]
        out.append([i for _, i in sorted(zip(ang, ids))])
    return verts, out


def pack_lines(tokens, width=200):
    """read_data reads a body in at most 32 lines (MAXBODY) of at most 256 characters."""
    lines, cur = [], ""
    for t in tokens:
        if cur and len(cur) + 1 + len(t) > width:
            lines.append(cur)
            cur = t
        else:
            cur = f"{cur} {t}" if cur else t
    lines.append(cur)
    return lines


def main():
    args = sys.argv[1:]
    opts = {"--rounding": 0.01, "--gap": 0.0}
    for key in opts:
        if key in args:
            i = args.index(key)
            opts[key] = float(args[i + 1])
            del args[i:i + 2]
    rounding, gap = opts["--rounding"], opts["--gap"]
    src, outdir = args
    cells = read_cells(src)
    n = len(cells)
    for c in cells:
        vol, cen, cov = mass_properties(c["verts"], c["faces"])
        c["faces"] = orient_outward(c["verts"], c["faces"], cen)
        vol, cen, cov = mass_properties(c["verts"], c["faces"])
        c["volume"], c["centroid"] = vol, cen
        c["mass"] = DENSITY * vol
        c["inertia"] = DENSITY * (np.trace(cov) * np.eye(3) - cov)
        c["radius"] = (3.0 * vol / (4.0 * math.pi)) ** (1.0 / 3.0)
    lo = np.min([c["verts"].min(axis=0) for c in cells], axis=0)
    hi = np.max([c["verts"].max(axis=0) for c in cells], axis=0)
    # shared faces: the same set of global point ids in two cells
    owner = {}
    shared = []
    for i, c in enumerate(cells):
        for f in c["faces"]:
            key = frozenset(c["global"][v] for v in f)
            if key in owner:
                j = owner[key]
                shared.append((j, i, face_area(c["verts"][f])))
            else:
                owner[key] = i
    stiff = np.zeros(n)
    ls, areas = [], []
    for i, j, a in shared:
        l = cells[i]["radius"] + cells[j]["radius"]
        ls.append(l)
        areas.append(a)
        stiff[i] += CONTACT_MODULUS * a / l
        stiff[j] += CONTACT_MODULUS * a / l
    omega2 = np.array([2.0 * stiff[i] / cells[i]["mass"] for i in range(n)])
    dt = SAFETY * 2.0 / math.sqrt(omega2.max())
    l_mean, a_mean = float(np.mean(ls)), float(np.mean(areas))
    a_cell = float(np.cbrt(np.prod(hi - lo) / n))   # lattice cell size
    m_mean = float(np.mean([c["mass"] for c in cells]))
    params = {
        "cells": n, "box_lo": lo.tolist(), "box_hi": hi.tolist(), "particle_size": a_cell,
        "density": DENSITY, "contact_modulus": CONTACT_MODULUS, "velocity": VELOCITY,
        "shared_faces": len(shared), "mean_l": l_mean, "mean_face_area": a_mean,
        "yade_kn": CONTACT_MODULUS / l_mean,                  # N/m^3, F_n = k_n V
        "face_stiffness": CONTACT_MODULUS * a_mean / l_mean,  # N/m, k A / l
        "damping_coefficient": m_mean / 2.0 * GAMMA,          # N s/m, m_red gamma_n
        "dt_contact_bound": dt,
    }
    doc = {"params": params, "cells": [
        {"vertices": c["verts"].tolist(), "faces": c["faces"], "centroid": c["centroid"].tolist(),
         "volume": c["volume"], "mass": c["mass"]} for c in cells]}
    with open(f"{outdir}/cells.json", "w") as fh:
        json.dump(doc, fh)

    # LAMMPS, lj units: length mm, mass g, time ms (force N, stiffness N/mm = 1e3 N/m)
    L, M = 1e3, 1e3
    rr = rounding * a_cell                 # rounded radius, m
    scaled = 0
    nmax, max_lines, atoms, bodies = 0, 0, [], []
    for i, c in enumerate(cells):
        cen = c["centroid"]
        rel = c["verts"] - cen
        faces = c["faces"]
        cut = offset_cell(rel, faces, rr + 0.5 * gap * a_cell)
        if cut is None:
            scaled += 1
            rel = rel * (1.0 - 2.0 * rounding - gap)
        else:
            rel, faces = cut
        rel = rel * L
        edges = sorted({tuple(sorted((f[k], f[(k + 1) % len(f)]))) for f in faces for k in range(len(f))})
        quads = [p for f in faces for p in split_face(f)]
        nmax = max(nmax, len(rel), len(edges), len(quads))
        I = c["inertia"] * M * L * L
        atoms.append(f"{i + 1} 1 1 {c['mass'] * M:.9g} {cen[0] * L:.9g} {cen[1] * L:.9g} {cen[2] * L:.9g}")
        nd = 6 + 3 * len(rel) + 2 * len(edges) + 4 * len(quads) + 1
        tokens = [f"{I[0, 0]:.9g}", f"{I[1, 1]:.9g}", f"{I[2, 2]:.9g}", f"{I[0, 1]:.9g}", f"{I[0, 2]:.9g}", f"{I[1, 2]:.9g}"]
        tokens += [f"{x:.9g}" for x in rel.ravel()]
        tokens += [str(e) for edge in edges for e in edge]
        tokens += [str(v) for q in quads for v in q + [-1] * (4 - len(q))]
        tokens.append(f"{2.0 * rr * L:.9g}")
        lines = pack_lines(tokens)
        max_lines = max(max_lines, len(lines) + 2)
        bodies.append("\n".join([f"{i + 1} 3 {nd}", f"{len(rel)} {len(edges)} {len(quads)}"] + lines))
    with open(f"{outdir}/cells.data", "w") as fh:
        fh.write(f"polycrack voro++ cells, {n} bodies rounded/polyhedron (mm, g, ms)\n\n")
        fh.write(f"{n} atoms\n{n} bodies\n1 atom types\n\n")
        for k, ax in enumerate("xyz"):
            fh.write(f"{lo[k] * L:.9g} {hi[k] * L:.9g} {ax}lo {ax}hi\n")
        fh.write("\nAtoms\n\n" + "\n".join(atoms) + "\n\nBodies\n\n" + "\n".join(bodies) + "\n")
    with open(f"{outdir}/cells.lmp", "w") as fh:
        fh.write(f"variable nmax equal {nmax}\n")
        fh.write(f"variable k_n equal {params['face_stiffness'] / 1e3:.9g}\n")      # N/mm
        fh.write(f"variable c_n equal {params['damping_coefficient']:.9g}\n")       # N ms/mm = N s/m
        fh.write(f"variable dt equal {dt * 1e3:.9g}\n")                             # ms
        fh.write(f"variable erate equal {-VELOCITY / (hi[1] - lo[1]) / 1e3:.9g}\n")  # 1/ms
        fh.write(f"variable cut_inner equal {2.0 * rr * L:.9g}\n")                  # mm
        fh.write(f"variable skin equal {0.1 * a_cell * L:.9g}\n")                   # mm
    nv = np.mean([len(c["verts"]) for c in cells])
    nf = np.mean([len(c["faces"]) for c in cells])
    print(f"{n} cells, {nv:.1f} vertices and {nf:.1f} faces a cell; {len(shared)} shared faces; "
          f"LAMMPS: at most {nmax} vertices/edges/faces a body after the split, {max_lines} lines, "
          f"{scaled} cells scaled instead of offset; "
          f"dt (contact bound) = {dt:.4g} s; k/l = {params['yade_kn']:.4g} N/m^3, "
          f"k A/l = {params['face_stiffness']:.4g} N/m")


if __name__ == "__main__":
    main()
