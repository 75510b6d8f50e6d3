// The JSON summary of a run: nested objects of numbers, strings, Booleans and lists of strings, in the order they are
// written, on nlohmann::json (Debian: nlohmann-json3-dev).

#ifndef RV3_TOOL_JSON_WRITER_H
#define RV3_TOOL_JSON_WRITER_H

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace rv3_tool {

class Json_writer
{
public:
  Json_writer() : open_{&root_} {}

  /// opens the object `key` in the current one; end() closes it
  void begin(const std::string& key)
  {
    nlohmann::ordered_json& object = current()[key];
    object = nlohmann::ordered_json::object();
    open_.push_back(&object);
  }
  void end() { open_.pop_back(); }

  void value(const std::string& key, const std::string& v) { current()[key] = v; }
  void value(const std::string& key, const char* v) { current()[key] = std::string(v); }
  void value(const std::string& key, bool v) { current()[key] = v; }
  void value(const std::string& key, double v)
  {
    if (std::isfinite(v)) current()[key] = v;
    else current()[key] = nullptr;  // JSON has no infinity
  }
  void value(const std::string& key, std::size_t v) { current()[key] = v; }
  void value(const std::string& key, int v) { current()[key] = v; }
  void value(const std::string& key, unsigned int v) { current()[key] = v; }
  void value(const std::string& key, const std::vector<std::string>& v) { current()[key] = v; }

  /// the summary, indented by 2; bytes of a string that are no UTF-8 (a file name) become U+FFFD
  std::string str() const
  {
    return root_.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  }

private:
  nlohmann::ordered_json& current() { return *open_.back(); }

  nlohmann::ordered_json root_ = nlohmann::ordered_json::object();
  std::vector<nlohmann::ordered_json*> open_;  // the objects begun and not ended, root first
};

} // namespace rv3_tool

#endif // RV3_TOOL_JSON_WRITER_H
