#include "core/units.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>

namespace tilth {

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension d;
  for (std::size_t i = 0; i < exp.size(); ++i) d.exp[i] = exp[i] + o.exp[i];
  return d;
}
Dimension Dimension::operator/(const Dimension& o) const {
  Dimension d;
  for (std::size_t i = 0; i < exp.size(); ++i) d.exp[i] = exp[i] - o.exp[i];
  return d;
}
Dimension Dimension::pow(int n) const {
  Dimension d;
  for (std::size_t i = 0; i < exp.size(); ++i) d.exp[i] = exp[i] * n;
  return d;
}
std::string Dimension::str() const {
  static const char* names[] = {"kg", "m", "s", "rad"};
  std::string out;
  for (std::size_t i = 0; i < exp.size(); ++i) {
    if (exp[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += names[i];
    if (exp[i] != 1) out += fmt::format("^{}", exp[i]);
  }
  return out.empty() ? "1 (dimensionless)" : out;
}

namespace {

constexpr double kPi = std::numbers::pi;

// Unit atoms: symbol -> SI factor and dimension. Composite units are built from these.
const std::unordered_map<std::string_view, Quantity>& unit_atoms() {
  using namespace dim;
  static const std::unordered_map<std::string_view, Quantity> atoms = {
      {"m", {1.0, kLength}},
      {"mm", {1e-3, kLength}},
      {"cm", {1e-2, kLength}},
      {"km", {1e3, kLength}},
      {"um", {1e-6, kLength}},
      {"kg", {1.0, kMass}},
      {"g", {1e-3, kMass}},
      {"t", {1e3, kMass}},
      {"s", {1.0, kTime}},
      {"ms", {1e-3, kTime}},
      {"us", {1e-6, kTime}},
      {"min", {60.0, kTime}},
      {"h", {3600.0, kTime}},
      {"rad", {1.0, kAngle}},
      {"deg", {kPi / 180, kAngle}},
      {"r", {2 * kPi, kAngle}},
      {"rev", {2 * kPi, kAngle}},
      {"rpm", {2 * kPi / 60, kAngularVelocity}},
      {"Hz", {1.0, kFrequency}},
      {"N", {1.0, kForce}},
      {"kN", {1e3, kForce}},
      {"Pa", {1.0, kPressure}},
      {"kPa", {1e3, kPressure}},
      {"MPa", {1e6, kPressure}},
      {"GPa", {1e9, kPressure}},
      {"J", {1.0, kTorque}},
      {"W", {1.0, Dimension::of(1, 2, -3, 0)}},
      {"kW", {1e3, Dimension::of(1, 2, -3, 0)}},
      {"L", {1e-3, Dimension::of(0, 3, 0, 0)}},
      {"percent", {0.01, kNone}},
  };
  return atoms;
}

class Parser {
 public:
  Parser(std::string_view text, const ParamLookup& params) : s_(text), params_(params) {}

  Quantity parse_all_expression() {
    Quantity q = expression();
    skip_space();
    if (pos_ != s_.size()) fail(fmt::format("unexpected '{}'", s_.substr(pos_)));
    return q;
  }

  Quantity parse_all_unit() {
    skip_space();
    Quantity u = unit();
    skip_space();
    if (pos_ != s_.size()) fail(fmt::format("unexpected '{}' in unit", s_.substr(pos_)));
    return u;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw UnitParseError{message, pos_}; }

  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool peek(char c) {
    skip_space();
    return pos_ < s_.size() && s_[pos_] == c;
  }
  bool at_letter() const {
    return pos_ < s_.size() &&
           (std::isalpha(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '%');
  }

  Quantity add(const Quantity& a, const Quantity& b, double sign) {
    if (!(a.dimension == b.dimension))
      fail(fmt::format("cannot add quantities of dimension {} and {}", a.dimension.str(),
                       b.dimension.str()));
    return {a.value + sign * b.value, a.dimension};
  }

  // expression := term (('+' | '-') term)*
  Quantity expression() {
    Quantity q = term();
    while (true) {
      if (peek('+')) {
        ++pos_;
        q = add(q, term(), 1.0);
      } else if (peek('-')) {
        ++pos_;
        q = add(q, term(), -1.0);
      } else {
        return q;
      }
    }
  }

  // term := factor (('*' | '/') factor)*
  Quantity term() {
    Quantity q = factor();
    while (true) {
      if (peek('*')) {
        ++pos_;
        Quantity f = factor();
        q = {q.value * f.value, q.dimension * f.dimension};
      } else if (peek('/')) {
        ++pos_;
        Quantity f = factor();
        if (f.value == 0.0) fail("division by zero");
        q = {q.value / f.value, q.dimension / f.dimension};
      } else {
        return q;
      }
    }
  }

  // factor := '-' factor | '+' factor | primary
  Quantity factor() {
    if (peek('-')) {
      ++pos_;
      Quantity q = factor();
      return {-q.value, q.dimension};
    }
    if (peek('+')) {
      ++pos_;
      return factor();
    }
    return primary();
  }

  // primary := number [unit] | '$' name | '(' expression ')'
  Quantity primary() {
    skip_space();
    if (pos_ >= s_.size()) fail("expected a number");
    char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      Quantity q = expression();
      if (!peek(')')) fail("missing ')'");
      ++pos_;
      return q;
    }
    if (c == '$') {
      ++pos_;
      std::size_t start = pos_;
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
        ++pos_;
      std::string_view name = s_.substr(start, pos_ - start);
      if (name.empty()) fail("expected a parameter name after '$'");
      std::optional<Quantity> q = params_ ? params_(name) : std::nullopt;
      if (!q) {
        pos_ = start - 1;
        fail(fmt::format("unknown parameter '${}'", name));
      }
      return *q;
    }
    double value = number();
    skip_space();
    if (!at_letter()) return {value, dim::kNone};
    Quantity u = unit();
    return {value * u.value, u.dimension};
  }

  double number() {
    const char* begin = s_.data() + pos_;
    const char* end = s_.data() + s_.size();
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr == begin) fail("expected a number");
    pos_ += static_cast<std::size_t>(ptr - begin);
    if (!std::isfinite(value)) fail("number is not finite");
    return value;
  }

  // unit := atom (('*' | '.' | '/') atom)*, atom := letters ['^' integer]
  Quantity unit() {
    Quantity u = atom();
    while (true) {
      std::size_t save = pos_;
      skip_space();
      if (pos_ < s_.size() && (s_[pos_] == '*' || s_[pos_] == '.' || s_[pos_] == '/')) {
        char op = s_[pos_++];
        skip_space();
        // "2 m * 3" multiplies by a number: the '*' belongs to the expression, not the unit.
        if (!at_letter()) {
          pos_ = save;
          return u;
        }
        Quantity a = atom();
        if (op == '/')
          u = {u.value / a.value, u.dimension / a.dimension};
        else
          u = {u.value * a.value, u.dimension * a.dimension};
      } else {
        pos_ = save;
        return u;
      }
    }
  }

  Quantity atom() {
    std::size_t start = pos_;
    if (pos_ < s_.size() && s_[pos_] == '%') {
      ++pos_;
      return {0.01, dim::kNone};
    }
    while (pos_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    std::string_view sym = s_.substr(start, pos_ - start);
    auto it = unit_atoms().find(sym);
    if (it == unit_atoms().end()) {
      pos_ = start;
      fail(fmt::format("unknown unit '{}'", sym));
    }
    Quantity a = it->second;
    if (pos_ < s_.size() && s_[pos_] == '^') {
      ++pos_;
      bool negative = pos_ < s_.size() && s_[pos_] == '-';
      if (negative) ++pos_;
      std::size_t digits = pos_;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      if (digits == pos_) fail("expected an integer exponent after '^'");
      // Why a bound: no unit needs more, and it keeps pow() and the exponents sane.
      if (pos_ - digits > 2) {
        pos_ = digits;
        fail("unit exponent too large (at most 99)");
      }
      int n = std::stoi(std::string(s_.substr(digits, pos_ - digits)));
      if (negative) n = -n;
      a = {std::pow(a.value, n), a.dimension.pow(n)};
    }
    return a;
  }

  std::string_view s_;
  const ParamLookup& params_;
  std::size_t pos_ = 0;
};

}  // namespace

Quantity parse_quantity(std::string_view text, const ParamLookup& params) {
  return Parser(text, params).parse_all_expression();
}

Quantity parse_unit(std::string_view text) {
  ParamLookup none;
  return Parser(text, none).parse_all_unit();
}

}  // namespace tilth
