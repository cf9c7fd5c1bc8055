# YADE's Polyhedra (Elias 2014: overlap volume by CGAL, F_n = k_n V) on polycrack's voro++ cells,
# pressed between two walls as examples/cube3d.toml: the upper wall (y = top) moves down at the
# loading velocity, the lower one is fixed, the sides are free. Input: cells.json of
# export_cells.py. Times STEPS steps after WARM steps and prints one line:
#   yade_polyhedra cells=N threads=T steps=S dt=DT loop_s=W particle_steps_per_s=R contacts=C
# usage: yade -n -x [-jT] yade_polyhedra.py CELLS.json STEPS [WARM]
import json, sys, time
from yade import *
from yade import polyhedra_utils

path, steps = sys.argv[1], int(sys.argv[2])
warm = int(sys.argv[3]) if len(sys.argv) > 3 else 20
doc = json.load(open(path))
par = doc["params"]
lo, hi = par["box_lo"], par["box_hi"]
# Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys: k_n = 1 / (1/young_1 + 1/young_2) [N/m^3], so
# young = 2 k / l gives the pair k / l, polycrack's volumetric stiffness at the mean l.
young = 2.0 * par["yade_kn"]
mat = PolyhedraMat(young=young, poisson=1.0, density=par["density"], frictionAngle=0.3)
O.materials.append(mat)
for c in doc["cells"]:
    O.bodies.append(polyhedra_utils.polyhedra(mat, v=[Vector3(*p) for p in c["vertices"]]))
bottom = O.bodies.append(utils.wall(lo[1], axis=1, sense=1, material=mat))
top = O.bodies.append(utils.wall(hi[1], axis=1, sense=-1, material=mat))
O.bodies[top].state.vel = Vector3(0, -par["velocity"], 0)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()], verletDist=0.1 * par["particle_size"]),
    InteractionLoop(
        [Ig2_Polyhedra_Polyhedra_PolyhedraGeom(), Ig2_Wall_Polyhedra_PolyhedraGeom()],
        [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
        [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
    NewtonIntegrator(damping=0.2),
]
O.dt = par["dt_contact_bound"]
O.run(warm, True)
t0 = time.time()
O.run(steps, True)
loop = time.time() - t0
n = len(doc["cells"])
real = sum(1 for i in O.interactions if i.isReal)
print(f"yade_polyhedra cells={n} threads={O.numThreads} steps={steps} dt={O.dt:.4g} "
      f"loop_s={loop:.4f} particle_steps_per_s={steps * n / loop:.6g} contacts={real}", flush=True)
O.exitNoBacktrace() if hasattr(O, "exitNoBacktrace") else None
