"""scripts/crack_orientation3d.py against closed forms: Newell's normal and area of planar polygons
and the area-weighted statistics of their orientation to the load axis y (1e-12)."""
import importlib.util
import math
import os

import numpy as np

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "crack_orientation3d.py")
spec = importlib.util.spec_from_file_location("crack_orientation3d", SCRIPT)
orientation = importlib.util.module_from_spec(spec)
spec.loader.exec_module(orientation)


def test_polygons_and_their_angles_to_the_load_axis():
    t = math.radians(40.0)
    points = np.array([
        # a 2 x 1 rectangle in the x-y plane (normal z: a plane containing the load axis, angle 0)
        [0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0],
        # a unit square in the x-z plane (normal y: across the load axis, angle 90)
        [0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 0, 0],
        # a unit square tilted by 40 degrees about x from the x-y plane: normal (0, -sin 40, cos 40)
        [0, 0, 0], [1, 0, 0], [1, math.cos(t), math.sin(t)], [0, math.cos(t), math.sin(t)],
    ], dtype=float)
    connectivity = np.arange(12)
    offsets = np.array([4, 8, 12])
    normals, areas = orientation.polygon_normals_and_areas(points, connectivity, offsets)
    assert np.allclose(areas, [2.0, 1.0, 1.0], atol=1e-12)
    assert np.allclose(normals[0], [0, 0, 1], atol=1e-12)
    assert np.allclose(np.abs(normals[1]), [0, 1, 0], atol=1e-12)
    assert np.allclose(np.abs(normals[2]), [0, math.sin(t), math.cos(t)], atol=1e-12)
    steep, mean_angle = orientation.statistics(normals, areas)
    # |n_y| = 0, 1, sin 40 = 0.64: the share with |n_y| < 0.5 is the rectangle's area alone, the
    # mean angle (2 * 0 + 90 + 40) / 4
    assert abs(steep - 2.0 / 4.0) < 1e-12
    assert abs(mean_angle - 32.5) < 1e-9
