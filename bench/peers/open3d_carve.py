#!/usr/bin/python3
"""open3d_carve.py SCENE_DIR NAME: Open3D's VoxelGrid.carve_silhouette on the grid that gv-hull carved
(SCENE_DIR/scene.json from reconstruction_bench carve: the same origin, voxel size and voxel count, the
same cameras and masks). Rows "name<TAB>value<TAB>unit" on stdout: wall and CPU seconds of making the
dense grid and, apart, of the carving (masks read and decoded beforehand; Open3D carves on one thread),
the quickest of three runs, the voxels it started from and those it kept. Open3D keeps a voxel unless
all eight of its corners project outside a mask, so it keeps more than gv-hull, which tests voxel
centres."""
import json
import resource
import sys
import time

import numpy as np
import open3d as o3d


def cpu_seconds():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime


def main():
    scene_dir, name = sys.argv[1], sys.argv[2]
    scene = json.load(open(f"{scene_dir}/scene.json"))
    voxel = scene["voxel"]
    dims = scene["dims"]
    # gv's origin is voxel (0,0,0)'s centre; Open3D's is the grid's corner.
    corner = np.array(scene["origin"]) - 0.5 * voxel
    views = []
    for cam in scene["cameras"]:
        param = o3d.camera.PinholeCameraParameters()
        fx, fy, cx, cy = cam["K"]
        param.intrinsic = o3d.camera.PinholeCameraIntrinsic(cam["width"], cam["height"], fx, fy, cx, cy)
        extrinsic = np.eye(4)
        extrinsic[:3, :3] = np.array(cam["R"]).reshape(3, 3)
        extrinsic[:3, 3] = cam["t"]
        param.extrinsic = extrinsic
        mask = np.asarray(o3d.io.read_image(cam["mask"]), dtype=np.float32)
        views.append((o3d.geometry.Image((mask >= 128).astype(np.float32)), param))

    # The quickest of three runs, as gv's figure is; the dense grid is made anew for each carve.
    best = None
    for _ in range(3):
        wall, cpu = time.perf_counter(), cpu_seconds()
        grid = o3d.geometry.VoxelGrid.create_dense(corner, [0.0, 0.0, 0.0], voxel, dims[0] * voxel,
                                                   dims[1] * voxel, dims[2] * voxel)
        create = (time.perf_counter() - wall, cpu_seconds() - cpu)
        voxels = len(grid.get_voxels())
        wall, cpu = time.perf_counter(), cpu_seconds()
        for image, param in views:
            grid.carve_silhouette(image, param, keep_voxels_outside_image=False)
        carve = (time.perf_counter() - wall, cpu_seconds() - cpu)
        if best is None or carve[0] < best[1][0]:
            best = (create, carve, voxels, len(grid.get_voxels()))
    create, carve, voxels, kept = best
    print(f"{name}/open3d_create_dense_wall\t{create[0]:.6g}\ts")
    print(f"{name}/open3d_create_dense_cpu\t{create[1]:.6g}\ts")
    print(f"{name}/open3d_carve_masks_in_memory_wall\t{carve[0]:.6g}\ts")
    print(f"{name}/open3d_carve_masks_in_memory_cpu\t{carve[1]:.6g}\ts")
    print(f"{name}/open3d_voxels\t{voxels}\t")
    print(f"{name}/open3d_kept\t{kept}\t")


if __name__ == "__main__":
    main()
