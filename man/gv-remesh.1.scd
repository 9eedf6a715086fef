gv-remesh(1)

# NAME

gv-remesh - resample a spherically parameterized mesh into an octahedral geometry image

# SYNOPSIS

*gv-remesh* [_options_] _SPHERE.ply_ *-o* _FRAME.exr_ [*--ply* _SURFACE.ply_] [*--capture* _DIR_ *--motion* _M_ *--frame* _F_]

# DESCRIPTION

*gv-remesh* takes a closed genus-0 mesh carrying its spherical embedding (the "sphere" vertex property
that *gv-sphmap*(1) writes) and resamples it onto the regular 1-to-4 subdivided octahedron, unfolded into
an N×N geometry image in the octahedral layout of Praun & Hoppe: one pole at the centre, the other at the
four corners, the equator on the inner diamond (Starck, Miller & Hilton, "Video-Based Character
Animation", Sec. 3.3).

The grid's vertices are first relaxed towards a target sampling density on the sphere (the paper's
Eq. 3, after Zhou et al.): each iteration moves a vertex towards the mean of its neighbours weighted by
the ratio of the target density to the grid's. The relaxation runs coarse to fine: the 5×5 octahedron is
relaxed, subdivided 1-to-4 at its edge midpoints, relaxed again, and so on up to the image's grid, so
that samples travel across the whole sphere in a few iterations a level. Even with a uniform target this
matters: the regular octahedral grid is about five times denser near the octahedron's vertices than at
its faces' centres. Each pixel's direction is then located in the spherical mesh through a grid over the cube
map of directions, and the position, normal and vertex colour are interpolated barycentrically in the
triangle that holds it. Border pixels that stand for the same point of the sphere (G[0][k] = G[0][N-1-k]
and likewise on each side; the four corners) are computed once and hold identical values.

Size 255 is the paper's, which fits a 256×256 texture: the 257×257 grid is relaxed, its directions are
carried onto the 255×255 grid (linear in the 257 grid's triangles), and that grid, an octahedral grid
itself, is relaxed once more on its own vertices; every pixel then takes its position on the mesh itself,
not from the 257 image, and the fit below runs on the 255 grid directly.

The positions are then fitted to the mesh, beyond the paper's sampling. A sampled pixel lies on the
mesh, so the image's piecewise-linear surface cuts a chord inside every convex bend and misses the detail
between pixels. The fit samples the mesh densely (its vertices and points spread over its faces by area,
*--fit-samples* per pixel), locates each sample's sphere point in the image's own triangulation on the
sphere, and moves the pixels to minimise the squared distance between every sample and the image's
point at the same place of the sphere, plus a small membrane term (*--fit-lambda*) on the displacement
from the sampled positions, so that pixels few samples see stay put. It is solved by conjugate
gradients; mirrored border pixels are one unknown, so the border identities stay exact. Where the solve
turns an image triangle over (slivers where the map squeezes the surface), its corners are moved back
towards their sampled positions until none is. Normals and colours stay those of the pixel's point of
the mesh. *--no-fit* gives the paper's sampled image. Measured with *gv-diff*(1) (symmetric RMS as PSNR
over the bounding-box diagonal) on gv-sphmap's maps of a marching-cubes person at 255×255 and the
closed Stanford bunny at 257×257: 89.7 and 81.8 dB fitted, 87.1 and 79.5 dB sampled (90.3, 82.3 and
87.3, 81.7 dB at 4 million points a side), where Hoppe's SphereSample images of the same meshes reach
82.5 and 77.2 dB (82.8 and 79.5 dB).

# OPTIONS

*-o, --output* _FILE_
	The geometry image, OpenEXR: P.X P.Y P.Z float, N.X N.Y N.Z half, R G B half when the mesh has
	vertex colours, and M.X M.Y M.Z float when it has the "material" property (the rest-pose
	coordinates of *gv-synth*(1)'s truth meshes, interpolated like the colours), so that a match
	between two images can be judged point by point.

*--ply* _FILE_
	Also write the image's surface as a binary PLY mesh: one vertex per point of the sphere (mirrored
	border pixels merged) and the file's triangulation, so that *gv-diff*(1) can measure it against the
	input mesh.

*--size* _N_
	The image size: 2^k+1 from 3 to 4097, or 255. Default 257.

*--relax-iterations* _K_
	Iterations of the density-weighted Laplacian (Eq. 3) at each level of the coarse-to-fine schedule.
	Default 10. 0 keeps the regular octahedron.

*--relax-step* _F_
	The fraction of each Laplacian step taken, in [0, 1]. Default 0.5.

*--density-power* _P_
	The target density D_0 is the mesh's own (Eq. 1 at its vertices, interpolated on the sphere) raised
	to the power P, in [0, 1]: 1 is the paper's target, 0 (the default) a uniform density on the sphere.
	An isotropic density cannot undo a map's anisotropy: where a map squeezes the surface in one
	direction only (between the legs, under the arms), drawing samples in by density stretches the
	grid's triangles across the gap and the image's surface leaves the mesh there. On gv-sphmap's maps,
	which aim at a uniform density already, 0 measures best; on stretch-optimised maps 0.25 to 0.5 do.

*--no-fit*
	Keep every pixel's position the mesh's point at its direction (the paper's sampling) instead of
	fitting the positions to the mesh by least squares.

*--fit-lambda* _L_
	The weight of the fit's membrane term, relative to the mesh's area per pixel; larger keeps the
	pixels nearer their sampled positions; greater than 0 (pixels that no sample sees have no other
	equation). Default 0.2.

*--fit-samples* _S_
	The points the fit spreads over the mesh's faces, per pixel, besides the mesh's vertices (every face
	has at least one). Default 2.

*--capture* _DIR_
	Colour each pixel from the cameras of this capture tree (*--motion* and *--frame* name the images):
	the cosine-weighted blend of the cameras that see the pixel, the image's own surface as the occluder.
	Pixels no camera saw are filled by multiresolution blending (Burt & Adelson) on the image, padded
	across the border by the octahedral half-turn.

*--motion* _NAME_
	With *--capture*, the motion.

*--frame* _F_
	With *--capture*, the frame number.

*--exclude-camera* _NAME_
	With *--capture*, leave this camera out of the colouring, so that its image can judge the result.

*--material-from* _TRUTH.ply_
	Give the image of a reconstructed surface the material coordinates of the frame's true surface
	(*gv-synth*(1)'s _truth/MOTION/FRAME.ply_): each pixel takes the coordinate of the nearest point of
	the truth, interpolated in its triangle, and its distance from it in the channel M.distance. Pixels
	farther than 2 cm, the phantoms of the hull that no true point explains, are counted apart
	(material_far_pixels in *--stats*, a note with *-v*); judge a match on the others.

*-q, --quiet*, *-v, --verbose*, *--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	As for every gv tool. *--stats* writes the timings (read, index, relax, resample, fit, write) and
	the fit's figures (samples, CG iterations, triangles the solve turned over, vertices moved back) as
	JSON. The
	output does not depend on *--threads*.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing or malformed mesh, a mesh without the "sphere" property, or one whose sphere
	property is not an embedding. One line "gv-remesh: FILE: reason" on stderr and no output left behind.

*2*
	Bad usage: an unknown option, a size that is neither 2^k+1 nor 255, no output named.

# EXAMPLES

	gv-sphmap mesh.ply -o sphere.ply++
gv-remesh sphere.ply -o frame.exr

	gv-remesh --size 255 sphere.ply -o frame.exr --ply surface.ply++
gv-diff mesh.ply surface.ply

# SEE ALSO

*gv-sphmap*(1), *gv-diff*(1), *gv-video*(1), *gv-info*(1)
