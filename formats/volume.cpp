#include "formats/volume.h"

#include "formats/file_kind.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"

#include <openvdb/io/Compression.h>
#include <openvdb/io/File.h>

#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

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

// The numbers of an OpenVDB file between `pos` and `end`, each size checked against `end` before it is
// used: OpenVDB sizes a string or an array by such a number before it reads a byte of it.
struct Bytes {
  const std::string& path;
  std::ifstream& in;
  std::uint64_t pos, end;
  std::string damage; // the reason when something runs past `end`

  Error fail() const { return Error(path, damage); }
  void read(void* value, std::uint64_t bytes) {
    if (bytes > end - pos) throw fail();
    // A seek empties the stream's buffer; most reads follow the one before, with no seek needed.
    if (in.tellg() != static_cast<std::streamoff>(pos)) in.seekg(static_cast<std::streamoff>(pos));
    in.read(static_cast<char*>(value), static_cast<std::streamsize>(bytes));
    if (!in) throw fail();
    pos += bytes;
  }
  void skip(std::uint64_t bytes) {
    if (bytes > end - pos) throw fail();
    pos += bytes;
  }
  // A length-prefixed block: the length, checked; `pos` is left at its first byte.
  std::uint32_t sized() {
    std::uint32_t length = 0;
    read(&length, 4);
    if (length > end - pos) throw fail();
    return length;
  }
  std::string string() {
    std::string text(sized(), '\0');
    read(text.data(), text.size());
    return text;
  }
};

// A blosc chunk of `chunk` bytes that should hold `bytes`: c-blosc trusts the sizes in its 16-byte
// header (version, codec version, flags, type size, then the uncompressed, block and compressed sizes,
// uint32 each) over the buffer it is given, and OpenVDB allocates by them, so both must be the chunk's.
// An array of fewer bytes than `padded` may have been padded to that many before it was compressed.
void check_blosc_header(Bytes& b, std::uint64_t chunk, std::uint64_t bytes, std::uint64_t padded = 0) {
  std::uint32_t header[4] = {};
  if (chunk < sizeof header) throw Error(b.path, "damaged: a blosc chunk shorter than its header");
  b.read(header, sizeof header);
  if ((header[1] != bytes && !(bytes < padded && header[1] == padded)) || header[3] != chunk)
    throw Error(b.path, "damaged: a blosc chunk whose header disagrees with its size");
  b.pos -= sizeof header;
}

// A delayed-load record (io::DelayedLoadMetadata) of `size` bytes: a leaf count, then two arrays of
// that many, a byte and an Int64 per leaf, each a length and a blosc chunk, or a length of 0 and the raw
// array; the second may be missing (a length of 2^32 - 1). OpenVDB allocates both by the count and by
// the blosc headers before it reads them. Compressed, a record is far smaller than its count (a ball of
// 120 voxels' radius: 3 MB of leaves, a record of a few hundred bytes), but each leaf holds at least its
// 64-byte value mask in the grid, which bounds the count.
void check_delayed_load(Bytes& b, std::uint32_t size) {
  Bytes record{b.path, b.in, b.pos, b.pos + size, "damaged: a delayed-load record runs past its metadata"};
  std::uint32_t count = 0;
  record.read(&count, 4);
  if (std::uint64_t{count} * 64 > b.end - b.pos)
    throw Error(b.path, "damaged: a delayed-load record of more leaves than the grid can hold");
  for (std::uint64_t element : {1, 8}) {
    std::uint32_t bytes = 0;
    record.read(&bytes, 4);
    if (element == 8 && bytes == std::numeric_limits<std::uint32_t>::max()) break;
    if (bytes == 0) {
      record.skip(count * element);
    } else {
      // compression::bloscCompress pads an array of 48 to 127 bytes to 128 (BLOSC_PAD_BYTES), which
      // compression::bloscDecompress accepts for any array up to 128 bytes.
      check_blosc_header(record, bytes, count * element, 128);
      record.skip(bytes);
    }
  }
}

// A metadata map: a count, then per entry a name, a type and a sized value. OpenVDB reads a value of a
// fixed-size type by its type whatever its size says, so a size that disagrees misaligns all that
// follows (found by tests/fuzz/vdb: a vec3i relabelled vec4i, then a name of 1.7 GB).
void check_metadata(Bytes& b) {
  static const std::map<std::string, std::uint32_t> fixed = {
      {"bool", 1},   {"int32", 4},  {"int64", 8},  {"float", 4},  {"double", 8}, {"vec2i", 8},
      {"vec2s", 8},  {"vec2d", 16}, {"vec3i", 12}, {"vec3s", 12}, {"vec3d", 24}, {"vec4i", 16},
      {"vec4s", 16}, {"vec4d", 32}, {"mat4s", 64}, {"mat4d", 128}};
  std::int32_t entries = 0;
  b.read(&entries, 4);
  if (entries < 0 || static_cast<std::uint64_t>(entries) > b.end - b.pos) throw b.fail();
  for (std::int32_t i = 0; i < entries; ++i) {
    b.skip(b.sized()); // name
    const std::string type = b.string();
    const std::uint32_t size = b.sized();
    if (auto it = fixed.find(type); it != fixed.end() && it->second != size)
      throw Error(b.path, "damaged: metadata of type " + type + " holds " + std::to_string(size) + " bytes, not " +
                              std::to_string(it->second));
    if (type == "__delayedload" && size > 0) check_delayed_load(b, size);
    b.skip(size);
  }
}

// A name or type from the file, as a message quotes it: a hostile one may be a megabyte long.
std::string as_quoted(const std::string& text) {
  return "\"" + (text.size() <= 64 ? text : text.substr(0, 64) + "...") + "\"";
}

// How one grid's tree stores its values: gv reads the two grid types it writes.
struct GridLayout {
  std::uint64_t value_bytes = 0; // a value in the tree: the background, a tile, an inactive value
  bool half = false;             // arrays saved as half floats ("_HalfFloat" after the grid type)
  std::uint32_t compression = 0; // io::COMPRESS_* flags, the 4 bytes at the grid's offset
  std::uint64_t saved_bytes() const { return half ? value_bytes / 2 : value_bytes; }
};

GridLayout grid_layout(const std::string& path, const std::string& name, std::string type) {
  const std::string half = "_HalfFloat"; // io::HALF_FLOAT_TYPENAME_SUFFIX
  GridLayout layout;
  if (type.size() > half.size() && type.compare(type.size() - half.size(), half.size(), half) == 0) {
    layout.half = true;
    type.resize(type.size() - half.size());
  }
  if (type == "Tree_float_5_4_3") layout.value_bytes = 4;
  else if (type == "Tree_vec3s_5_4_3") layout.value_bytes = 12;
  else
    throw Error(path, "grid " + as_quoted(name) + " is of type " + as_quoted(type) +
                          "; gv reads FloatGrid (Tree_float_5_4_3) and Vec3SGrid (Tree_vec3s_5_4_3) grids");
  return layout;
}

// A grid's transform: its map's type name, then the map's numbers as math/Maps.h reads them (Vec3d: 24
// bytes, Mat4d: 128). A frustum map holds a box, a taper, a depth and a second map of its own: gv writes
// none, so it is refused rather than sized.
void check_transform(Bytes& b) {
  static const std::map<std::string, std::uint64_t> sizes = {
      {"AffineMap", 128},          // the matrix
      {"UnitaryMap", 128},         // an AffineMap
      {"ScaleMap", 5 * 24},        // scale, voxel size, inverse scale, its square, half of it
      {"UniformScaleMap", 5 * 24}, // a ScaleMap
      {"TranslationMap", 24},
      {"ScaleTranslateMap", 6 * 24}, // the translation, then a ScaleMap's five
      {"UniformScaleTranslateMap", 6 * 24}};
  const std::string type = b.string();
  auto size = sizes.find(type);
  if (size == sizes.end())
    throw Error(b.path, "a grid's transform is a " + as_quoted(type) + ", which gv does not read (it reads linear maps)");
  b.skip(size->second);
}

// A node's bit mask (util::NodeMask) as the file holds it: bit i in 64-bit word i / 64.
struct Mask {
  std::vector<std::uint64_t> words;
  bool on(std::uint32_t i) const { return (words[i >> 6] >> (i & 63)) & 1; }
};

Mask read_mask(Bytes& b, std::uint32_t values) {
  Mask mask{std::vector<std::uint64_t>(values / 64)};
  b.read(mask.words.data(), values / 8);
  return mask;
}

// A leaf's value mask (8³ bits), kept per leaf from the topology to check its buffer by.
using LeafMask = std::array<std::uint64_t, 8>;

std::uint32_t bits_on(const std::uint64_t* words, std::size_t count) {
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < count; ++i) n += static_cast<std::uint32_t>(std::popcount(words[i]));
  return n;
}

// A saved array of `bytes` bytes as io::readData reads it. A blosc or zip chunk starts with its length
// (Int64), which OpenVDB allocates before it reads a byte of it (a file claiming 140 TB: bad_alloc); a
// length of -n means n raw bytes, which OpenVDB 10 reads into the array before it compares n with the
// array's size (a heap overflow).
void check_data(Bytes& b, const GridLayout& g, std::uint64_t bytes) {
  if (!(g.compression & (openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ZIP))) return b.skip(bytes);
  std::int64_t length = 0;
  b.read(&length, 8);
  if (length <= 0) {
    const std::uint64_t raw = 0 - static_cast<std::uint64_t>(length);
    if (raw != bytes)
      throw Error(b.path, "damaged: an uncompressed chunk of " + std::to_string(raw) + (raw == 1 ? " byte" : " bytes") +
                              " where " + std::to_string(bytes) + " are expected");
    return b.skip(raw);
  }
  const auto chunk = static_cast<std::uint64_t>(length);
  if (chunk > b.end - b.pos)
    throw Error(b.path, "damaged: a compressed chunk of " + std::to_string(chunk) + " bytes runs past the grid's end");
  if (g.compression & openvdb::io::COMPRESS_BLOSC) check_blosc_header(b, chunk, bytes);
  b.skip(chunk);
}

// A node's `count` values as io::readCompressedValues reads them: a byte saying which inactive values
// follow (none, one or two, and a mask choosing between them), then the array, which with mask
// compression holds only the `active` ones (as many as the node's value mask has bits on).
void check_values(Bytes& b, const GridLayout& g, std::uint32_t active, std::uint32_t count) {
  namespace io = openvdb::io;
  std::int8_t kind = 0;
  b.read(&kind, 1);
  if (kind < io::NO_MASK_OR_INACTIVE_VALS || kind > io::NO_MASK_AND_ALL_VALS)
    throw Error(b.path, "damaged: an unknown kind of inactive values (" + std::to_string(kind) + ")");
  if (kind == io::NO_MASK_AND_ONE_INACTIVE_VAL || kind == io::MASK_AND_ONE_INACTIVE_VAL) b.skip(g.value_bytes);
  if (kind == io::MASK_AND_TWO_INACTIVE_VALS) b.skip(2 * g.value_bytes);
  if (kind >= io::MASK_AND_NO_INACTIVE_VALS && kind <= io::MASK_AND_TWO_INACTIVE_VALS) b.skip(count / 8);
  std::uint64_t saved = count;
  if ((g.compression & io::COMPRESS_ACTIVE_MASK) && kind != io::NO_MASK_AND_ALL_VALS) saved = active;
  if (g.half && saved == 0) return; // io::HalfReader reads nothing, not even a chunk's length
  check_data(b, g, saved * g.saved_bytes());
}

// The values per node of a Tree_*_5_4_3 by level: a leaf (8³), a lower (16³) and an upper (32³) node.
constexpr std::uint32_t kNodeValues[] = {512, 4096, 32768};

// A node's topology: a leaf's is its value mask, kept in `leaves` to check its buffer by; an internal
// node's is its child and value masks and its values, then its children in child-mask order.
void check_node_topology(Bytes& b, const GridLayout& g, int level, std::vector<LeafMask>& leaves) {
  const std::uint32_t values = kNodeValues[level];
  if (level == 0) {
    b.read(leaves.emplace_back().data(), sizeof(LeafMask));
    return;
  }
  const Mask children = read_mask(b, values), active = read_mask(b, values);
  // OpenVDB keeps the two apart (a slot holds a child or a value); read as both, a child's pointer
  // would be taken for a tile's value.
  for (std::size_t w = 0; w < children.words.size(); ++w)
    if (children.words[w] & active.words[w]) throw Error(b.path, "damaged: a node slot marked both child and value");
  check_values(b, g, bits_on(active.words.data(), active.words.size()), values);
  for (std::uint32_t i = 0; i < values; ++i)
    if (children.on(i)) check_node_topology(b, g, level - 1, leaves);
}

// The root: the background, the tile and child counts, the tiles (origin, value, active flag), the
// children (origin, upper node). OpenVDB files the children by origin and reads their buffers in that
// order, so children out of order (or twice at one origin, which leaks the first) are refused, and so
// are origins off the 4096-voxel lattice that OpenVDB's own lookups assume.
void check_root_topology(Bytes& b, const GridLayout& g, std::vector<LeafMask>& leaves) {
  constexpr std::int32_t kUpperDim = 4096;
  auto read_origin = [&] {
    std::array<std::int32_t, 3> origin{};
    b.read(origin.data(), sizeof origin);
    for (std::int32_t c : origin)
      if (c % kUpperDim != 0) throw Error(b.path, "damaged: a root tile or child off the 4096-voxel lattice");
    return origin;
  };
  b.skip(g.value_bytes); // background
  std::uint32_t tiles = 0, children = 0;
  b.read(&tiles, 4);
  b.read(&children, 4);
  for (std::uint32_t i = 0; i < tiles; ++i) {
    read_origin();
    b.skip(g.value_bytes);
    std::uint8_t active = 0; // read by OpenVDB straight into a bool
    b.read(&active, 1);
    if (active > 1) throw Error(b.path, "damaged: a root tile's active flag is " + std::to_string(active));
  }
  std::array<std::int32_t, 3> previous{};
  for (std::uint32_t i = 0; i < children; ++i) {
    auto origin = read_origin();
    if (i > 0 && !(previous < origin)) throw Error(b.path, "damaged: the root's children are out of order");
    previous = origin;
    check_node_topology(b, g, 2, leaves);
  }
}

// The leaf buffers, in the topology's order: each leaf's value mask again, then its 512 values. The
// mask must be the topology's: OpenVDB skips it on a seekable file and counts the saved values by the
// topology's mask.
void check_leaf_buffers(Bytes& b, const GridLayout& g, const std::vector<LeafMask>& leaves) {
  for (const LeafMask& topology : leaves) {
    LeafMask mask;
    b.read(mask.data(), sizeof mask);
    if (mask != topology) throw Error(b.path, "damaged: a leaf's value mask differs from the grid's topology");
    check_values(b, g, bits_on(mask.data(), mask.size()), kNodeValues[0]);
  }
}

// One grid, from its offset to its end: the compression flags, the metadata, the transform, then the
// tree: a buffer count and the root's topology up to the block offset, the leaf buffers from there to the
// end. OpenVDB reads the buffers straight after the topology, so the two must meet at the block offset.
void check_grid(const std::string& path, std::ifstream& in, const std::string& name, const std::string& type,
                const std::int64_t (&offsets)[3]) {
  GridLayout layout = grid_layout(path, name, type);
  const auto start = static_cast<std::uint64_t>(offsets[0]), block = static_cast<std::uint64_t>(offsets[1]),
             end = static_cast<std::uint64_t>(offsets[2]);
  Bytes grid{path, in, start, end, "damaged: a grid's metadata runs past the grid's end"};
  grid.read(&layout.compression, 4);
  check_metadata(grid);
  check_transform(grid);
  if (grid.pos > block) throw Error(path, "damaged: a grid's metadata runs past its topology");
  grid.end = block;
  grid.damage = "damaged: a grid's topology runs past its buffers";
  std::int32_t buffers = 0;
  grid.read(&buffers, 4);
  if (buffers != 1) throw Error(path, "damaged: a tree of " + std::to_string(buffers) + " buffers, not 1");
  std::vector<LeafMask> leaves;
  check_root_topology(grid, layout, leaves);
  if (grid.pos != block) throw Error(path, "damaged: a grid's topology ends before its buffers");
  Bytes leaf_buffers{path, in, block, end, "damaged: a grid's buffers run past the grid's end"};
  check_leaf_buffers(leaf_buffers, layout, leaves);
  if (leaf_buffers.pos != end) throw Error(path, "damaged: a grid's buffers end before the grid");
}

// Walks the file as OpenVDB 10 lays it out (file versions 222 and later) before OpenVDB reads a byte:
// after the header, the file metadata, the grid count, and per grid a descriptor (name, type, parent:
// length-prefixed strings; then the grid, block and end offsets), whose end offset is where the next
// descriptor starts, and the grid itself. OpenVDB trusts every count in it: it allocates what a count
// says before reading, and on a truncated file it can loop for minutes over a garbage count; here each
// one is checked against the grid's extent, so no allocation can exceed the file's size.
void check_layout(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  Bytes b{path, in, 8, size, "truncated: the file ends inside its OpenVDB table of contents"};
  std::uint32_t version = 0;
  b.read(&version, 4);
  // A newer layout is read by OpenVDB with a warning on stderr, as if it were its own.
  if (version > openvdb::OPENVDB_FILE_VERSION)
    throw Error(path, "OpenVDB file version " + std::to_string(version) + ", this gv reads versions up to " +
                          std::to_string(openvdb::OPENVDB_FILE_VERSION));
  // Older layouts differ in every node (no mask compression), which the walk does not know.
  if (version < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION)
    throw Error(path, "OpenVDB file version " + std::to_string(version) + ", this gv reads versions " +
                          std::to_string(openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION) + " to " +
                          std::to_string(openvdb::OPENVDB_FILE_VERSION));
  b.pos = kUuidOffset - 1;
  char has_offsets = 0;
  b.read(&has_offsets, 1);
  b.skip(kUuidLength);
  check_metadata(b);
  // A stream written without offsets holds its grids back to back, read as the metadata says.
  if (!has_offsets) throw Error(path, "an OpenVDB stream without grid offsets, which gv does not read");
  std::int32_t grids = 0;
  b.read(&grids, 4);
  if (grids < 0 || static_cast<std::uint64_t>(grids) > size) throw b.fail();
  for (std::int32_t i = 0; i < grids; ++i) {
    const std::string name = b.string(), type = b.string(), parent = b.string();
    std::int64_t offsets[3] = {};
    b.read(offsets, sizeof offsets);
    // An instance shares another grid's tree and has no block offset of its own.
    if (!parent.empty())
      throw Error(path, "grid " + as_quoted(name) + " is an instance of grid " + as_quoted(parent) +
                            ", which gv does not read");
    if (offsets[0] < static_cast<std::int64_t>(b.pos) || offsets[1] < offsets[0] || offsets[2] < offsets[1] ||
        static_cast<std::uint64_t>(offsets[2]) > size)
      throw b.fail();
    check_grid(path, in, name, type, offsets);
    b.pos = static_cast<std::uint64_t>(offsets[2]);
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
