#include "formats/yaml.h"

#include "libshared/error.h"

#include <yaml.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

namespace gv {

struct YamlDocument::Impl {
  struct Node {
    yaml_node_type_t type;
    std::string text;       // a scalar's
    bool plain = false;     // a scalar without quotes: the only kind that may be a number
    std::vector<int> items; // a sequence's items; a map's keys and values, alternately
  };
  std::vector<Node> nodes;  // the root first
};

namespace {

// The document is built from libyaml's events rather than by its loader, so that nesting can be refused
// as it opens: libyaml's time grows with the square of the depth (a megabyte of '[' takes minutes), and no
// calibration nests more than three deep.
constexpr int max_depth = 64;

struct Parser {
  yaml_parser_t parser;
  Parser() {
    if (!yaml_parser_initialize(&parser)) throw std::bad_alloc();
  }
  ~Parser() { yaml_parser_delete(&parser); }
};

struct Event {
  yaml_event_t event;
  ~Event() { yaml_event_delete(&event); }
};

} // namespace

YamlDocument::YamlDocument(const std::string& text, const std::string& file) : impl_(std::make_unique<Impl>()) {
  std::string yaml = text;
  if (yaml.rfind("%YAML:", 0) == 0) yaml.replace(0, yaml.find_first_of("\r\n"), "%YAML 1.1");
  Parser p;
  yaml_parser_set_input_string(&p.parser, reinterpret_cast<const unsigned char*>(yaml.data()), yaml.size());
  const std::string not_yaml = "not an OpenCV YAML file: ";
  std::vector<int> open;  // the collections being read, innermost last
  for (bool done = false; !done;) {
    Event e;
    if (!yaml_parser_parse(&p.parser, &e.event)) {
      // The reader (the UTF-8 decoder) places its errors by byte; the scanner and parser by line.
      const yaml_parser_t& q = p.parser;
      std::string why = not_yaml + (q.error == YAML_READER_ERROR
                                        ? "byte " + std::to_string(q.problem_offset)
                                        : "line " + std::to_string(q.problem_mark.line + 1));
      why += std::string(": ") + (q.problem ? q.problem : "malformed");
      if (q.context) why += std::string(" ") + q.context;
      throw Error(file, why);
    }
    const yaml_event_t& ev = e.event;
    const int line = int(ev.start_mark.line) + 1;
    auto add = [&](yaml_node_type_t type) {
      if (!open.empty()) impl_->nodes[size_t(open.back())].items.push_back(int(impl_->nodes.size()));
      impl_->nodes.push_back({type, "", false, {}});
    };
    switch (ev.type) {
    case YAML_SCALAR_EVENT:
      add(YAML_SCALAR_NODE);
      impl_->nodes.back().text.assign(reinterpret_cast<const char*>(ev.data.scalar.value), ev.data.scalar.length);
      impl_->nodes.back().plain = ev.data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
      break;
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT:
      if (int(open.size()) == max_depth)
        throw Error(file, not_yaml + "line " + std::to_string(line) + ": nested more than " +
                              std::to_string(max_depth) + " deep");
      add(ev.type == YAML_SEQUENCE_START_EVENT ? YAML_SEQUENCE_NODE : YAML_MAPPING_NODE);
      open.push_back(int(impl_->nodes.size()) - 1);
      break;
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
      open.pop_back();
      break;
    case YAML_ALIAS_EVENT:
      throw Error(file, not_yaml + "line " + std::to_string(line) + ": aliases (*name) are not read");
    case YAML_DOCUMENT_END_EVENT:  // the first document is the file's
    case YAML_STREAM_END_EVENT:
      done = true;
      break;
    default:
      break;
    }
  }
}

YamlDocument::~YamlDocument() = default;

YamlNode YamlDocument::root() const { return impl_->nodes.empty() ? YamlNode() : YamlNode(this, &impl_->nodes[0]); }

namespace {
using Node = YamlDocument::Impl::Node;
const Node* as_node(const void* node) { return static_cast<const Node*>(node); }
} // namespace

bool YamlNode::is_map() const { return node_ && as_node(node_)->type == YAML_MAPPING_NODE; }
bool YamlNode::is_sequence() const { return node_ && as_node(node_)->type == YAML_SEQUENCE_NODE; }
bool YamlNode::is_scalar() const { return node_ && as_node(node_)->type == YAML_SCALAR_NODE; }

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!is_map()) return {};
  const auto& nodes = document_->impl_->nodes;
  const std::vector<int>& items = as_node(node_)->items;
  for (size_t i = 0; i + 1 < items.size(); i += 2) {
    const Node& k = nodes[size_t(items[i])];
    if (k.type == YAML_SCALAR_NODE && k.text == key) return YamlNode(document_, &nodes[size_t(items[i + 1])]);
  }
  return {};
}

size_t YamlNode::size() const { return is_sequence() ? as_node(node_)->items.size() : 0; }

YamlNode YamlNode::operator[](size_t i) const {
  if (i >= size()) return {};
  return YamlNode(document_, &document_->impl_->nodes[size_t(as_node(node_)->items[i])]);
}

std::string YamlNode::text() const { return is_scalar() ? as_node(node_)->text : ""; }

namespace {

// The whole of a plain scalar's text as a T (a leading '+' allowed), or nothing.
template <class T> std::optional<T> parse_plain(const Node* n) {
  if (!n || n->type != YAML_SCALAR_NODE || !n->plain) return {};
  std::string_view s = n->text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return {};
  return v;
}

} // namespace

std::optional<long long> YamlNode::integer() const { return parse_plain<long long>(as_node(node_)); }

std::optional<double> YamlNode::number() const {
  if (!is_scalar() || !as_node(node_)->plain) return {};
  // YAML 1.1's special values, as OpenCV writes them.
  const std::string_view s = as_node(node_)->text;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  const std::string_view magnitude = !s.empty() && (s[0] == '-' || s[0] == '+') ? s.substr(1) : s;
  if (magnitude == ".inf" || magnitude == ".Inf" || magnitude == ".INF") return s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  return parse_plain<double>(as_node(node_));
}

} // namespace gv
