// Minimal JSON building and atomic writing for summary.json (no dependency beyond fmt).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace YAML {
class Node;
}

namespace tilth::post {

// A JSON value: null, bool, number, string, array or object (keys kept in insertion order).
class Json {
 public:
  Json() = default;
  Json(bool b) : v_(b) {}                       // NOLINT: implicit by design
  Json(double d) : v_(d) {}                     // NOLINT
  Json(int i) : v_(static_cast<double>(i)) {}   // NOLINT
  Json(long i) : v_(static_cast<double>(i)) {}  // NOLINT
  Json(const char* s) : v_(std::string(s)) {}   // NOLINT
  Json(std::string s) : v_(std::move(s)) {}     // NOLINT
  static Json array();
  static Json object();

  Json& operator[](const std::string& key);  // object member, created when absent
  void push_back(Json v);                    // array element
  std::string dump(int indent = 2) const;

 private:
  struct Array;
  struct Object;
  void dump_to(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, double, std::string, std::shared_ptr<Array>,
               std::shared_ptr<Object>>
      v_;
};

// A YAML tree as JSON; scalars that read as numbers or booleans become those.
Json yaml_to_json(const YAML::Node& node);

// Writes `text` to `path` through a temporary file and a rename, so readers never see a
// half-written file.
void write_atomically(const std::string& path, const std::string& text);

}  // namespace tilth::post
