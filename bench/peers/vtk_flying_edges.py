#!/usr/bin/python3
"""vtk_flying_edges.py SCENE_DIR NAME [THREADS]: VTK's vtkFlyingEdges3D at iso 0.5 on the dense occupancy
that gv-hull carved (SCENE_DIR/occupancy.npy, float32 z×y×x, from reconstruction_bench carve), without
normals, gradients or scalars, as gv's Marching Cubes makes none. VTK counts a voxel of value v inside
when v >= iso, gv when v > iso, and gv-hull's occupancy holds many voxels of exactly 0.5: VTK is given the
next float above 0.5, so that both mesh the same voxels (the same triangle count). Rows
"name<TAB>value<TAB>unit" on stdout: the best wall time of three runs with its CPU time, and the
triangles."""
import json
import resource
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support


def cpu_seconds():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime


def main():
    scene_dir, name = sys.argv[1], sys.argv[2]
    threads = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    scene = json.load(open(f"{scene_dir}/scene.json"))
    occupancy = np.load(f"{scene_dir}/occupancy.npy")
    vtk.vtkSMPTools.Initialize(threads)
    image = vtk.vtkImageData()
    image.SetDimensions(*scene["dims"])
    image.SetSpacing(scene["voxel"], scene["voxel"], scene["voxel"])
    image.SetOrigin(*scene["origin"])
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(occupancy.ravel(), deep=True,
                                                               array_type=vtk.VTK_FLOAT))
    best = (float("inf"), 0.0, 0)
    for _ in range(3):
        surface = vtk.vtkFlyingEdges3D()
        surface.SetInputData(image)
        surface.SetValue(0, float(np.nextafter(np.float32(0.5), np.float32(1))))
        surface.ComputeNormalsOff()
        surface.ComputeGradientsOff()
        surface.ComputeScalarsOff()
        wall, cpu = time.perf_counter(), cpu_seconds()
        surface.Update()
        wall, cpu = time.perf_counter() - wall, cpu_seconds() - cpu
        if wall < best[0]:
            best = (wall, cpu, surface.GetOutput().GetNumberOfPolys())
    print(f"{name}/vtk_flying_edges_wall\t{best[0]:.6g}\ts")
    print(f"{name}/vtk_flying_edges_cpu\t{best[1]:.6g}\ts")
    print(f"{name}/vtk_triangles\t{best[2]}\t")
    print(f"{name}/vtk_smp_backend\t{vtk.vtkSMPTools.GetBackend()}\t")


if __name__ == "__main__":
    main()
