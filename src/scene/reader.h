// Typed, validated access to one mapping of a scene: every key read is checked for type,
// unit and range, and keys nobody read are reported as unknown (with file:line:column).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/document.h"

namespace tilth::scene {

// Inclusive or exclusive bounds for a quantity, checked in SI.
struct Range {
  std::optional<double> min, max;
  bool min_exclusive = false;
  static Range positive() { return {0.0, std::nullopt, true}; }
  static Range non_negative() { return {0.0, std::nullopt, false}; }
  static Range between(double lo, double hi) { return {lo, hi, false}; }
};

class Reader {
 public:
  Reader(const Document& doc, YAML::Node node, std::string path);
  // Root reader; checks that the root is a mapping.
  explicit Reader(const Document& doc);

  const std::string& path() const { return path_; }
  SourceLocation where() const { return doc_->where(node_, path_); }
  SourceLocation where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  bool has(const std::string& key) const;
  // Nested mapping; `required` false returns an empty reader when absent.
  Reader map(const std::string& key, bool required = true);
  std::optional<Reader> optional_map(const std::string& key);
  // Entries of a mapping keyed by name (e.g. drives: {crank: {...}}), in file order. An entry
  // that `--set NAME.ENTRY=~` emptied is left out (the way to drop one nozzle or space).
  std::vector<std::pair<std::string, Reader>> named_maps(const std::string& key);

  double quantity(const std::string& key, Dimension d, Range r = {});
  double quantity_or(const std::string& key, Dimension d, double fallback, Range r = {});
  // A quantity whose dimension must be one of `allowed` (checked again by the caller).
  Quantity quantity_of(const std::string& key, const std::vector<Dimension>& allowed);
  Vec3 vec3(const std::string& key, Dimension d);
  Vec3 vec3_or(const std::string& key, Dimension d, const Vec3& fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  // One of `choices`; the error lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);
  bool boolean_or(const std::string& key, bool fallback);
  // A list of strings, each with its location; absent: empty.
  std::vector<std::pair<std::string, SourceLocation>> string_list(const std::string& key);
  int integer_or(const std::string& key, int fallback, int min, int max);
  // A path relative to the scene file, checked to exist.
  std::string existing_file(const std::string& key);

  // Reports the first key that was not read as unknown.
  void finish() const;

 private:
  YAML::Node child(const std::string& key) const;
  std::string child_path(const std::string& key) const;
  double to_quantity(const YAML::Node& n, const std::string& key, Dimension d, Range r) const;

  const Document* doc_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace tilth::scene
