// The JSON summary of a run: a flat writer for nested objects of numbers, strings and Booleans.

#ifndef RV3_TOOL_JSON_WRITER_H
#define RV3_TOOL_JSON_WRITER_H

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace rv3_tool {

class Json_writer
{
public:
  Json_writer() { out_ << "{"; first_.push_back(true); }

  void begin(const std::string& key) { separate(); out_ << quoted(key) << ": {"; first_.push_back(true); }
  void end() { first_.pop_back(); out_ << "\n" << indent() << "}"; }
  void value(const std::string& key, const std::string& v) { separate(); out_ << quoted(key) << ": " << quoted(v); }
  void value(const std::string& key, const char* v) { value(key, std::string(v)); }
  void value(const std::string& key, bool v) { separate(); out_ << quoted(key) << ": " << (v ? "true" : "false"); }
  void value(const std::string& key, double v)
  {
    separate();
    out_ << quoted(key) << ": ";
    if (!std::isfinite(v)) { out_ << "null"; return; }  // JSON has no infinity
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    out_ << buffer;
  }
  void value(const std::string& key, std::size_t v) { separate(); out_ << quoted(key) << ": " << v; }
  void value(const std::string& key, int v) { separate(); out_ << quoted(key) << ": " << v; }
  void value(const std::string& key, unsigned int v) { value(key, static_cast<std::size_t>(v)); }

  std::string str() const { return out_.str() + "\n}\n"; }

private:
  void separate()
  {
    out_ << (first_.back() ? "\n" : ",\n") << indent();
    first_.back() = false;
  }
  std::string indent() const { return std::string(2 * first_.size(), ' '); }
  static std::string quoted(const std::string& s)
  {
    std::string q = "\"";
    for (const char c : s) {
      if (c == '"' || c == '\\') { q += '\\'; q += c; }
      else if (static_cast<unsigned char>(c) < 0x20) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
        q += buffer;
      } else q += c;
    }
    return q + "\"";
  }

  std::ostringstream out_;
  std::vector<bool> first_;
};

} // namespace rv3_tool

#endif // RV3_TOOL_JSON_WRITER_H
