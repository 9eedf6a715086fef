# scripts/character.mk — builds a character's geometry videos from a capture tree (DESIGN.md §1).
#
#   make -f scripts/character.mk CAPTURE=DIR OUT=DIR [MOTIONS="walk jog"] [BIN=build/bin] -j2
#
# Per motion M and frame F (4 digits, as the capture names it):
#   CAPTURE/M/mask/<camera>/F.png   gv-key        the masks, in the capture tree where gv-hull reads them
#   OUT/M/F.hull.vdb                gv-hull       the visual hull
#   OUT/M/F.photo.vdb               gv-photohull  the photo hull (when BIN has gv-photohull)
#   OUT/M/F.ply                     gv-mc         the mesh (coloured from the cameras when gv-mc can)
#   OUT/M/F.sphere.ply              gv-sphmap     the mesh with its spherical embedding
#   OUT/M/F.exr                     gv-remesh     the geometry image, coloured from the cameras
# (a motion of masks alone, silhouettes without images, skips the key, the photo hull and the colour)
# and per motion OUT/M.avi (gv-video encode), the motion's geometry video; `make graph` joins the videos into
# OUT/clips.json (gv-graph: cycles, heel strikes, root motion and transitions found in the videos alone;
# ONE_SHOT names the one-shot moves, the kick by default) and blends it into OUT/graph.json, whose videos are
# OUT/graph/*.avi (gv-blend: each cycle cut and its loop blended, each transition's ends blended with the
# clips it joins, from matched frames). Every file is a real target
# with real prerequisites, so a changed image, mask or tool rebuilds only what depends on it, `make -j`
# runs frames in parallel, and every intermediate stays for inspection. `make -k` builds every frame it
# can when some fail; the motion of a failed frame gets no video.
#
# On a terminal, make shows one progress line (scripts/progress: each stage's files done of the total, the
# time, an estimate of what is left) instead of the commands; in a pipe or a log, the commands. GV_PROGRESS=0
# turns the line off. The tools show no progress of their own under make (several run at once).
#
# Knobs: THREADS (each tool's own threads, default 1 since make -j runs the frames in parallel),
# KEY_FLAGS, HULL_FLAGS, PHOTOHULL_FLAGS, MC_FLAGS, SPHMAP_FLAGS, REMESH_FLAGS, VIDEO_FLAGS, GRAPH_FLAGS,
# BLEND_FLAGS (BLEND_THREADS: gv-blend's threads, default 0 = every core, as it runs alone at the end).
SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DELETE_ON_ERROR:
.SUFFIXES:
MAKEFLAGS += --no-builtin-rules
.SECONDEXPANSION:

ifndef CAPTURE
$(error character.mk: CAPTURE=DIR (a capture tree with cameras.yaml) is required)
endif
ifndef OUT
$(error character.mk: OUT=DIR (where the character's files go) is required)
endif
ifeq ($(wildcard $(CAPTURE)/cameras.yaml),)
$(error character.mk: $(CAPTURE): no cameras.yaml, not a capture tree)
endif

BIN ?= $(dir $(lastword $(MAKEFILE_LIST)))../build/bin
empty :=
space := $(empty) $(empty)
comma := ,
THREADS ?= 1
KEY := $(BIN)/gv-key
HULL := $(BIN)/gv-hull
PHOTOHULL := $(wildcard $(BIN)/gv-photohull)
MC := $(BIN)/gv-mc
SPHMAP := $(BIN)/gv-sphmap
REMESH := $(BIN)/gv-remesh
VIDEO := $(BIN)/gv-video
GRAPH := $(BIN)/gv-graph
BLEND := $(BIN)/gv-blend
BLEND_THREADS ?= 0
$(foreach t,$(KEY) $(HULL) $(MC) $(SPHMAP) $(REMESH) $(VIDEO) $(GRAPH) $(BLEND),$(if $(wildcard $(t)),,$(error character.mk: $(t) is not built: build it or name its folder with BIN=DIR)))
# gv-mc colours its mesh from the cameras once it has --capture; the geometry image is coloured either way.
MC_COLOUR := $(if $(shell $(MC) --help 2> /dev/null | grep -e --capture),--capture $(CAPTURE))
RIG := $(CAPTURE)/cameras.yaml

# On a terminal, the build runs in a sub-make under scripts/progress, which draws the line; that sub-make
# (GV_PROGRESS=0, also the tools' own progress off), a pipe and make's dry and question runs build as usual.
GV_PROGRESS ?= 1
export GV_PROGRESS
PROGRESS := $(dir $(lastword $(MAKEFILE_LIST)))progress
run_flags := $(filter-out -%,$(firstword $(MAKEFLAGS)))
ifeq ($(GV_PROGRESS)$(findstring n,$(run_flags))$(findstring q,$(run_flags))$(shell [ -t 2 ] && echo terminal),1terminal)
$(or $(MAKECMDGOALS),all) &:
	+@$(PROGRESS) --run CAPTURE=$(CAPTURE) OUT=$(OUT) BIN=$(BIN) \
	  $(if $(filter command line,$(origin MOTIONS)),MOTIONS='$(MOTIONS)') $(MAKECMDGOALS)
.PHONY: $(or $(MAKECMDGOALS),all)
else

# A motion is a folder of camera folders; truth/ is gv-synth's ground truth, mask/ is gv-key's. A motion
# of masks alone (mask/<camera>/, silhouettes such as the MIT set's) has no key, no photo hull and no
# colour: those need the cameras' images.
MOTIONS ?= $(filter-out truth,$(foreach f,$(patsubst $(CAPTURE)/%,%,$(wildcard $(CAPTURE)/*/*/0000.png $(CAPTURE)/*/mask/*/0000.png)),$(firstword $(subst /, ,$(f)))))
override MOTIONS := $(sort $(MOTIONS))
cameras = $(filter-out mask,$(notdir $(patsubst %/,%,$(wildcard $(CAPTURE)/$(1)/*/))))
mask_cameras = $(or $(call cameras,$(1)),$(notdir $(patsubst %/,%,$(wildcard $(CAPTURE)/$(1)/mask/*/))))
frames = $(basename $(notdir $(wildcard $(CAPTURE)/$(1)/$(if $(call cameras,$(1)),,mask/)$(firstword $(call mask_cameras,$(1)))/*.png)))
$(foreach m,$(MOTIONS),$(if $(call frames,$(m)),,$(error character.mk: $(CAPTURE)/$(m): no camera images and no masks)))

# The stem of every per-frame target is M/F; $(call masks,M/F) and $(call images,M/F) are its files.
motion_of = $(patsubst %/,%,$(dir $(1)))
frame_of = $(notdir $(1))
masks = $(foreach c,$(call mask_cameras,$(call motion_of,$(1))),$(CAPTURE)/$(call motion_of,$(1))/mask/$(c)/$(call frame_of,$(1)).png)
images = $(foreach c,$(call cameras,$(call motion_of,$(1))),$(CAPTURE)/$(call motion_of,$(1))/$(c)/$(call frame_of,$(1)).png)
# The frame number the tools take: its name without the leading zeros that would read as octal.
strip_zeros = $(if $(and $(filter 0%,$(1)),$(filter-out 0,$(1))),$(call strip_zeros,$(patsubst 0%,%,$(1))),$(1))
number = $(call strip_zeros,$(call frame_of,$(1)))
# Which volume gv-mc meshes: the photo hull when there is gv-photohull and images, else the visual hull.
photo_of = $(and $(PHOTOHULL),$(call cameras,$(call motion_of,$(1))))
volume = $(OUT)/$(1).$(if $(call photo_of,$(1)),photo,hull).vdb

stems := $(foreach m,$(MOTIONS),$(addprefix $(m)/,$(call frames,$(m))))
hulls := $(stems:%=$(OUT)/%.hull.vdb)
photos := $(foreach s,$(stems),$(if $(call photo_of,$(s)),$(OUT)/$(s).photo.vdb))
meshes := $(stems:%=$(OUT)/%.ply)
spheres := $(stems:%=$(OUT)/%.sphere.ply)
images_out := $(stems:%=$(OUT)/%.exr)
videos := $(MOTIONS:%=$(OUT)/%.avi)
ONE_SHOT ?= $(filter kick,$(MOTIONS))

# Every file is named here, so none is an intermediate that make would delete.
all: $(videos) $(images_out) $(spheres) $(meshes) $(photos) $(hulls)
# One target per stage, for a look at one kind of file or for timing the stages one after the other.
masks: $(foreach s,$(stems),$(call masks,$(s)))
hulls: $(hulls)
photos: $(photos)
meshes: $(meshes)
spheres: $(spheres)
images: $(images_out)
videos: $(videos)
graph: $(OUT)/graph.json
.PHONY: all masks hulls photos meshes spheres images videos graph

# gv-key keys every camera of a frame in one run: the frame's masks are one grouped target.
define key_rule
$(call masks,$(1)) &: $(call images,$(1)) $(RIG) $(KEY)
	$(KEY) $(KEY_FLAGS) --threads $(THREADS) $(CAPTURE) --motion $(call motion_of,$(1)) --frame $(call number,$(1))
endef
$(foreach s,$(stems),$(if $(call images,$(s)),$(eval $(call key_rule,$(s)))))

$(OUT)/%.hull.vdb: $$(call masks,$$*) $(RIG) $(HULL)
	@mkdir -p $(@D)
	$(HULL) $(HULL_FLAGS) --threads $(THREADS) $(CAPTURE) --motion $(call motion_of,$*) --frame $(call number,$*) -o $@

$(OUT)/%.photo.vdb: $(OUT)/%.hull.vdb $$(call images,$$*) $$(call masks,$$*) $(RIG) $(PHOTOHULL)
	$(PHOTOHULL) $(PHOTOHULL_FLAGS) --threads $(THREADS) $(CAPTURE) $< --motion $(call motion_of,$*) --frame $(call number,$*) -o $@

$(OUT)/%.ply: $$(call volume,$$*) $(if $(MC_COLOUR),$$(call images,$$*) $(RIG)) $(MC)
	$(MC) $(MC_FLAGS) --threads $(THREADS) $< -o $@ $(if $(and $(MC_COLOUR),$(call images,$*)),$(MC_COLOUR) --motion $(call motion_of,$*) --frame $(call number,$*))

# gv-sphmap refuses a mesh that is not closed genus 0; the line after its own names the frame.
$(OUT)/%.sphere.ply: $(OUT)/%.ply $(SPHMAP)
	$(SPHMAP) $(SPHMAP_FLAGS) --threads $(THREADS) $< -o $@ || \
	  { echo "character.mk: $(call motion_of,$*) frame $(call frame_of,$*): no spherical map of $< (gv-sphmap's reason above); its geometry image and $(OUT)/$(call motion_of,$*).avi are not made" >&2; exit 1; }

$(OUT)/%.exr: $(OUT)/%.sphere.ply $$(call images,$$*) $(RIG) $(REMESH)
	$(REMESH) $(REMESH_FLAGS) --threads $(THREADS) $< -o $@ $(if $(call images,$*),--capture $(CAPTURE) --motion $(call motion_of,$*) --frame $(call number,$*))

$(OUT)/%.avi: $$(addsuffix .exr,$$(addprefix $(OUT)/$$*/,$$(call frames,$$*))) $(VIDEO)
	$(VIDEO) encode $(VIDEO_FLAGS) --threads $(THREADS) $(filter %.exr,$^) -o $@

$(OUT)/clips.json: $(videos) $(RIG) $(GRAPH)
	$(GRAPH) $(GRAPH_FLAGS) --threads $(THREADS) $(videos) --rig $(RIG) $(if $(ONE_SHOT),--one-shot $(subst $(space),$(comma),$(strip $(ONE_SHOT)))) -o $@

$(OUT)/graph.json: $(OUT)/clips.json $(RIG) $(BLEND)
	$(BLEND) $(BLEND_FLAGS) --threads $(BLEND_THREADS) $< --rig $(RIG) -o $@

endif # the build itself
