// A scene file as a YAML tree, with `--set` overrides applied and `params:` resolved, plus
// the bookkeeping that lets every later error point at file:line:column (or at the --set).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/units.h"

namespace tilth::scene {

// One --set KEY=VALUE from the command line.
struct Override {
  std::string key;
  std::string value;
};

// A named scene parameter with its value after overrides.
struct Param {
  std::string name;
  Quantity value;
  std::string text;  // as written (after --set), e.g. "100 mm"
  bool overridden = false;
};

class Document {
 public:
  // Loads `path`, applies `overrides` (a key without a dot names a parameter) and reads
  // `params:`. Throws InputError with a location on any problem.
  static Document load(const std::string& path, const std::vector<Override>& overrides);
  // The same from text in memory (tests); `name` stands in for the file name.
  static Document parse(const std::string& text, const std::string& name,
                        const std::vector<Override>& overrides);

  const std::string& file() const { return file_; }
  // Folder of the scene file: relative paths in the scene are resolved against it.
  const std::string& folder() const { return folder_; }
  const YAML::Node& root() const { return root_; }
  const std::vector<Param>& params() const { return params_; }
  const Param* find_param(std::string_view name) const;

  // Where `node` (found under the dotted `path`) came from: the file position, or the
  // command-line override that set it.
  SourceLocation where(const YAML::Node& node, const std::string& path) const;
  // Whether `--set` gave the value at the dotted `path` (not a section above it).
  bool overridden(const std::string& path) const { return overridden_paths_.count(path) > 0; }
  // A mapping key as a name; a list or mapping used as a key is an error at its place.
  std::string key_name(const YAML::Node& key, const std::string& parent_path) const;

 private:
  void apply_override(const Override& o);
  void read_params();

  std::string file_;
  std::string folder_;
  YAML::Node root_;
  std::vector<Param> params_;
  std::map<std::string, std::string> overridden_paths_;  // dotted path -> "--set K=V"
  std::map<std::string, std::string> created_paths_;     // sections an override created
  std::map<std::string, std::string> param_defaults_;    // name -> value the scene wrote
};

}  // namespace tilth::scene
