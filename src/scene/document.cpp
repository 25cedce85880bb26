#include "scene/document.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace tilth::scene {

namespace {

SourceLocation mark_location(const std::string& file, const YAML::Mark& m) {
  // yaml-cpp marks are 0-based; -1 when unknown.
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::vector<std::string> split_dotted(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

Document Document::load(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "cannot open scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path, overrides);
}

Document Document::parse(const std::string& text, const std::string& name,
                         const std::vector<Override>& overrides) {
  Document doc;
  doc.file_ = name;
  doc.folder_ = std::filesystem::path(name).parent_path().string();
  if (doc.folder_.empty()) doc.folder_ = ".";
  try {
    doc.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(mark_location(name, e.mark), e.msg);
  }
  if (!doc.root_.IsMap())
    throw InputError({name, 1, 1}, "a scene file must be a YAML mapping of keys to values");
  for (const Override& o : overrides) doc.apply_override(o);
  doc.read_params();
  return doc;
}

const Param* Document::find_param(std::string_view name) const {
  for (const Param& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

SourceLocation Document::where(const YAML::Node& node, const std::string& path) const {
  // The longest overridden prefix of `path` wins: the value came from the command line.
  for (auto it = overridden_paths_.rbegin(); it != overridden_paths_.rend(); ++it) {
    const std::string& p = it->first;
    if (path == p ||
        (path.size() > p.size() && path.compare(0, p.size(), p) == 0 && path[p.size()] == '.'))
      return {it->second, 0, 0};
  }
  // Sections that exist only because an override made them have no place in the file.
  for (const auto& [p, origin] : created_paths_)
    if (path == p ||
        (path.size() > p.size() && path.compare(0, p.size(), p) == 0 && path[p.size()] == '.'))
      return {origin, 0, 0};
  SourceLocation at = mark_location(file_, node.Mark());
  // A quoted scalar's mark is at its opening quote; point at the text itself.
  if (node.IsScalar() && node.Tag() == "!" && at.column > 0) ++at.column;
  return at;
}

std::string Document::key_name(const YAML::Node& key, const std::string& parent_path) const {
  if (!key.IsScalar())
    throw InputError(where(key, parent_path),
                     fmt::format("{}: keys must be plain names, not lists or mappings",
                                 parent_path.empty() ? "the scene" : parent_path));
  return key.Scalar();
}

void Document::apply_override(const Override& o) {
  std::string origin = fmt::format("--set {}={}", o.key, o.value);
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError({origin, 0, 0}, fmt::format("value is not valid YAML: {}", e.msg));
  }
  if (o.key.empty()) throw InputError({origin, 0, 0}, "empty key");
  std::vector<std::string> parts = split_dotted(o.key);
  // A key without a dot names a parameter declared under params:.
  if (parts.size() == 1) {
    YAML::Node params = root_["params"];
    if (!params || !params.IsMap() || !params[o.key])
      throw InputError({origin, 0, 0},
                       fmt::format("'{}' is not a parameter of this scene (params: declares "
                                   "them; use a dotted path to set any other value)",
                                   o.key));
    parts.insert(parts.begin(), "params");
    if (params[o.key].IsScalar()) param_defaults_[o.key] = params[o.key].as<std::string>();
  }
  YAML::Node node = root_;
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    path += (path.empty() ? "" : ".") + part;
    if (part.empty()) throw InputError({origin, 0, 0}, "empty component in the dotted key");
    if (node.IsSequence()) {
      if (!is_index(part) || std::stoul(part) >= node.size())
        throw InputError(
            {origin, 0, 0},
            fmt::format("'{}' is a list of {} items; '{}' is not an index into it",
                        path.substr(0, path.size() - part.size() - 1), node.size(), part));
      YAML::Node item = node[std::stoul(part)];
      if (!item.IsMap() && !item.IsSequence())
        throw InputError({origin, 0, 0}, fmt::format("'{}' is a value, not a section", path));
      node.reset(item);
    } else {
      if (node.IsNull() || !node[part]) {
        // Setting an optional value that the scene left out: create the mapping.
        node[part] = YAML::Node(YAML::NodeType::Map);
        created_paths_[path] = origin;
      } else if (!node[part].IsMap() && !node[part].IsSequence()) {
        throw InputError({origin, 0, 0}, fmt::format("'{}' is a value, not a section", path));
      }
      YAML::Node child = node[part];
      node.reset(child);
    }
  }
  const std::string& last = parts.back();
  if (node.IsSequence()) {
    if (!is_index(last) || std::stoul(last) >= node.size())
      throw InputError({origin, 0, 0}, fmt::format("'{}' is not an index of '{}'", last, path));
    node[std::stoul(last)] = value;
  } else {
    node[last] = value;
  }
  overridden_paths_[o.key.find('.') == std::string::npos ? "params." + o.key : o.key] = origin;
}

void Document::read_params() {
  YAML::Node params = root_["params"];
  if (!params) return;
  if (!params.IsMap())
    throw InputError(where(params, "params"),
                     "params: must be a mapping of names to values, e.g. 'depth: 100 mm'");
  ParamLookup lookup = [this](std::string_view n) -> std::optional<Quantity> {
    const Param* p = find_param(n);
    if (!p) return std::nullopt;
    return p->value;
  };
  for (auto it = params.begin(); it != params.end(); ++it) {
    std::string name = key_name(it->first, "params");
    std::string path = "params." + name;
    SourceLocation at = where(it->second, path);
    if (name.empty() ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                               "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos)
      throw InputError(where(it->first, path),
                       fmt::format("parameter name '{}' must be letters, digits and _", name));
    if (!it->second.IsScalar())
      throw InputError(at, fmt::format("parameter '{}' must be a number with a unit", name));
    Param p;
    p.name = name;
    p.text = it->second.as<std::string>();
    p.overridden = overridden_paths_.count(path) > 0;
    try {
      p.value = parse_quantity(p.text, lookup);
    } catch (const UnitParseError& e) {
      if (!p.overridden) at.column += static_cast<int>(e.offset);
      throw InputError(at, fmt::format("parameter '{}': {}", name, e.message));
    }
    // An override must keep the dimension the scene declared (a bare number is SI).
    if (auto d = param_defaults_.find(name); d != param_defaults_.end()) {
      Quantity declared{};
      try {
        declared = parse_quantity(d->second, lookup);
      } catch (const UnitParseError&) {
        declared = p.value;  // the scene's own value was bad; the override replaces it
      }
      if (p.value.dimension == dim::kNone) p.value.dimension = declared.dimension;
      if (!(p.value.dimension == declared.dimension))
        throw InputError(at, fmt::format("parameter '{}' is declared as '{}' ({}), but was set "
                                         "to '{}' ({})",
                                         name, d->second, declared.dimension.str(), p.text,
                                         p.value.dimension.str()));
    }
    params_.push_back(std::move(p));
  }
}

}  // namespace tilth::scene
