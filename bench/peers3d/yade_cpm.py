# YADE's CPM concrete model (CpmMat, Law2_ScGeom_CpmPhys_Cpm: cohesive sphere contacts, the cheap
# contact reference) on a regular hexagonal sphere pack of about N spheres in the cube of
# examples/cube3d.toml (0.1 m), pressed between two walls as yade_polyhedra.py (upper wall at the
# loading velocity, 1 m/s). The cohesive links are made at the first step (interaction radius
# 1.5, then 1); dt = 0.5 PWaveTimeStep. Prints one line:
#   yade_cpm spheres=N threads=T steps=S dt=DT loop_s=W particle_steps_per_s=R contacts=C
# usage: yade -n -x [-jT] yade_cpm.py N STEPS [WARM]
import sys, time
from yade import *
from yade import pack

target, steps = int(sys.argv[1]), int(sys.argv[2])
warm = int(sys.argv[3]) if len(sys.argv) > 3 else 20
side, velocity = 0.1, 1.0
# the regular hexagonal pack clipped by the box fills about 0.53 of it (0.74 inside, less at
# the faces): N (4/3) pi r^3 = 0.53 side^3
radius = (0.53 * side ** 3 / target / (4.0 / 3.0 * 3.141592653589793)) ** (1.0 / 3.0)
concrete = O.materials.append(CpmMat(young=30e9, poisson=0.2, frictionAngle=0.5, density=2400,
                                     sigmaT=3.5e6, epsCrackOnset=1e-4, relDuctility=30))
steel = O.materials.append(FrictMat(young=200e9, poisson=0.3, frictionAngle=0.1, density=7800))
sp = pack.regularHexa(pack.inAlignedBox((0, 0, 0), (side, side, side)), radius=radius, gap=0,
                      material=concrete)
O.bodies.append(sp)
n = len(sp)
ymin = min(b.state.pos[1] - b.shape.radius for b in sp)
ymax = max(b.state.pos[1] + b.shape.radius for b in sp)
O.bodies.append(utils.wall(ymin, axis=1, sense=1, material=steel))
top = O.bodies.append(utils.wall(ymax, axis=1, sense=-1, material=steel))
O.bodies[top].state.vel = Vector3(0, -velocity, 0)
ig = Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=1.5)
bo = Bo1_Sphere_Aabb(aabbEnlargeFactor=1.5)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([bo, Bo1_Wall_Aabb()], verletDist=0.1 * radius),
    InteractionLoop(
        [ig, Ig2_Wall_Sphere_ScGeom()],
        [Ip2_CpmMat_CpmMat_CpmPhys(), Ip2_FrictMat_CpmMat_FrictPhys()],
        [Law2_ScGeom_CpmPhys_Cpm(), Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(damping=0.2),
]
O.dt = 0.5 * utils.PWaveTimeStep()
O.step()
ig.interactionDetectionFactor = 1.0
bo.aabbEnlargeFactor = 1.0
O.run(warm, True)
t0 = time.time()
O.run(steps, True)
loop = time.time() - t0
real = sum(1 for i in O.interactions if i.isReal)
print(f"yade_cpm spheres={n} threads={O.numThreads} steps={steps} dt={O.dt:.4g} "
      f"loop_s={loop:.4f} particle_steps_per_s={steps * n / loop:.6g} contacts={real}", flush=True)
