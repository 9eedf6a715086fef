#include "formats/volume.h"

#include "formats/file_kind.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"

#include <openvdb/io/File.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

namespace gv {
namespace {

namespace fs = std::filesystem;

const char* const kOccupancy = "occupancy";
const char* const kColour = "colour";
const char* const kProvenance = "gv:provenance";

// OpenVDB's file header: magic (8 bytes), file version, library major and minor (4 each), a flag (1),
// then the UUID as 36 characters.
constexpr std::size_t kUuidOffset = 21, kUuidLength = 36;

void initialize() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// Walks the file's table of contents as OpenVDB 10 writes it (file version 222 and later): after the
// header, the file metadata (count, then name, type and sized value each), the grid count, and per grid a
// descriptor (name, type, parent: length-prefixed strings; then the grid, block and end offsets), whose
// end offset is where the next descriptor starts. OpenVDB itself trusts these numbers and, on a
// truncated file, can loop for minutes over a garbage count; here every one is checked against the size.
void check_layout(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  auto truncated = [&] { return Error(path, "truncated: the file ends inside its OpenVDB table of contents"); };
  std::uint64_t pos = 8;
  auto read = [&](void* value, std::uint64_t bytes) {
    if (pos + bytes > size) throw truncated();
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(static_cast<char*>(value), static_cast<std::streamsize>(bytes));
    if (!in) throw truncated();
    pos += bytes;
  };
  auto skip_sized = [&] {
    std::uint32_t length = 0;
    read(&length, 4);
    if (pos + length > size) throw truncated();
    pos += length;
  };
  std::uint32_t version = 0;
  read(&version, 4);
  if (version < 222) return; // older layouts: left to OpenVDB
  pos = kUuidOffset - 1;
  char has_offsets = 0;
  read(&has_offsets, 1);
  pos += kUuidLength;
  std::int32_t entries = 0;
  read(&entries, 4);
  if (entries < 0 || static_cast<std::uint64_t>(entries) > size) throw truncated();
  for (std::int32_t i = 0; i < entries; ++i) {
    skip_sized(); // name
    skip_sized(); // type
    skip_sized(); // value
  }
  if (!has_offsets) return;
  std::int32_t grids = 0;
  read(&grids, 4);
  if (grids < 0 || static_cast<std::uint64_t>(grids) > size) throw truncated();
  for (std::int32_t i = 0; i < grids; ++i) {
    skip_sized(); // name
    skip_sized(); // type
    skip_sized(); // parent
    std::int64_t offsets[3] = {};
    read(offsets, sizeof offsets);
    if (offsets[2] < static_cast<std::int64_t>(pos) || static_cast<std::uint64_t>(offsets[2]) > size) throw truncated();
    pos = static_cast<std::uint64_t>(offsets[2]);
  }
}

// Checks what OpenVDB would otherwise report with a long message or not at all.
void check_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "no such file");
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a VDB file");
  auto size = fs::file_size(path, ec);
  if (ec) throw Error(path, "cannot read: " + ec.message());
  if (size == 0) throw Error(path, "empty file");
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, "\x20\x42\x44\x56\0\0\0\0", 8) != 0) {
    throw Error(path, "not an OpenVDB file" + file_kind_note(std::string_view(magic, static_cast<std::size_t>(in.gcount()))));
  }
  if (size < kUuidOffset + kUuidLength) throw Error(path, "truncated: the OpenVDB header is incomplete");
  check_layout(path, in, size);
}

// Runs an OpenVDB read, turning its exceptions into one line about the file.
template <class F> auto guarded(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    std::string why = e.what();
    // OpenVDB messages start with the exception type ("IoError: ..."); the type says nothing to a user.
    auto colon = why.find(": ");
    if (colon != std::string::npos && colon < 20) why = why.substr(colon + 2);
    throw Error(path, "cannot read the volume (truncated or corrupt?): " + why);
  }
}

// A UUID-shaped FNV-1a digest of the file's bytes outside the UUID field.
std::string content_uuid(const std::string& bytes) {
  std::uint64_t a = 1469598103934665603ull, b = 1099511628211ull ^ 0x9e3779b97f4a7c15ull;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i >= kUuidOffset && i < kUuidOffset + kUuidLength) continue;
    auto c = static_cast<unsigned char>(bytes[i]);
    a = (a ^ c) * 1099511628211ull;
    b = (b ^ c) * 0x100000001b3ull + 0x632be59bd9b4e019ull;
  }
  char text[kUuidLength + 1];
  std::snprintf(text, sizeof text, "%08x-%04x-%04x-%04x-%012llx", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xffff),
                static_cast<unsigned>(b >> 48), static_cast<unsigned long long>(b & 0xffffffffffffull));
  return text;
}

void stabilize_uuid(const std::string& path, const std::string& final_path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    bytes = s.str();
  }
  if (bytes.size() < kUuidOffset + kUuidLength) throw Error(final_path, "OpenVDB wrote an incomplete file");
  bytes.replace(kUuidOffset, kUuidLength, content_uuid(bytes));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(final_path, "cannot write");
}

} // namespace

openvdb::math::Transform::Ptr volume_transform(double voxel_size, const Eigen::Vector3d& origin) {
  initialize();
  auto transform = openvdb::math::Transform::createLinearTransform(voxel_size);
  transform->postTranslate(openvdb::Vec3d(origin.x(), origin.y(), origin.z()));
  return transform;
}

Volume read_volume(const std::string& path, VolumeGrids wanted) {
  initialize();
  check_file(path);
  return guarded(path, [&] {
    openvdb::io::File file(path);
    file.open(false);
    openvdb::GridPtrVecPtr grids;
    if (wanted == VolumeGrids::occupancy && file.hasGrid(kOccupancy)) {
      grids = std::make_shared<openvdb::GridPtrVec>(1, file.readGrid(kOccupancy));
    } else {
      grids = file.getGrids(); // all of them, to name them when the occupancy is missing
    }
    file.close();
    Volume volume;
    std::string names;
    for (auto& grid : *grids) {
      names += (names.empty() ? "" : ", ") + grid->getName() + " (" + grid->type() + ")";
      if (grid->getName() == kOccupancy) volume.occupancy = openvdb::gridPtrCast<openvdb::FloatGrid>(grid);
      if (grid->getName() == kColour) volume.colour = openvdb::gridPtrCast<openvdb::Vec3SGrid>(grid);
    }
    if (!volume.occupancy)
      throw Error(path, "no FloatGrid named \"occupancy\" (grids: " + (names.empty() ? "none" : names) + ")");
    auto check = [&](const openvdb::GridBase& grid) {
      if (!grid.transform().isLinear() || !grid.hasUniformVoxels())
        throw Error(path, "grid \"" + grid.getName() + "\" has non-uniform voxels");
      auto size = grid.voxelSize()[0];
      if (!std::isfinite(size) || size <= 0)
        throw Error(path, "grid \"" + grid.getName() + "\" has an absurd voxel size");
    };
    check(*volume.occupancy);
    if (volume.colour) {
      check(*volume.colour);
      if (volume.colour->transform() != volume.occupancy->transform())
        throw Error(path, "the colour grid is not on the occupancy grid's voxels");
    }
    return volume;
  });
}

void write_volume(const Volume& volume, const std::string& path) {
  initialize();
  if (!volume.occupancy) throw Error(path, "no occupancy grid to write");
  openvdb::GridPtrVec grids;
  auto occupancy = volume.occupancy->copyGrid();
  occupancy->setName(kOccupancy);
  grids.push_back(occupancy);
  if (volume.colour) {
    auto colour = volume.colour->copyGrid();
    colour->setName(kColour);
    grids.push_back(colour);
  }
  openvdb::MetaMap meta;
  meta.insertMeta(kProvenance, openvdb::StringMetadata(provenance()));
  AtomicOutput output(path);
  try {
    openvdb::io::File file(output.temp_path().string());
    file.write(grids, meta);
    file.close();
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot write: ") + e.what());
  }
  // OpenVDB's stream does not report a failed write (a full disk, a file-size limit): the file it leaves
  // is short, which its own table of contents shows.
  try {
    check_file(output.temp_path().string());
  } catch (const Error&) {
    throw Error(path, "cannot write: the file came out short (no space left, or a file-size limit)");
  }
  stabilize_uuid(output.temp_path().string(), path);
  output.commit();
}

VolumeSummary summarize_volume(const std::string& path) {
  initialize();
  check_file(path);
  return guarded(path, [&] {
    openvdb::io::File file(path);
    file.open(false);
    VolumeSummary summary;
    auto meta = file.getMetadata();
    if (auto p = meta->getMetadata<openvdb::StringMetadata>(kProvenance)) summary.provenance = p->value();
    openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    for (auto& grid : *grids) {
      GridSummary g;
      g.name = grid->getName();
      g.type = grid->type();
      auto v = grid->voxelSize();
      g.voxel_size = Eigen::Vector3d(v[0], v[1], v[2]);
      g.active_voxels = static_cast<long long>(grid->activeVoxelCount());
      openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();
      g.empty = box.empty();
      if (!g.empty) {
        // The box's outer faces: half a voxel beyond the first and last voxel centres.
        openvdb::Vec3d lo = box.min().asVec3d() - 0.5, hi = box.max().asVec3d() + 0.5;
        openvdb::BBoxd world = grid->transform().indexToWorld(openvdb::BBoxd(lo, hi));
        g.world_min = Eigen::Vector3d(world.min()[0], world.min()[1], world.min()[2]);
        g.world_max = Eigen::Vector3d(world.max()[0], world.max()[1], world.max()[2]);
      }
      summary.grids.push_back(g);
    }
    return summary;
  });
}

} // namespace gv
