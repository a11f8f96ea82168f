#pragma once
/// @file report.hpp
/// The results as one flat JSON object (numbers and strings; a non-finite number is written
/// as null, so a reader cannot mistake it for a measurement) and as a human table.

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace flatarm::bench {

class Report {
 public:
  void number(const std::string& key, double v) { entries_.push_back({key, format_number(v), true}); }
  void text(const std::string& key, const std::string& v) { entries_.push_back({key, quote(v), false}); }

  bool write_json(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return false;
    std::fputs("{\n", f);
    for (std::size_t i = 0; i < entries_.size(); ++i)
      std::fprintf(f, "  %s: %s%s\n", quote(entries_[i].key).c_str(), entries_[i].value.c_str(),
                   i + 1 < entries_.size() ? "," : "");
    std::fputs("}\n", f);
    return std::fclose(f) == 0;
  }

 private:
  struct Entry {
    std::string key, value;
    bool numeric;
  };
  static std::string format_number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }
  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
      if (ch == '"' || ch == '\\') {
        out += '\\';
        out += ch;
      } else if (static_cast<unsigned char>(ch) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", ch);
        out += buf;
      } else {
        out += ch;
      }
    }
    return out + "\"";
  }
  std::vector<Entry> entries_;
};

}  // namespace flatarm::bench
