// Binary little-endian PLY of a Point_set_3, read and written in large blocks: CGAL 5.5's PLY reader
// and writer go through a virtual call and a stream read or write per value (about 130 and 150 MB/s).
// The result is the Point_set_3 that CGAL's reader gives (same property names, types and order) and
// the file that CGAL's writer gives (same header and bytes); files and point sets outside the common
// case (ascii, big endian, lists, other point types, ...) are left to CGAL: the functions say so by
// returning false before touching anything.

#ifndef RV3_TOOL_BINARY_PLY_H
#define RV3_TOOL_BINARY_PLY_H

#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rv3_tool {

namespace binary_ply {

/// the scalar PLY types, as CGAL's reader maps them to C++ types
enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64, unknown };

inline Type type_of(const std::string& t)
{
  if (t == "char" || t == "int8") return Type::int8;
  if (t == "uchar" || t == "uint8") return Type::uint8;
  if (t == "short" || t == "int16") return Type::int16;
  if (t == "ushort" || t == "uint16") return Type::uint16;
  if (t == "int" || t == "int32") return Type::int32;
  if (t == "uint" || t == "uint32") return Type::uint32;
  if (t == "float" || t == "float32") return Type::float32;
  if (t == "double" || t == "float64") return Type::float64;
  return Type::unknown;
}

inline std::size_t size_of(Type t)
{
  switch (t) {
    case Type::int8: case Type::uint8: return 1;
    case Type::int16: case Type::uint16: return 2;
    case Type::int32: case Type::uint32: case Type::float32: return 4;
    case Type::float64: return 8;
    default: return 0;
  }
}

inline bool is_real(Type t) { return t == Type::float32 || t == Type::float64; }

/// the PLY bytes are copied as they are: only on a little-endian machine
inline bool little_endian_host()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// Fresh memory costs a page fault per 4 KiB page at its first touch: about 9 us each on a virtual
/// machine, most of the time of reading 10^6 points. Asks Linux for 2 MiB pages (transparent huge
/// pages, in their default "madvise" mode) over an array reserved and not yet touched.
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t huge = std::uintptr_t(1) << 21;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint: errors ignored
#else
  (void)data;
  (void)bytes;
#endif
}

/// the same over the reserved storage of a Point_set_3 property
template <typename Map>
void advise_huge_pages(const Map& map, std::size_t capacity)
{
  if (capacity == 0) return;  // data() is &v[0]: a null reference without storage
  advise_huge_pages(static_cast<const void*>(map.data()), capacity * sizeof(typename Map::value_type));
}

/// calls `f(T())` for each scalar type a PLY property of a Point_set_3 may have, in the order CGAL's
/// writer tries them, until `f` returns true; `false` if it never does
template <typename F>
bool first_scalar_type(F&& f)
{
  return f(std::int8_t()) || f(std::uint8_t()) || f(std::int16_t()) || f(std::uint16_t()) || f(std::int32_t()) ||
         f(std::uint32_t()) || f(std::int64_t()) || f(std::uint64_t()) || f(float()) || f(double());
}

/// the property `name` advised if it has the C++ type T; `false` if it has another type
template <typename T, typename PointSet>
bool advise_property(const PointSet& points, const std::string& name)
{
  const auto found = points.template property_map<T>(name);
  if (found.second) advise_huge_pages(found.first, points.base().capacity());
  return found.second;
}

/// every property of `points`, reserved and not yet filled, of Point_set_3's own types and those a PLY holds
template <typename PointSet>
void advise_huge_pages(const PointSet& points)
{
  for (const std::string& name : points.base().properties())
    advise_property<typename PointSet::Index>(points, name) || advise_property<typename PointSet::Point_3>(points, name) ||
      advise_property<typename PointSet::Vector_3>(points, name) ||
      first_scalar_type([&](auto value) { return advise_property<decltype(value)>(points, name); });
}

struct Property
{
  std::string name;
  Type type = Type::unknown;
  std::size_t offset = 0;  // in the element's record
};

struct Element
{
  std::string name;
  std::size_t count = 0;
  std::size_t record = 0;  // bytes per item
  std::vector<Property> properties;
};

struct Header
{
  std::vector<Element> elements;
  std::streamoff body = 0;  // where the items start
};

/// Parses the header as CGAL's reader does (line by line, the first word of each line; unknown
/// keywords ignored). `false` for anything but a binary_little_endian 1.0 file of scalar properties
/// of known types, left to CGAL.
inline bool parse_header(std::istream& in, Header& h)
{
  std::string line, word;
  if (!std::getline(in, line) || !(std::istringstream(line) >> word) || word != "ply") return false;
  std::string format, version;
  if (!std::getline(in, line) || !(std::istringstream(line) >> word >> format >> version) ||
      format != "binary_little_endian" || version != "1.0")
    return false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) return false;  // CGAL refuses a blank line
    if (keyword == "end_header") {
      h.body = in.tellg();
      return h.body > 0;
    }
    if (keyword == "element") {
      Element e;
      if (!(words >> e.name >> e.count)) return false;
      h.elements.push_back(e);
    } else if (keyword == "property") {
      Property p;
      std::string type;
      if (!(words >> type >> p.name) || h.elements.empty()) return false;
      p.type = type_of(type);  // "list" is unknown too
      if (p.type == Type::unknown) return false;  // CGAL skips it without reading its bytes
      Element& e = h.elements.back();
      p.offset = e.record;
      e.record += size_of(p.type);
      e.properties.push_back(p);
    }
  }
  return false;  // no end_header
}

inline bool is_vertex(const Element& e) { return e.name == "vertex" || e.name == "vertices"; }

inline const Property* find(const Element& e, const std::string& name)
{
  for (const Property& p : e.properties)
    if (p.name == name) return &p;
  return nullptr;
}

/// `true` if the vertex properties are read by CGAL's Point_set_3 filler as this file does: x, y, z
/// all float or all double (else CGAL asserts), nx, ny, nz float or double and not double under
/// float points (same reason), distinct names other than Point_set_3's own "index", "point" and
/// "normal" (CGAL would merge or clash them). `normals`: the three of nx, ny, nz are there (one or
/// two of them alone are dropped, as CGAL does).
inline bool readable_vertices(const Element& e, bool& normals)
{
  std::set<std::string> names;
  for (const Property& p : e.properties)
    if (!names.insert(p.name).second || p.name == "index" || p.name == "point" || p.name == "normal") return false;
  const Property* x = find(e, "x");
  const Property* y = find(e, "y");
  const Property* z = find(e, "z");
  if (!x || !y || !z || !is_real(x->type) || y->type != x->type || z->type != x->type) return false;
  const Property* n[3] = {find(e, "nx"), find(e, "ny"), find(e, "nz")};
  normals = n[0] && n[1] && n[2];
  if (normals)
    for (const Property* p : n)
      if (!is_real(p->type) || (x->type == Type::float32 && p->type != Type::float32)) return false;
  return true;
}

/// x, y, z, nx, ny, nz: the point and the normal, never properties of their own (as in CGAL's reader)
inline bool is_coordinate(const std::string& name)
{
  return name == "x" || name == "y" || name == "z" || name == "nx" || name == "ny" || name == "nz";
}

template <typename T>
T load(const char* p)
{
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

inline double load_real(const char* p, Type t) { return t == Type::float32 ? double(load<float>(p)) : load<double>(p); }

/// copies one column of `count` records (starting at the point set's index `first`) into the point set
typedef std::function<void(const char* records, std::size_t first, std::size_t count)> Column_reader;

template <typename T, typename PointSet>
Column_reader property_reader(PointSet& points, const Property& p, std::size_t record)
{
  typename PointSet::template Property_map<T> map = points.template add_property_map<T>(p.name, T()).first;
  const std::size_t offset = p.offset;
  return [map, offset, record](const char* records, std::size_t first, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k)
      map[typename PointSet::Index(first + k)] = load<T>(records + k * record + offset);
  };
}

/// adds the Point_set_3 property of the C++ type CGAL's reader gives to the PLY type
template <typename PointSet>
Column_reader property_reader(PointSet& points, const Property& p, std::size_t record)
{
  switch (p.type) {
    case Type::int8: return property_reader<std::int8_t>(points, p, record);
    case Type::uint8: return property_reader<std::uint8_t>(points, p, record);
    case Type::int16: return property_reader<std::int16_t>(points, p, record);
    case Type::uint16: return property_reader<std::uint16_t>(points, p, record);
    case Type::int32: return property_reader<std::int32_t>(points, p, record);
    case Type::uint32: return property_reader<std::uint32_t>(points, p, record);
    case Type::float32: return property_reader<float>(points, p, record);
    default: return property_reader<double>(points, p, record);
  }
}

/// the three coordinates of x, y, z (or nx, ny, nz) into `map`, as doubles as CGAL does
template <typename Map>
Column_reader triple_reader(Map map, const Property* c[3], std::size_t record)
{
  typedef typename Map::value_type Value;
  typedef typename Map::key_type Index;
  const std::size_t o[3] = {c[0]->offset, c[1]->offset, c[2]->offset};
  const Type t[3] = {c[0]->type, c[1]->type, c[2]->type};
  return [map, o0 = o[0], o1 = o[1], o2 = o[2], t0 = t[0], t1 = t[1], t2 = t[2], record](
           const char* records, std::size_t first, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const char* r = records + k * record;
      map[Index(first + k)] = Value(load_real(r + o0, t0), load_real(r + o1, t1), load_real(r + o2, t2));
    }
  };
}

/// bytes of `count` items of `record` bytes added to `total`; `false` if that overflows
inline bool add_bytes(std::size_t count, std::size_t record, std::size_t& total)
{
  if (record != 0 && count > (SIZE_MAX - total) / record) return false;
  total += count * record;
  return true;
}

const std::size_t chunk_bytes = std::size_t(1) << 20;  // a block of records, about the size of a cache level

/// reads `count` records from `at` in blocks and hands each block to every column; throws on a short read
inline void read_records(std::istream& in, std::streamoff at, std::size_t count, std::size_t record,
                         const std::vector<Column_reader>& columns)
{
  in.clear();
  in.seekg(at);
  const std::size_t rows = (std::max)(std::size_t(1), chunk_bytes / record);
  std::vector<char> block(rows * record);
  for (std::size_t first = 0; first < count; first += rows) {
    const std::size_t n = (std::min)(rows, count - first);
    if (!in.read(block.data(), static_cast<std::streamsize>(n * record)))
      throw std::runtime_error("the binary PLY body is truncated at vertex " + std::to_string(first));
    for (const Column_reader& c : columns) c(block.data(), first, n);
  }
}

} // namespace binary_ply

/// Reads a binary little-endian PLY of vertices with scalar properties into the empty `points`, as
/// CGAL::IO::read_point_set() would. `false` (nothing done) for any other file or point set: CGAL's
/// reader is the one for it. Throws std::runtime_error if the file is shorter than its header announces.
template <typename Point, typename Vector>
bool read_binary_ply(const std::string& file, CGAL::Point_set_3<Point, Vector>& points)
{
  namespace B = binary_ply;
  if (!std::is_same<typename CGAL::Kernel_traits<Point>::Kernel::FT, double>::value || !B::little_endian_host())
    return false;
  if (!points.empty() || points.number_of_removed_points() != 0 || points.base().properties().size() != 2) return false;
  std::ifstream in(file, std::ios::binary);
  B::Header h;
  if (!in || !B::parse_header(in, h)) return false;
  const B::Element* vertices = nullptr;
  std::size_t before = 0, total = 0;  // bytes of the items before the vertices, of all items
  bool sized = true;
  for (const B::Element& e : h.elements) {
    if (B::is_vertex(e) && vertices) return false;  // CGAL would read both into the points
    if (B::is_vertex(e)) {
      vertices = &e;
      before = total;
    }
    sized = sized && B::add_bytes(e.count, e.record, total);
  }
  bool normals = false;
  if (!vertices || !B::readable_vertices(*vertices, normals)) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  const std::size_t body = end > h.body ? static_cast<std::size_t>(end - h.body) : 0;
  if (!sized || total > body)
    throw std::runtime_error("the binary PLY body is truncated: " + std::to_string(body) + " bytes for the " +
                             (sized ? std::to_string(total) : std::string("too many")) + " announced");
  const B::Element& v = *vertices;
  points.reserve(v.count);  // the properties added below get this capacity too
  std::vector<B::Column_reader> columns;
  for (const B::Property& p : v.properties)  // in the header's order, as CGAL adds them
    if (!B::is_coordinate(p.name)) columns.push_back(B::property_reader(points, p, v.record));
  const B::Property* xyz[3] = {B::find(v, "x"), B::find(v, "y"), B::find(v, "z")};
  columns.push_back(B::triple_reader(points.point_map(), xyz, v.record));
  if (normals) {  // CGAL adds the normal map after the other properties
    points.add_normal_map();
    const B::Property* n[3] = {B::find(v, "nx"), B::find(v, "ny"), B::find(v, "nz")};
    columns.push_back(B::triple_reader(points.normal_map(), n, v.record));
  }
  B::advise_huge_pages(points);
  points.resize(v.count);
  B::read_records(in, h.body + static_cast<std::streamoff>(before), v.count, v.record, columns);
  return true;
}

namespace binary_ply {

/// writes one column of `count` points (from `first`) into records of `record` bytes
template <typename PointSet>
using Column_writer = std::function<void(typename PointSet::const_iterator first, std::size_t count, char* records,
                                         std::size_t record)>;

/// the property `name` if it has the C++ type `Stored`, written as `Written` of PLY type `ply_type`
/// (CGAL writes 64-bit integers as 32-bit ones); `false` if it has another type
template <typename Stored, typename Written, typename PointSet>
bool add_column(const PointSet& points, const std::string& name, const char* ply_type, std::string& header,
                std::vector<Column_writer<PointSet> >& columns, std::size_t& record)
{
  const auto found = points.template property_map<Stored>(name);
  if (!found.second) return false;
  header += std::string("property ") + ply_type + " " + name + "\n";
  const auto map = found.first;
  const std::size_t offset = record;
  columns.push_back([map, offset](typename PointSet::const_iterator first, std::size_t count, char* records,
                                  std::size_t record) {
    for (std::size_t k = 0; k < count; ++k) {
      const Written value = static_cast<Written>(map[first[k]]);
      std::memcpy(records + k * record + offset, &value, sizeof(Written));
    }
  });
  record += sizeof(Written);
  return true;
}

/// the point or the normal as three doubles `prefix`x, `prefix`y, `prefix`z
template <typename Map, typename PointSet>
void add_triple(Map map, const std::string& prefix, std::string& header, std::vector<Column_writer<PointSet> >& columns,
                std::size_t& record)
{
  for (const char* c : {"x", "y", "z"}) header += "property double " + prefix + c + "\n";
  const std::size_t offset = record;
  columns.push_back([map, offset](typename PointSet::const_iterator first, std::size_t count, char* records,
                                  std::size_t record) {
    for (std::size_t k = 0; k < count; ++k) {
      const auto& p = map[first[k]];
      const double xyz[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      std::memcpy(records + k * record + offset, xyz, sizeof(xyz));
    }
  });
  record += 3 * sizeof(double);
}

/// the PLY name of a scalar type
template <typename T> const char* ply_type_name();
template <> inline const char* ply_type_name<std::int8_t>() { return "char"; }
template <> inline const char* ply_type_name<std::uint8_t>() { return "uchar"; }
template <> inline const char* ply_type_name<std::int16_t>() { return "short"; }
template <> inline const char* ply_type_name<std::uint16_t>() { return "ushort"; }
template <> inline const char* ply_type_name<std::int32_t>() { return "int"; }
template <> inline const char* ply_type_name<std::uint32_t>() { return "uint"; }
template <> inline const char* ply_type_name<float>() { return "float"; }
template <> inline const char* ply_type_name<double>() { return "double"; }

/// the type CGAL's writer writes a property of type T as: 64-bit integers as 32-bit ones
template <typename T>
using Written_as = typename std::conditional<std::is_same<T, std::int64_t>::value, std::int32_t,
                   typename std::conditional<std::is_same<T, std::uint64_t>::value, std::uint32_t, T>::type>::type;

/// one property of another name than point and normal, with the types CGAL's writer knows, in its
/// order; a property of another type is left out, as CGAL does (our curvature records, Booleans)
template <typename PointSet>
void add_property(const PointSet& points, const std::string& name, std::string& header,
                  std::vector<Column_writer<PointSet> >& columns, std::size_t& record)
{
  first_scalar_type([&](auto value) {
    typedef Written_as<decltype(value)> Written;
    return add_column<decltype(value), Written>(points, name, ply_type_name<Written>(), header, columns, record);
  });
}

} // namespace binary_ply

/// A column that an output adds to a point set's own: its name, its PLY type and its value at each
/// point (by position, from 0). write_binary_ply() writes it from `value_at` without a copy of the
/// cloud; `add_to()` adds it to a copy as a property (the path of the other formats).
template <typename PointSet>
struct Extra_column
{
  std::string name;
  const char* ply_type = "";
  std::size_t bytes = 0;
  std::function<void(std::size_t first, std::size_t count, char* records, std::size_t record, std::size_t offset)> write;
  std::function<void(PointSet& copy)> add_to;  // adds the property, with its values once the copy is filled
  std::function<void(PointSet& copy)> fill;
};

/// the column `name` of C++ type T (a type of ply_type_name()) whose value at point k is value_at(k)
template <typename T, typename PointSet, typename ValueAt>
Extra_column<PointSet> extra_column(const std::string& name, ValueAt value_at)
{
  Extra_column<PointSet> c;
  c.name = name;
  c.ply_type = binary_ply::ply_type_name<T>();
  c.bytes = sizeof(T);
  c.write = [value_at](std::size_t first, std::size_t count, char* records, std::size_t record, std::size_t offset) {
    for (std::size_t k = 0; k < count; ++k) {
      const T value = value_at(first + k);
      std::memcpy(records + k * record + offset, &value, sizeof(T));
    }
  };
  c.add_to = [name](PointSet& copy) { copy.template add_property_map<T>(name, T()); };
  c.fill = [name, value_at](PointSet& copy) {
    auto map = copy.template property_map<T>(name).first;
    std::size_t k = 0;
    for (typename PointSet::Index i : copy) map[i] = value_at(k++);
  };
  return c;
}

/// Writes `points` to `file` as the binary PLY that CGAL::IO::write_point_set() with
/// use_binary_mode(true) writes, in large blocks, followed by the columns `extra` (as if they were
/// properties added to the point set in their order; position k is the k-th point that is not
/// removed). `false` (nothing written) for point sets of another kernel than a double one (CGAL's
/// writer is the one for them) or with a property of the name of an extra column. Throws
/// std::runtime_error if the file cannot be written.
template <typename Point, typename Vector>
bool write_binary_ply(const std::string& file, const CGAL::Point_set_3<Point, Vector>& points,
                      const std::vector<Extra_column<CGAL::Point_set_3<Point, Vector> > >& extra = {})
{
  namespace B = binary_ply;
  typedef CGAL::Point_set_3<Point, Vector> Point_set;
  if (!std::is_same<typename CGAL::Kernel_traits<Point>::Kernel::FT, double>::value || !B::little_endian_host())
    return false;
  const std::vector<std::string> own = points.base().properties();
  for (const Extra_column<Point_set>& c : extra)
    if (std::find(own.begin(), own.end(), c.name) != own.end()) return false;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment Generated by the CGAL library\nelement vertex " +
                       std::to_string(points.number_of_points()) + "\n";
  std::vector<B::Column_writer<Point_set> > columns;
  std::size_t record = 0;
  for (const std::string& name : own) {  // in the order CGAL writes them
    if (name == "index") continue;
    if (name == "point") B::add_triple<typename Point_set::Point_map, Point_set>(points.point_map(), "", header, columns, record);
    else if (name == "normal" && !points.has_normal_map()) return false;  // a "normal" of another type
    else if (name == "normal") B::add_triple<typename Point_set::Vector_map, Point_set>(points.normal_map(), "n", header, columns, record);
    else B::add_property(points, name, header, columns, record);
  }
  for (const Extra_column<Point_set>& c : extra) {
    header += std::string("property ") + c.ply_type + " " + c.name + "\n";
    const std::size_t offset = record;
    const auto begin = points.begin();
    const auto write = c.write;
    columns.push_back([begin, write, offset](typename Point_set::const_iterator first, std::size_t count,
                                             char* records, std::size_t record) {
      write(std::size_t(first - begin), count, records, record, offset);
    });
    record += c.bytes;
  }
  header += "end_header\n";
  std::ofstream out(file, std::ios::binary);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  const std::size_t rows = (std::max)(std::size_t(1), B::chunk_bytes / (std::max)(record, std::size_t(1)));
  std::vector<char> block(rows * record);
  const std::size_t count = points.number_of_points();
  for (std::size_t first = 0; first < count && out; first += rows) {
    const std::size_t n = (std::min)(rows, count - first);
    for (const B::Column_writer<Point_set>& c : columns) c(points.begin() + first, n, block.data(), record);
    out.write(block.data(), static_cast<std::streamsize>(n * record));
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + file + "'");
  return true;
}

namespace binary_ply {

/// adds to `to` the property `name` of `from` if it has the C++ type T, and the copy of its values
/// to `fills`; `false` if it has another type
template <typename T, typename PointSet>
bool copy_column(const PointSet& from, PointSet& to, const std::string& name, std::vector<std::function<void()> >& fills)
{
  const auto source = from.template property_map<T>(name);
  if (!source.second) return false;
  auto target = to.template add_property_map<T>(name, T()).first;
  fills.push_back([&from, source, target]() mutable {
    std::size_t k = 0;
    for (typename PointSet::Index i : from) target[typename PointSet::Index(k++)] = source.first[i];
  });
  return true;
}

/// the types CGAL's PLY writer writes, in the order it tries them
template <typename PointSet>
void copy_ply_property(const PointSet& from, PointSet& to, const std::string& name, std::vector<std::function<void()> >& fills)
{
  first_scalar_type([&](auto value) { return copy_column<decltype(value)>(from, to, name, fills); });
}

} // namespace binary_ply

/// The points of `from` (removed ones apart) with the properties a PLY file holds, those CGAL's
/// writer writes, in their order: the copy an output adds its columns to, which is written as `from`
/// would be. Other properties (the program's curvature records, about 110 bytes a point; Booleans)
/// are left out: copying them is most of the time of writing a cloud. `add_columns` adds the
/// output's own properties (after those, in its order) before the storage is filled, so that they
/// get huge pages too.
template <typename Point, typename Vector, typename AddColumns>
CGAL::Point_set_3<Point, Vector> ply_copy(const CGAL::Point_set_3<Point, Vector>& from, const AddColumns& add_columns)
{
  namespace B = binary_ply;
  typedef CGAL::Point_set_3<Point, Vector> Point_set;
  const std::size_t n = from.number_of_points();
  Point_set to;
  to.reserve(n);  // the properties added below get this capacity too
  std::vector<std::function<void()> > fills;
  for (const std::string& name : from.base().properties()) {
    if (name == "index" || name == "point") continue;  // every point set has them first
    if (name == "normal" && from.has_normal_map()) {
      to.add_normal_map();
      fills.push_back([&]() {
        std::size_t k = 0;
        for (typename Point_set::Index i : from) to.normal(typename Point_set::Index(k++)) = from.normal(i);
      });
    } else {
      B::copy_ply_property(from, to, name, fills);
    }
  }
  add_columns(to);
  B::advise_huge_pages(to);
  to.resize(n);
  std::size_t k = 0;
  for (typename Point_set::Index i : from) to.point(typename Point_set::Index(k++)) = from.point(i);
  for (const std::function<void()>& fill : fills) fill();
  return to;
}

template <typename Point, typename Vector>
CGAL::Point_set_3<Point, Vector> ply_copy(const CGAL::Point_set_3<Point, Vector>& from)
{
  return ply_copy(from, [](CGAL::Point_set_3<Point, Vector>&) {});
}

} // namespace rv3_tool

#endif // RV3_TOOL_BINARY_PLY_H
