// A small streaming JSON writer for the tools' --json output (no dependency for a few hundred lines
// of output). Doubles are written as the shortest text that reads back to the same double
// (std::to_chars), so 0.1 is "0.1" and every value round-trips exactly.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace shipsim {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& begin_object() { prefix(); out_ << '{'; stack_.push_back(true); return *this; }
  JsonWriter& end_object() { stack_.pop_back(); out_ << '}'; return *this; }
  JsonWriter& begin_array() { prefix(); out_ << '['; stack_.push_back(true); return *this; }
  JsonWriter& end_array() { stack_.pop_back(); out_ << ']'; return *this; }
  JsonWriter& key(const std::string& k) {
    prefix();
    write_string(k);
    out_ << ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double v) {
    prefix();
    if (!std::isfinite(v)) {
      out_ << "null";
    } else {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      out_.write(buf, r.ptr - buf);
    }
    return *this;
  }
  JsonWriter& value(std::int64_t v) { prefix(); out_ << v; return *this; }
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(bool v) { prefix(); out_ << (v ? "true" : "false"); return *this; }
  JsonWriter& value(const std::string& v) { prefix(); write_string(v); return *this; }
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& null() { prefix(); out_ << "null"; return *this; }
  // The value, or null when there is none.
  template <class T>
  JsonWriter& value_or_null(const std::optional<T>& v) { return v ? value(*v) : null(); }
  JsonWriter& array(const double* v, size_t n) {
    begin_array();
    for (size_t i = 0; i < n; ++i) value(v[i]);
    return end_array();
  }

 private:
  void prefix() {
    if (after_key_) { after_key_ = false; return; }
    if (!stack_.empty()) {
      if (!stack_.back()) out_ << ',';
      stack_.back() = false;
    }
  }
  void write_string(const std::string& s) {
    out_ << '"';
    for (unsigned char c : s) {
      switch (c) {
        case '"': out_ << "\\\""; break;
        case '\\': out_ << "\\\\"; break;
        case '\n': out_ << "\\n"; break;
        case '\t': out_ << "\\t"; break;
        case '\r': out_ << "\\r"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ << buf;
          } else {
            out_ << c;
          }
      }
    }
    out_ << '"';
  }
  std::ostream& out_;
  std::vector<bool> stack_;
  bool after_key_ = false;
};

}  // namespace shipsim
