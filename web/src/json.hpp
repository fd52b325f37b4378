#pragma once
// A minimal JSON writer for the page's answers: numbers in the shortest form that reads back
// as the same double (std::to_chars), strings escaped so any text the user typed stays data.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

namespace gimbal::web {

class Json {
 public:
  Json& raw(std::string_view s) {
    out_ += s;
    return *this;
  }
  /// A number; non-finite values become null (JSON has no NaN).
  Json& num(double v) {
    if (!std::isfinite(v)) return raw("null");
    char buf[40];
    out_.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    return *this;
  }
  Json& str(std::string_view s) {
    out_ += '"';
    for (char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (u < 0x20 || c == '<' || c == '>' || c == '&') {
        static const char hex[] = "0123456789abcdef";
        out_ += "\\u00";
        out_ += hex[u >> 4];
        out_ += hex[u & 15];
      } else {
        out_ += c;
      }
    }
    out_ += '"';
    return *this;
  }
  Json& key(std::string_view k) {
    comma();
    str(k);
    out_ += ':';
    fresh_ = true;
    return *this;
  }
  Json& open(char c) {
    comma();
    out_ += c;
    fresh_ = true;
    return *this;
  }
  Json& close(char c) {
    out_ += c;
    fresh_ = false;
    return *this;
  }
  /// Value helpers that take care of the comma between array elements.
  Json& v(double x) { return comma(), num(x), done(); }
  Json& v(std::string_view s) { return comma(), str(s), done(); }
  Json& v(const char* s) { return v(std::string_view(s)); }
  Json& v(bool b) { return comma(), raw(b ? "true" : "false"), done(); }
  Json& nums(const double* x, std::size_t n) {
    open('[');
    for (std::size_t i = 0; i < n; ++i) v(x[i]);
    return close(']');
  }
  [[nodiscard]] const std::string& text() const noexcept { return out_; }
  void clear() {
    out_.clear();
    fresh_ = true;
  }

 private:
  void comma() {
    if (!fresh_) out_ += ',';
    fresh_ = false;
  }
  Json& done() {
    fresh_ = false;
    return *this;
  }
  std::string out_;
  bool fresh_ = true;
};

}  // namespace gimbal::web
