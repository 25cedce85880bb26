#include "post/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/byte_io.h"

namespace tilth::post {

struct Json::Array {
  std::vector<Json> items;
};
struct Json::Object {
  std::vector<std::pair<std::string, Json>> members;
};

Json Json::array() {
  Json j;
  j.v_ = std::make_shared<Array>();
  return j;
}

Json Json::object() {
  Json j;
  j.v_ = std::make_shared<Object>();
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (std::holds_alternative<std::monostate>(v_)) v_ = std::make_shared<Object>();
  auto& obj = std::get<std::shared_ptr<Object>>(v_);
  for (auto& [k, v] : obj->members)
    if (k == key) return v;
  obj->members.emplace_back(key, Json());
  return obj->members.back().second;
}

void Json::push_back(Json v) {
  if (std::holds_alternative<std::monostate>(v_)) v_ = std::make_shared<Array>();
  std::get<std::shared_ptr<Array>>(v_)->items.push_back(std::move(v));
}

namespace {

void escape(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  out += '"';
}

}  // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  if (std::holds_alternative<std::monostate>(v_)) {
    out += "null";
  } else if (auto b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (auto d = std::get_if<double>(&v_)) {
    // JSON has no NaN or infinity: they become null.
    out += std::isfinite(*d) ? fmt::format("{:.12g}", *d) : "null";
  } else if (auto s = std::get_if<std::string>(&v_)) {
    escape(out, *s);
  } else if (auto a = std::get_if<std::shared_ptr<Array>>(&v_)) {
    out += '[';
    for (std::size_t i = 0; i < (*a)->items.size(); ++i) {
      if (i) out += ',';
      newline(depth + 1);
      (*a)->items[i].dump_to(out, indent, depth + 1);
    }
    if (!(*a)->items.empty()) newline(depth);
    out += ']';
  } else if (auto o = std::get_if<std::shared_ptr<Object>>(&v_)) {
    out += '{';
    for (std::size_t i = 0; i < (*o)->members.size(); ++i) {
      if (i) out += ',';
      newline(depth + 1);
      escape(out, (*o)->members[i].first);
      out += indent > 0 ? ": " : ":";
      (*o)->members[i].second.dump_to(out, indent, depth + 1);
    }
    if (!(*o)->members.empty()) newline(depth);
    out += '}';
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  out += '\n';
  return out;
}

Json yaml_to_json(const YAML::Node& node) {
  if (!node || node.IsNull()) return Json();
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    double d = 0.0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec == std::errc() && ptr == s.data() + s.size()) return Json(d);
    if (s == "true") return Json(true);
    if (s == "false") return Json(false);
    return Json(s);
  }
  if (node.IsSequence()) {
    Json a = Json::array();
    for (const auto& item : node) a.push_back(yaml_to_json(item));
    return a;
  }
  Json o = Json::object();
  for (auto it = node.begin(); it != node.end(); ++it)
    o[it->first.as<std::string>()] = yaml_to_json(it->second);
  return o;
}

void write_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, {text}, false);
}

}  // namespace tilth::post
