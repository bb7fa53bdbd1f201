#pragma once
// A small ordered JSON object writer for run records (run.json). Values are
// serialised when set; non-finite numbers become null (JSON has no NaN).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mps/io/atomic_file.hpp"

namespace mps::io {

class JsonObject {
 public:
  JsonObject& set(const std::string& key, double v) { return put(key, number(v)); }
  JsonObject& set(const std::string& key, long v) { return put(key, std::to_string(v)); }
  JsonObject& set(const std::string& key, int v) { return put(key, std::to_string(v)); }
  JsonObject& set(const std::string& key, std::size_t v) { return put(key, std::to_string(v)); }
  JsonObject& set(const std::string& key, bool v) { return put(key, v ? "true" : "false"); }
  JsonObject& set(const std::string& key, const char* v) { return put(key, quote(v)); }
  JsonObject& set(const std::string& key, const std::string& v) { return put(key, quote(v)); }
  JsonObject& set(const std::string& key, const JsonObject& v) { return put(key, v.str()); }
  JsonObject& set(const std::string& key, const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
    return put(key, s + "]");
  }
  JsonObject& set(const std::string& key, const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return put(key, s + "]");
  }

  [[nodiscard]] std::string str(int indent = 0) const {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    std::string s = "{";
    for (std::size_t i = 0; i < items_.size(); ++i) {
      s += (i ? ",\n" : "\n") + pad + quote(items_[i].first) + ": ";
      // nested objects are re-indented
      std::string v = items_[i].second;
      for (std::size_t p = 0; (p = v.find('\n', p)) != std::string::npos; p += 1 + pad.size()) v.insert(p + 1, pad);
      s += v;
    }
    return s + (items_.empty() ? "}" : "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}");
  }

  static std::string quote(const std::string& v) {
    std::string s = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') {
        s += '\\';
        s += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        s += buf;
      } else {
        s += c;
      }
    }
    return s + "\"";
  }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    // The shortest text that reads back as the same double (std::to_chars).
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

 private:
  JsonObject& put(const std::string& key, std::string value) {
    for (auto& kv : items_)
      if (kv.first == key) {
        kv.second = std::move(value);
        return *this;
      }
    items_.emplace_back(key, std::move(value));
    return *this;
  }
  std::vector<std::pair<std::string, std::string>> items_;
};

inline void write_json(const std::filesystem::path& path, const JsonObject& obj) {
  AtomicFile f(path);
  f.stream() << obj.str() << '\n';
  f.commit();
}

}  // namespace mps::io
