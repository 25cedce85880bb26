#include "scene/reader.h"

#include <cmath>

#include <filesystem>

#include <fmt/format.h>

namespace tilth::scene {

namespace {

// Human words for the dimensions the scene asks for, used in messages.
std::string describe(Dimension d) {
  struct Named {
    Dimension d;
    const char* words;
  };
  static const Named names[] = {
      {dim::kNone, "a plain number"},
      {dim::kLength, "a length (e.g. 100 mm)"},
      {dim::kTime, "a time (e.g. 2.5e-4 s)"},
      {dim::kMass, "a mass (e.g. 1.5 kg)"},
      {dim::kAngle, "an angle (e.g. 30 deg)"},
      {dim::kVelocity, "a speed (e.g. 0.83 m/s or 3 km/h)"},
      {dim::kAcceleration, "an acceleration (e.g. 9.81 m/s^2)"},
      {dim::kAngularVelocity, "an angular speed (e.g. 180 rpm or 18.8 rad/s)"},
      {dim::kForce, "a force (e.g. 2 kN)"},
      {dim::kTorque, "a torque (e.g. 500 N*m)"},
      {dim::kPressure, "a pressure or modulus (e.g. 1 MPa)"},
      {dim::kDensity, "a density (e.g. 1353 kg/m^3)"},
      {dim::kLinearStiffness, "a stiffness (e.g. 1e4 N/m)"},
      {dim::kLinearDamping, "a damping (e.g. 100 N*s/m)"},
      {dim::kAngularStiffness, "a rotational stiffness (e.g. 50 N*m/rad)"},
      {dim::kAngularDamping, "a rotational damping (e.g. 2 N*m*s/rad)"},
      {dim::kStiffnessPerArea, "a stiffness per area (e.g. 3.04e10 N/m^3)"},
  };
  for (const Named& n : names)
    if (n.d == d) return n.words;
  return fmt::format("a quantity in {}", d.str());
}

}  // namespace

Reader::Reader(const Document& doc, YAML::Node node, std::string path)
    : doc_(&doc), node_(std::move(node)), path_(std::move(path)) {}

Reader::Reader(const Document& doc) : Reader(doc, doc.root(), "") {}

std::string Reader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Node Reader::child(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

bool Reader::has(const std::string& key) const {
  YAML::Node n = child(key);
  return n && !n.IsNull();
}

SourceLocation Reader::where(const std::string& key) const {
  YAML::Node n = child(key);
  if (n) return doc_->where(n, child_path(key));
  return where();
}

void Reader::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key), fmt::format("{}: {}", child_path(key), message));
}

Reader Reader::map(const std::string& key, bool required) {
  used_.insert(key);
  YAML::Node n = child(key);
  if (!n || n.IsNull()) {
    if (required) fail(key, "required section is missing");
    return Reader(*doc_, YAML::Node(YAML::NodeType::Map), child_path(key));
  }
  if (!n.IsMap()) fail(key, "must be a mapping of keys to values");
  return Reader(*doc_, n, child_path(key));
}

std::optional<Reader> Reader::optional_map(const std::string& key) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return map(key);
}

std::vector<std::pair<std::string, Reader>> Reader::named_maps(const std::string& key) {
  std::vector<std::pair<std::string, Reader>> out;
  Reader section = map(key, false);
  if (!section.node_.IsMap()) return out;
  for (auto it = section.node_.begin(); it != section.node_.end(); ++it) {
    std::string name = doc_->key_name(it->first, section.path_);
    if (it->second.IsNull() && doc_->overridden(section.child_path(name))) continue;
    out.emplace_back(name, section.map(name));
  }
  return out;
}

double Reader::to_quantity(const YAML::Node& n, const std::string& key, Dimension d,
                           Range r) const {
  SourceLocation at = doc_->where(n, child_path(key));
  if (!n.IsScalar())
    throw InputError(at, fmt::format("{}: expected {}", child_path(key), describe(d)));
  std::string text = n.as<std::string>();
  ParamLookup lookup = [this](std::string_view name) -> std::optional<Quantity> {
    const Param* p = doc_->find_param(name);
    if (!p) return std::nullopt;
    return p->value;
  };
  Quantity q;
  try {
    q = parse_quantity(text, lookup);
  } catch (const UnitParseError& e) {
    if (at.line > 0) at.column += static_cast<int>(e.offset);
    throw InputError(at, fmt::format("{}: {} in '{}' (expected {})", child_path(key), e.message,
                                     text, describe(d)));
  }
  // A bare number is taken as SI in the dimension asked for.
  if (!(q.dimension == d) && !(q.dimension == dim::kNone))
    throw InputError(at, fmt::format("{}: '{}' has the wrong unit: expected {}, got {}",
                                     child_path(key), text, describe(d), q.dimension.str()));
  auto bound = [&](double b) {
    return d == dim::kNone ? fmt::format("{:g}", b) : fmt::format("{:g} (SI)", b);
  };
  if (r.min && (q.value < *r.min || (r.min_exclusive && q.value == *r.min)))
    throw InputError(at, fmt::format("{}: '{}' is out of range: must be {} {}", child_path(key),
                                     text, r.min_exclusive ? ">" : ">=", bound(*r.min)));
  if (r.max && q.value > *r.max)
    throw InputError(at, fmt::format("{}: '{}' is out of range: must be <= {}", child_path(key),
                                     text, bound(*r.max)));
  return q.value;
}

double Reader::quantity(const std::string& key, Dimension d, Range r) {
  used_.insert(key);
  if (!has(key)) fail(key, fmt::format("required value is missing ({})", describe(d)));
  return to_quantity(child(key), key, d, r);
}

double Reader::quantity_or(const std::string& key, Dimension d, double fallback, Range r) {
  used_.insert(key);
  if (!has(key)) return fallback;
  return to_quantity(child(key), key, d, r);
}

Quantity Reader::quantity_of(const std::string& key, const std::vector<Dimension>& allowed) {
  used_.insert(key);
  if (!has(key)) fail(key, fmt::format("required value is missing ({})", describe(allowed[0])));
  std::string words;
  for (const Dimension& d : allowed) words += (words.empty() ? "" : " or ") + describe(d);
  YAML::Node n = child(key);
  std::string text = n.IsScalar() ? n.as<std::string>() : std::string();
  for (const Dimension& d : allowed) {
    try {
      return {to_quantity(n, key, d, {}), d};
    } catch (const InputError&) {
    }
  }
  fail(key, fmt::format("'{}' is not {}", text, words));
}

Vec3 Reader::vec3(const std::string& key, Dimension d) {
  used_.insert(key);
  if (!has(key)) fail(key, "required vector [x, y, z] is missing");
  YAML::Node n = child(key);
  if (!n.IsSequence() || n.size() != 3)
    fail(key, fmt::format("expected a vector of three values [x, y, z], each {}", describe(d)));
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = to_quantity(n[i], key, d, {});
  return v;
}

Vec3 Reader::vec3_or(const std::string& key, Dimension d, const Vec3& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return vec3(key, d);
}

std::string Reader::string(const std::string& key) {
  used_.insert(key);
  if (!has(key)) fail(key, "required value is missing (a string)");
  YAML::Node n = child(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.as<std::string>();
}

std::vector<std::pair<std::string, SourceLocation>> Reader::string_list(const std::string& key) {
  used_.insert(key);
  std::vector<std::pair<std::string, SourceLocation>> out;
  if (!has(key)) return out;
  YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of names, e.g. [hitch.draft]");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = fmt::format("{}.{}", child_path(key), i);
    if (!n[i].IsScalar())
      throw InputError(doc_->where(n[i], item), fmt::format("{}: expected a name", item));
    out.emplace_back(n[i].as<std::string>(), doc_->where(n[i], item));
  }
  return out;
}

std::string Reader::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return string(key);
}

std::string Reader::choice(const std::string& key, const std::vector<std::string>& choices,
                           std::optional<std::string> fallback) {
  std::string value = fallback && !has(key) ? (used_.insert(key), *fallback) : string(key);
  for (const std::string& c : choices)
    if (c == value) return value;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, fmt::format("'{}' is not one of: {}", value, list));
}

bool Reader::boolean_or(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  YAML::Node n = child(key);
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) fail(key, "expected true or false");
  return value;
}

int Reader::integer_or(const std::string& key, int fallback, int min, int max) {
  used_.insert(key);
  if (!has(key)) return fallback;
  YAML::Node n = child(key);
  int value = 0;
  if (!n.IsScalar()) fail(key, "expected an integer");
  if (!YAML::convert<int>::decode(n, value)) {
    // A parameter or an expression of them ($seed * 3 + 1): a whole, dimensionless number.
    const double q = to_quantity(n, key, dim::kNone, {});
    if (q != std::floor(q) || std::abs(q) > 2147483647.0) fail(key, "expected an integer");
    value = static_cast<int>(q);
  }
  if (value < min || value > max)
    fail(key, fmt::format("{} is out of range: must be from {} to {}", value, min, max));
  return value;
}

std::string Reader::existing_file(const std::string& key) {
  std::string rel = string(key);
  std::filesystem::path p(rel);
  if (p.is_relative()) p = std::filesystem::path(doc_->folder()) / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    fail(key, fmt::format("file '{}' does not exist (resolved to '{}')", rel, p.string()));
  return p.lexically_normal().string();
}

void Reader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    std::string key = doc_->key_name(it->first, path_);
    // yaml-cpp keeps both entries of a repeated key but reads only the first.
    for (auto jt = node_.begin(); jt != it; ++jt)
      if (jt->first.IsScalar() && jt->first.Scalar() == key)
        throw InputError(doc_->where(it->first, child_path(key)),
                         fmt::format("key '{}' is given twice", child_path(key)));
    if (used_.count(key)) continue;
    std::string known;
    for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
    throw InputError(doc_->where(it->first, child_path(key)),
                     fmt::format("unknown key '{}'{}", child_path(key),
                                 known.empty() ? "" : fmt::format(" (known here: {})", known)));
  }
}

}  // namespace tilth::scene
