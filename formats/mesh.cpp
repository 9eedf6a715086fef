// The files are parsed here and OpenMesh holds the result. OpenMesh 9's PLY, OBJ and OFF readers store
// positions in single precision (the marching-cubes slivers of ../shared/data lose their shape), its PLY
// writer cannot name the components of a Vec3d property (sx sy sz), and it prints to omerr and may crash
// on a malformed body. Readers of our own keep positions exact, check every count against the bytes
// present and report one reason; OpenMesh still decides which face lists it can hold.
#include "formats/mesh.h"

#include "formats/file_kind.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/mesh_topology.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace gv {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "no such file");
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  // One read into a buffer of the file's size: a stringstream would copy a large mesh twice.
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.read(data.data(), size);
    data.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    std::ostringstream bytes; // a pipe or a special file has no size to ask for
    bytes << in.rdbuf();
    data = bytes.str();
  }
  if (data.empty()) throw Error(path, "empty file");
  return data;
}

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parse_type(const std::string& name, Type& type) {
  static const std::map<std::string, Type> types = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},
      {"uint8", Type::UInt8},   {"short", Type::Int16},     {"int16", Type::Int16},
      {"ushort", Type::UInt16}, {"uint16", Type::UInt16},   {"int", Type::Int32},
      {"int32", Type::Int32},   {"uint", Type::UInt32},     {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64},
      {"float64", Type::Float64}};
  auto it = types.find(name);
  if (it == types.end()) return false;
  type = it->second;
  return true;
}

std::size_t type_size(Type type) {
  switch (type) {
  case Type::Int8:
  case Type::UInt8: return 1;
  case Type::Int16:
  case Type::UInt16: return 2;
  case Type::Int32:
  case Type::UInt32:
  case Type::Float32: return 4;
  case Type::Float64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool list = false;
  Type count_type = Type::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  int find(const std::string& property) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == property) return static_cast<int>(i);
    return -1;
  }
};

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t body = 0; // offset of the first byte after end_header
};

Header parse_header(const std::string& path, const std::string& data) {
  if (data.rfind("ply\n", 0) != 0 && data.rfind("ply\r\n", 0) != 0)
    throw Error(path, "not a PLY file" + file_kind_note(data));
  Header header;
  std::size_t pos = 0;
  int line_number = 0;
  bool have_format = false;
  for (;;) {
    std::size_t end = data.find('\n', pos);
    if (end == std::string::npos) throw Error(path, "PLY header has no end_header line");
    std::string line = data.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++line_number;
    auto bad = [&](const std::string& why) {
      return Error(path, "PLY header line " + std::to_string(line_number) + ": " + why);
    };
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (line_number == 1 || keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      std::string encoding, version;
      words >> encoding >> version;
      if (encoding == "ascii") header.encoding = Encoding::Ascii;
      else if (encoding == "binary_little_endian") header.encoding = Encoding::BinaryLittle;
      else if (encoding == "binary_big_endian") header.encoding = Encoding::BinaryBig;
      else throw bad("unknown format '" + encoding + "'");
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      std::string count;
      words >> element.name >> count;
      if (element.name.empty() || count.empty() ||
          count.find_first_not_of("0123456789") != std::string::npos || count.size() > 18)
        throw bad("element needs a name and a count");
      element.count = std::stoull(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) throw bad("property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> property.name;
        property.list = true;
        if (!parse_type(count_type, property.count_type) || !parse_type(item_type, property.type))
          throw bad("unknown list types '" + count_type + " " + item_type + "'");
      } else {
        words >> property.name;
        if (!parse_type(type, property.type)) throw bad("unknown type '" + type + "'");
      }
      if (property.name.empty()) throw bad("property has no name");
      header.elements.back().properties.push_back(property);
    } else {
      throw bad("unknown keyword '" + keyword + "'");
    }
  }
  if (!have_format) throw Error(path, "PLY header has no format line");
  header.body = pos;
  return header;
}

// Reads the body's values one at a time, as doubles (exact for every PLY type), and says where it ran out.
class BodyReader {
public:
  BodyReader(const std::string& path, const std::string& data, const Header& header)
      : path_(path), data_(data), pos_(header.body), encoding_(header.encoding) {}

  double value(Type type) {
    if (encoding_ == Encoding::Ascii) return ascii_value();
    std::size_t size = type_size(type);
    if (pos_ + size > data_.size()) throw truncated();
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, size);
    pos_ += size;
    bool swap = (encoding_ == Encoding::BinaryBig) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(bytes, bytes + size);
    switch (type) {
    case Type::Int8: return static_cast<std::int8_t>(bytes[0]);
    case Type::UInt8: return bytes[0];
    case Type::Int16: return load<std::int16_t>(bytes);
    case Type::UInt16: return load<std::uint16_t>(bytes);
    case Type::Int32: return load<std::int32_t>(bytes);
    case Type::UInt32: return load<std::uint32_t>(bytes);
    case Type::Float32: return load<float>(bytes);
    case Type::Float64: return load<double>(bytes);
    }
    return 0;
  }

  Error truncated() const {
    return Error(path_, "truncated: the body ends before the " + std::to_string(element_count_) +
                            " " + element_ + " elements the header promises");
  }
  void at_element(const Element& element) {
    element_ = element.name;
    element_count_ = element.count;
  }

private:
  template <class T> static double load(const unsigned char* bytes) {
    T v;
    std::memcpy(&v, bytes, sizeof v);
    return static_cast<double>(v);
  }

  double ascii_value() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) throw truncated();
    std::size_t end = pos_;
    while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
    std::string word = data_.substr(pos_, end - pos_);
    pos_ = end;
    try {
      std::size_t used = 0;
      double v = std::stod(word, &used);
      if (used == word.size()) return v;
    } catch (const std::exception&) {
    }
    throw Error(path_, "PLY body: '" + word.substr(0, 40) + "' is not a number");
  }

  const std::string& path_;
  const std::string& data_;
  std::size_t pos_;
  Encoding encoding_;
  std::string element_;
  std::uint64_t element_count_ = 0;
};

// The fewest bytes an element can take, so that an absurd count fails before anything is allocated.
std::uint64_t min_element_bytes(const Element& element, Encoding encoding) {
  std::uint64_t bytes = 0;
  for (auto& p : element.properties)
    bytes += encoding == Encoding::Ascii ? 2 : type_size(p.list ? p.count_type : p.type);
  return std::max<std::uint64_t>(bytes, 1);
}

std::string vertex_name(std::size_t v) { return "vertex " + std::to_string(v); }

// What a reader gathers, in lists it can grow (an OBJ's counts are not known before its end, a polygon
// adds as many triangles as it has corners less two); read_raw_mesh hands them on as MeshArrays.
struct MeshLists {
  std::vector<OpenMesh::Vec3d> points, normals, sphere, material;
  std::vector<OpenMesh::Vec3uc> colours;
  std::vector<std::array<int, 3>> faces;
};

void check_vertices(const std::string& path, const MeshLists& mesh) {
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const auto& p = mesh.points[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Error(path, vertex_name(v) + " has a non-finite position");
  }
  auto check_finite = [&](const std::vector<OpenMesh::Vec3d>& values, const char* what) {
    for (std::size_t v = 0; v < values.size(); ++v)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(values[v][k]))
          throw Error(path, vertex_name(v) + " has a non-finite " + what);
  };
  check_finite(mesh.normals, "normal");
  check_finite(mesh.sphere, "sphere coordinate");
  check_finite(mesh.material, "material coordinate");
}

// A vertex index read as a number, which a hostile file may make 1e300 or NaN: converting such a value
// to an integer is undefined, so anything that is not a whole number within range is refused first.
long long vertex_index(const std::string& path, double v, const std::string& where) {
  if (!(v == std::floor(v) && std::abs(v) < 1e15))
    throw Error(path, where + ": '" + std::to_string(v) + "' is not a vertex index");
  return static_cast<long long>(v);
}

// Splits a polygon into a fan after checking its indices against the vertex count.
void add_polygon(const std::string& path, MeshLists& mesh, std::size_t face, const std::vector<long long>& ids) {
  std::string name = "face " + std::to_string(face);
  if (ids.size() < 3) throw Error(path, name + " has " + std::to_string(ids.size()) + " vertices");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < 0) throw Error(path, name + " has a negative vertex index " + std::to_string(ids[i]));
    if (ids[i] >= static_cast<long long>(mesh.points.size()))
      throw Error(path, name + " indexes vertex " + std::to_string(ids[i]) + " but there are only " +
                            std::to_string(mesh.points.size()) + " vertices");
    for (std::size_t j = 0; j < i; ++j)
      if (ids[j] == ids[i]) throw Error(path, name + " repeats vertex " + std::to_string(ids[i]));
  }
  for (std::size_t i = 1; i + 1 < ids.size(); ++i)
    mesh.faces.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[i]), static_cast<int>(ids[i + 1])});
}

MeshLists read_ply(const std::string& path, const std::string& data) {
  Header header = parse_header(path, data);
  std::uint64_t budget = data.size() - header.body;
  for (auto& element : header.elements) {
    if (element.count > budget / min_element_bytes(element, header.encoding))
      throw Error(path, "truncated: the header promises " + std::to_string(element.count) + " " +
                            element.name + " elements, more than the " + std::to_string(budget) +
                            " bytes of the body can hold");
  }
  const Element* vertex = nullptr;
  for (auto& element : header.elements)
    if (element.name == "vertex") vertex = &element;
  if (!vertex) throw Error(path, "PLY file has no vertex element");
  for (const char* axis : {"x", "y", "z"}) {
    int i = vertex->find(axis);
    if (i < 0 || vertex->properties[i].list) throw Error(path, "vertex element has no x, y, z");
  }
  auto triple = [&](const char* a, const char* b, const char* c) {
    std::array<int, 3> ids = {vertex->find(a), vertex->find(b), vertex->find(c)};
    for (int i : ids)
      if (i < 0 || vertex->properties[i].list) return std::array<int, 3>{-1, -1, -1};
    return ids;
  };
  auto xyz = triple("x", "y", "z"), n = triple("nx", "ny", "nz"), rgb = triple("red", "green", "blue"),
       s = triple("sx", "sy", "sz"), m = triple("mx", "my", "mz");
  if (rgb[0] < 0) rgb = triple("r", "g", "b");

  MeshLists mesh;
  BodyReader body(path, data, header);
  std::vector<double> values;
  std::vector<long long> ids;
  for (auto& element : header.elements) {
    body.at_element(element);
    bool is_vertex = &element == vertex;
    bool is_face = element.name == "face";
    int index_property = is_face ? element.find("vertex_indices") : -1;
    if (is_face && index_property < 0) index_property = element.find("vertex_index");
    if (is_face && (index_property < 0 || !element.properties[index_property].list))
      throw Error(path, "face element has no vertex_indices list");
    if (is_face) mesh.faces.reserve(element.count);
    if (is_vertex) {
      mesh.points.resize(element.count);
      if (n[0] >= 0) mesh.normals.resize(element.count);
      if (rgb[0] >= 0) mesh.colours.resize(element.count);
      if (s[0] >= 0) mesh.sphere.resize(element.count);
      if (m[0] >= 0) mesh.material.resize(element.count);
    }
    values.resize(element.properties.size());
    for (std::uint64_t e = 0; e < element.count; ++e) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.list) {
          values[p] = body.value(property.type);
          continue;
        }
        double count = body.value(property.count_type);
        if (!(count >= 0 && count <= 1e6)) throw Error(path, element.name + " " + std::to_string(e) +
                                                            ": absurd list length " + std::to_string(count));
        ids.resize(static_cast<std::size_t>(count));
        for (auto& id : ids) id = vertex_index(path, body.value(property.type), element.name + " " + std::to_string(e));
        if (is_face && static_cast<int>(p) == index_property) add_polygon(path, mesh, e, ids);
      }
      if (!is_vertex) continue;
      auto get = [&](const std::array<int, 3>& i) { return OpenMesh::Vec3d(values[i[0]], values[i[1]], values[i[2]]); };
      mesh.points[e] = get(xyz);
      if (n[0] >= 0) mesh.normals[e] = get(n);
      if (s[0] >= 0) mesh.sphere[e] = get(s);
      if (m[0] >= 0) mesh.material[e] = get(m);
      if (rgb[0] >= 0) {
        OpenMesh::Vec3d c = get(rgb);
        bool unit = element.properties[rgb[0]].type == Type::Float32 || element.properties[rgb[0]].type == Type::Float64;
        for (int k = 0; k < 3; ++k)
          mesh.colours[e][k] = static_cast<unsigned char>(std::clamp(std::lround(unit ? c[k] * 255 : c[k]), 0L, 255L));
      }
    }
  }
  check_vertices(path, mesh);
  return mesh;
}

// OpenMesh prints its complaints on omerr/omlog/omout; a gv tool says one line of its own instead.
void silence_openmesh() {
  static bool done = false;
  if (done) return;
  omerr().disable();
  omlog().disable();
  omout().disable();
  done = true;
}

// A number of an OBJ or OFF line, in double precision; `what` names the line for the message.
double text_number(const std::string& path, std::istringstream& words, const std::string& what) {
  std::string word;
  if (!(words >> word)) throw Error(path, what + ": a number is missing");
  try {
    std::size_t used = 0;
    double v = std::stod(word, &used);
    if (used == word.size()) return v;
  } catch (const std::exception&) {
  }
  throw Error(path, what + ": '" + word.substr(0, 40) + "' is not a number");
}

// OBJ: `v x y z`, `vn`, and `f a a/b a/b/c a//c ...` with 1-based or negative indices; the rest is skipped.
MeshLists read_obj(const std::string& path, const std::string& data) {
  if (data.find('\0') != std::string::npos) throw Error(path, "not an OBJ file" + file_kind_note(data));
  MeshLists mesh;
  std::vector<OpenMesh::Vec3d> corner_normals;
  std::istringstream lines(data);
  std::string line;
  std::vector<long long> ids;
  long line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    std::string what = "line " + std::to_string(line_number);
    if (keyword == "v" || keyword == "vn") {
      OpenMesh::Vec3d p;
      for (int k = 0; k < 3; ++k) p[k] = text_number(path, words, what);
      (keyword == "v" ? mesh.points : corner_normals).push_back(p);
    } else if (keyword == "f") {
      ids.clear();
      std::string corner;
      while (words >> corner) {
        long long id = std::atoll(corner.c_str());
        if (id < 0) id += static_cast<long long>(mesh.points.size()) + 1;
        if (id == 0) throw Error(path, what + ": '" + corner + "' is not a vertex index");
        ids.push_back(id - 1);
      }
      add_polygon(path, mesh, mesh.faces.size(), ids);
    }
  }
  if (mesh.points.empty()) throw Error(path, "not an OBJ file (no vertices)" + file_kind_note(data));
  if (corner_normals.size() == mesh.points.size()) mesh.normals = corner_normals;
  check_vertices(path, mesh);
  return mesh;
}

// OFF: `OFF`, then `V F E`, V lines of x y z, F lines of `n i j k ...` (a colour after them is skipped).
MeshLists read_off(const std::string& path, const std::string& data) {
  std::istringstream words(data);
  std::string magic;
  words >> magic;
  if (magic != "OFF") throw Error(path, "not an OFF file (no OFF header)" + file_kind_note(data));
  double v = text_number(path, words, "OFF counts"), f = text_number(path, words, "OFF counts");
  text_number(path, words, "OFF counts");
  if (v < 0 || f < 0 || v != std::floor(v) || f != std::floor(f) || v + f > static_cast<double>(data.size()))
    throw Error(path, "OFF counts " + std::to_string(v) + " " + std::to_string(f) + " do not fit the file");
  MeshLists mesh;
  mesh.points.resize(static_cast<std::size_t>(v));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (int k = 0; k < 3; ++k) mesh.points[i][k] = text_number(path, words, vertex_name(i));
  std::vector<long long> ids;
  std::string line;
  std::getline(words, line);
  for (std::size_t i = 0; i < static_cast<std::size_t>(f); ++i) {
    if (!std::getline(words, line)) throw Error(path, "truncated: the file ends before face " + std::to_string(i));
    std::istringstream face(line);
    std::string what = "face " + std::to_string(i);
    double n = text_number(path, face, what);
    if (!(n >= 0 && n <= 1e6)) throw Error(path, what + ": absurd vertex count");
    ids.resize(static_cast<std::size_t>(n));
    for (auto& id : ids) id = vertex_index(path, text_number(path, face, what), what);
    add_polygon(path, mesh, i, ids);
  }
  check_vertices(path, mesh);
  return mesh;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Why OpenMesh refused a face, counted on the whole face list.
std::string refusal(const MeshArrays& raw) {
  MeshTopology t = mesh_topology(raw);
  if (t.non_manifold_edges > 0)
    return std::to_string(t.non_manifold_edges) + " non-manifold edges (shared by more than two faces)";
  if (t.non_manifold_vertices > 0)
    return std::to_string(t.non_manifold_vertices) + " non-manifold vertices (where separate fans of faces meet)";
  return "faces oriented against their neighbours (an edge used twice in the same direction)";
}

void write_le(std::ostream& out, double v) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

Eigen::MatrixX3d matrix(const std::vector<OpenMesh::Vec3d>& values) {
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(values.size()), 3);
  for (std::size_t v = 0; v < values.size(); ++v) out.row(static_cast<Eigen::Index>(v)) << values[v][0], values[v][1], values[v][2];
  return out;
}

MeshArrays arrays(const MeshLists& lists) {
  MeshArrays out;
  out.V = matrix(lists.points);
  out.N = matrix(lists.normals);
  out.S = matrix(lists.sphere);
  out.M = matrix(lists.material);
  out.C.resize(static_cast<Eigen::Index>(lists.colours.size()), 3);
  for (std::size_t v = 0; v < lists.colours.size(); ++v)
    for (int k = 0; k < 3; ++k) out.C(static_cast<Eigen::Index>(v), k) = lists.colours[v][k] / 255.0f;
  out.F.resize(static_cast<Eigen::Index>(lists.faces.size()), 3);
  for (std::size_t f = 0; f < lists.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) out.F(static_cast<Eigen::Index>(f), k) = lists.faces[f][static_cast<std::size_t>(k)];
  return out;
}

// Normals count as present only when each is a unit vector or zero (a vertex of degenerate faces) and
// one at least is a unit vector: a mesh built without update_normals() holds uninitialised ones.
bool unit_normals(const Eigen::MatrixX3d& N) {
  bool unit_seen = false;
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double length2 = N.row(v).squaredNorm();
    const bool unit = std::abs(length2 - 1) < 1e-6;
    if (!(unit || length2 == 0)) return false;
    unit_seen = unit_seen || unit;
  }
  return unit_seen;
}

unsigned char byte(float x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); }

} // namespace

MeshContents mesh_contents(const MeshArrays& mesh) {
  MeshContents c;
  c.normals = mesh.N.rows() > 0;
  c.colours = mesh.C.rows() > 0;
  c.sphere = mesh.S.rows() > 0;
  c.material = mesh.M.rows() > 0;
  return c;
}

MeshArrays read_raw_mesh(const std::string& path) {
  std::string data = read_file(path);
  std::string ext = lower_extension(path);
  if (ext == ".obj") return arrays(read_obj(path, data));
  if (ext == ".off") return arrays(read_off(path, data));
  return arrays(read_ply(path, data));
}

Mesh read_mesh(const std::string& path, MeshContents* contents) {
  MeshArrays raw = read_raw_mesh(path);
  silence_openmesh();
  bool refused = false;
  Mesh mesh = mesh_from_arrays(raw, &refused);
  if (refused) throw Error(path, "OpenMesh cannot hold this mesh: " + refusal(raw));
  if (contents) *contents = mesh_contents(raw);
  return mesh;
}

void write_mesh(const Mesh& mesh, const std::string& path, bool colours) {
  // mesh_arrays leaves deleted elements (after a decimation without garbage collection) out and
  // renumbers the rest. Normals are recomputed on the mesh itself, whose vertex rings give the order in
  // which face normals are summed.
  MeshArrays arrays = mesh_arrays(mesh);
  if (!unit_normals(arrays.N)) {
    Mesh with_normals = mesh;
    with_normals.update_normals();
    arrays.N = mesh_arrays(with_normals).N;
  }
  write_mesh(arrays, path, colours);
}

void write_mesh(const MeshArrays& mesh, const std::string& path, bool colours) {
  Eigen::MatrixX3d recomputed;
  const Eigen::MatrixX3d* normals = &mesh.N;
  if (!unit_normals(mesh.N)) {
    MeshArrays without = mesh;
    without.N.resize(0, 3);
    recomputed = mesh_arrays(mesh_from_arrays(without)).N;
    normals = &recomputed;
  }
  const bool sphere = mesh.S.rows() > 0, material = mesh.M.rows() > 0;

  std::string comment = provenance();
  std::replace_if(comment.begin(), comment.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  std::ostringstream out;
  out << "ply\nformat binary_little_endian 1.0\ncomment " << comment << "\nelement vertex " << mesh.V.rows()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property double nx\nproperty double ny\nproperty double nz\n";
  if (colours) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (sphere) out << "property double sx\nproperty double sy\nproperty double sz\n";
  if (material) out << "property double mx\nproperty double my\nproperty double mz\n";
  out << "element face " << mesh.F.rows() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    for (int k = 0; k < 3; ++k) write_le(out, mesh.V(v, k));
    for (int k = 0; k < 3; ++k) write_le(out, (*normals)(v, k));
    if (colours)
      for (int k = 0; k < 3; ++k) out.put(static_cast<char>(byte(mesh.C(v, k))));
    if (sphere)
      for (int k = 0; k < 3; ++k) write_le(out, mesh.S(v, k));
    if (material)
      for (int k = 0; k < 3; ++k) write_le(out, mesh.M(v, k));
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out.put(3);
    for (int k = 0; k < 3; ++k) {
      std::int32_t id = mesh.F(f, k);
      out.write(reinterpret_cast<const char*>(&id), sizeof id);
    }
  }
  AtomicOutput output(path);
  std::ofstream file(output.temp_path(), std::ios::binary);
  std::string bytes = out.str();
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  output.commit();
}

} // namespace gv
