#!/usr/bin/python3
"""open3d_carve.py SCENE_DIR NAME: Open3D's VoxelGrid.carve_silhouette on the grid that gv-hull carved
(SCENE_DIR/scene.json from reconstruction_bench carve: the same origin, voxel size and voxel count, the
same cameras and masks). Rows "name<TAB>value<TAB>unit" on stdout: wall and CPU seconds of making the
dense grid and, apart, of the carving (masks read beforehand), the voxels it started from and those it
kept. Open3D keeps a voxel unless all eight of its corners project outside a mask, so it keeps more
than gv-hull, which tests voxel centres."""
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

    wall, cpu = time.perf_counter(), cpu_seconds()
    grid = o3d.geometry.VoxelGrid.create_dense(corner, [0.0, 0.0, 0.0], voxel, dims[0] * voxel,
                                               dims[1] * voxel, dims[2] * voxel)
    print(f"{name}/open3d_create_wall\t{time.perf_counter() - wall:.6g}\ts")
    print(f"{name}/open3d_create_cpu\t{cpu_seconds() - cpu:.6g}\ts")
    voxels = len(grid.get_voxels())
    wall, cpu = time.perf_counter(), cpu_seconds()
    for image, param in views:
        grid.carve_silhouette(image, param, keep_voxels_outside_image=False)
    print(f"{name}/open3d_carve_wall\t{time.perf_counter() - wall:.6g}\ts")
    print(f"{name}/open3d_carve_cpu\t{cpu_seconds() - cpu:.6g}\ts")
    print(f"{name}/open3d_voxels\t{voxels}\t")
    print(f"{name}/open3d_kept\t{len(grid.get_voxels())}\t")


if __name__ == "__main__":
    main()
