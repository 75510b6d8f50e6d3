// A check of PLY files before CGAL 5.5's PLY reader sees them: the reader trusts the header, and
// crashes, hangs or allocates gigabytes on small malformed files (found by the fuzzer,
// test/Ridge_valley_3/fuzz/regressions/read_point_cloud/).

#ifndef RV3_TOOL_PLY_HEADER_CHECK_H
#define RV3_TOOL_PLY_HEADER_CHECK_H

#include <CGAL/IO/io.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rv3_tool {

/// an unreadable, malformed or empty input: exit code 3
struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

inline bool is_float_type(const std::string& t)
{
  return t == "float" || t == "float32" || t == "double" || t == "float64";
}

/// Reads one ascii value of PLY type `type` exactly as CGAL 5.5's PLY reader does (characters as
/// short integers, the others with operator>> or CGAL::IO::iformat()), so that the stream stops where
/// CGAL's stops; `value` gets the integer CGAL gets (0 for floating-point types). `false` if it fails.
inline bool read_ascii_number(std::istream& in, const std::string& type, long long& value)
{
  auto as = [&](auto t) {
    if (!(in >> t)) return false;
    value = static_cast<long long>(t);
    return true;
  };
  if (type == "char" || type == "int8") { short s; if (!(in >> s)) return false; value = static_cast<signed char>(s); return true; }
  if (type == "uchar" || type == "uint8") { unsigned short s; if (!(in >> s)) return false; value = static_cast<unsigned char>(s); return true; }
  if (type == "short" || type == "int16") return as(std::int16_t());
  if (type == "ushort" || type == "uint16") return as(std::uint16_t());
  if (type == "int" || type == "int32") return as(std::int32_t());
  if (type == "uint" || type == "uint32") return as(std::uint32_t());
  value = 0;
  if (type == "float" || type == "float32") { float f; return static_cast<bool>(in >> CGAL::IO::iformat(f)); }
  double d;
  return static_cast<bool>(in >> CGAL::IO::iformat(d));
}

/// CGAL 5.5's PLY reader trusts the header: a "property" line before any "element" line crashes it
/// (back() of an empty vector), an element without property is looped over for its whole count (a
/// hang; "-5" reads as 2^64 - 5), a vertex element without x, y, z gives points at the origin, and
/// the vertex count and the list sizes are allocated before anything is read (a 4-byte list size
/// of 2^32 - 1 allocates and fills gigabytes). Checks what it would trust; throws Input_error.
inline void check_ply_file(const std::string& file)
{
  struct Property
  {
    std::string name, type, count_type;  // type: of the value or of a list's items
    int size = 0, count_size = 0;
    bool count_signed = false;
  };
  struct Element { std::string name; unsigned long long count = 0; std::vector<Property> properties; };
  auto type_size = [](const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;  // unknown: CGAL ignores the property
  };
  const std::string where = "'" + file + "': ";
  std::ifstream in(file, std::ios::binary);
  std::vector<Element> elements;
  std::string line, format;
  bool ended = false;
  for (std::size_t number = 1; !ended && std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword;
    if (number <= 2) {  // signature and format: CGAL checks them
      if (number == 2) words >> keyword >> format;
      continue;
    }
    if (!(words >> keyword)) return;  // CGAL rejects the header
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "element") {
      Element e;
      std::string count;
      if (!(words >> e.name >> count)) return;
      if (count.size() > 19 || count.find_first_not_of("0123456789") != std::string::npos)
        throw Input_error(where + "PLY element '" + e.name + "' has a bad count '" + count + "'");
      e.count = std::stoull(count);
      elements.push_back(e);
    } else if (keyword == "property") {
      Property p;
      std::string type;
      if (!(words >> type >> p.name)) return;
      if (elements.empty()) throw Input_error(where + "PLY property '" + p.name + "' comes before any element");
      if (type == "list") {  // "property list <count type> <item type> <name>"
        p.count_type = p.name;
        if (!(words >> p.type >> p.name)) return;
        p.size = type_size(p.type);
        if (!is_float_type(p.count_type)) p.count_size = type_size(p.count_type);
        p.count_signed = p.count_type == "char" || p.count_type == "int8" || p.count_type == "short" ||
                         p.count_type == "int16" || p.count_type == "int" || p.count_type == "int32";
        if (p.count_size == 0) p.size = 0;  // CGAL ignores it
      } else {
        p.type = type;
        p.size = type_size(type);
      }
      if (p.size > 0) elements.back().properties.push_back(p);
    }
  }
  // without end_header CGAL reads the body from a failed stream: list sizes then are uninitialised values
  if (!ended) throw Input_error(where + "the PLY header has no end_header line");
  const bool ascii = format == "ascii";
  const bool big_endian = format == "binary_big_endian";
  const std::streamoff header = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  const unsigned long long body = static_cast<unsigned long long>(end - header);
  bool wide_lists = false, lists = false;
  unsigned long long least = 0;  // bytes the announced items need at least
  for (const Element& e : elements) {
    bool x = false, y = false, z = false;
    unsigned long long item = 0;
    for (const Property& p : e.properties) {
      item += ascii ? 2 : (p.count_size > 0 ? p.count_size : p.size);  // ascii: a digit and a separator
      wide_lists = wide_lists || p.count_size > 2;
      lists = lists || p.count_size > 0;
      x = x || (p.name == "x" && p.count_size == 0);
      y = y || (p.name == "y" && p.count_size == 0);
      z = z || (p.name == "z" && p.count_size == 0);
    }
    if ((e.name == "vertex" || e.name == "vertices") && !(x && y && z))
      throw Input_error(where + "the PLY vertices have no x, y, z properties");
    if (e.count == 0) continue;
    if (item == 0) throw Input_error(where + "PLY element '" + e.name + "' has no property");
    const unsigned long long room = ascii ? body + 1 : body;  // ascii: the last value needs no separator
    if (e.count > room / item || least + e.count * item > room)
      throw Input_error(where + "truncated: PLY element '" + e.name + "' announces " + std::to_string(e.count) +
                        " items, the file cannot hold them");
    least += e.count * item;
  }
  // the list sizes, read as CGAL will, each checked against what is left (a size that cannot be read
  // is an uninitialised value for CGAL): binary files need it for 4-byte sizes only (the smaller ones
  // allocate at most 512 KiB); in ascii files a value CGAL reads differently from a whitespace-separated
  // word ("3+300000000" is the double 3, then the size 300000000) shifts every size after it
  if (ascii ? !lists : !wide_lists) return;
  in.clear();
  in.seekg(header);
  for (const Element& e : elements)
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        const std::streamoff at = in.tellg();
        const std::string truncated = where + "truncated in PLY element '" + e.name + "'";
        if (!in || at > end) throw Input_error(truncated);
        const unsigned long long left = static_cast<unsigned long long>(end - at);
        unsigned long long items = 1;
        if (p.count_size > 0) {
          long long n = 0;
          if (ascii) {
            if (!read_ascii_number(in, p.count_type, n)) throw Input_error(truncated);
          } else {
            unsigned char b[4] = {0, 0, 0, 0};
            if (!in.read(reinterpret_cast<char*>(b), p.count_size)) throw Input_error(truncated);
            unsigned long long u = 0;
            for (int k = 0; k < p.count_size; ++k) u = (u << 8) | b[big_endian ? k : p.count_size - 1 - k];
            const unsigned long long sign = 1ull << (8 * p.count_size - 1);
            n = p.count_signed && (u & sign) ? -1 : static_cast<long long>(u);
          }
          if (n < 0) throw Input_error(where + "PLY list '" + p.name + "' has a negative size");
          items = static_cast<unsigned long long>(n);
          if (items > left / (ascii ? 2 : static_cast<unsigned long long>(p.size)) + 1)
            throw Input_error(where + "truncated: PLY list '" + p.name + "' announces " + std::to_string(items) +
                              " values, the file cannot hold them");
        }
        if (ascii) {
          long long ignored = 0;
          for (unsigned long long k = 0; k < items; ++k)
            if (!read_ascii_number(in, p.type, ignored)) return;  // CGAL stops at this property: nothing more allocated
        } else {
          in.seekg(static_cast<std::streamoff>(items * static_cast<unsigned long long>(p.size)), std::ios::cur);
        }
      }
}

} // namespace rv3_tool

#endif // RV3_TOOL_PLY_HEADER_CHECK_H
