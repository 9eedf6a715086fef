#pragma once
// A YAML document, read with libyaml's parser, for the files gv reads in OpenCV's FileStorage YAML (cameras.yaml).
// OpenCV 4.6's own YAML parser loops forever on some malformed files and recurses once per nesting level
// (tests/fuzz/regressions/rig); libyaml, the reference parser, does neither. OpenCV's first line
// `%YAML:1.0` is not YAML: it is read as `%YAML 1.1`, so files OpenCV writes read as they are.

#include <memory>
#include <optional>
#include <string>

namespace gv {

class YamlDocument;

// A node of a YamlDocument (valid while the document lives); a missing one is empty().
class YamlNode {
 public:
  YamlNode() = default;
  bool empty() const { return node_ == nullptr; }
  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  // The value of KEY in a map; empty when there is none, or when this is not a map.
  YamlNode operator[](const std::string& key) const;
  // The items of a sequence (0 for anything else).
  size_t size() const;
  YamlNode operator[](size_t i) const;
  // A scalar's text ("" for anything else); its value as an integer or a number (YAML 1.1's .nan and
  // .inf included), or nothing when the text is not one.
  std::string text() const;
  std::optional<long long> integer() const;
  std::optional<double> number() const;

 private:
  friend class YamlDocument;
  YamlNode(const YamlDocument* document, const void* node) : document_(document), node_(node) {}
  const YamlDocument* document_ = nullptr;
  const void* node_ = nullptr;
};

class YamlDocument {
 public:
  // Parses TEXT; throws Error(FILE, "not an OpenCV YAML file: line N: what") when it is not YAML.
  YamlDocument(const std::string& text, const std::string& file);
  ~YamlDocument();
  YamlDocument(const YamlDocument&) = delete;
  YamlDocument& operator=(const YamlDocument&) = delete;
  YamlNode root() const;

  struct Impl;  // the nodes, in yaml.cpp

 private:
  friend class YamlNode;
  std::unique_ptr<Impl> impl_;
};

} // namespace gv
