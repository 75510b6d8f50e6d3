// The binary PLY reader and writer of ridge_valley_3 against CGAL's own: the same bytes written, the
// same Point_set_3 read (property names, types, order, values bit for bit), and the files they
// leave to CGAL (ascii, big endian, lists) still read right through read_point_cloud().

#include <rv3_tool/binary_ply.h>
#include <rv3_tool/files.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;

static int failures = 0;

static void check(bool ok, const std::string& what)
{
  if (!ok) {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

static std::string work_file(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("rv3_test_binary_ply_" + name)).string();
}

static std::string contents(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// the C++ type of a property, among those a PLY can hold and a few others
static std::string type_name(const Point_set& s, const std::string& name)
{
  if (name == "index") return "index";
  if (name == "point") return "point";
  if (name == "normal") return "normal";
  if (s.property_map<std::int8_t>(name).second) return "int8";
  if (s.property_map<std::uint8_t>(name).second) return "uint8";
  if (s.property_map<std::int16_t>(name).second) return "int16";
  if (s.property_map<std::uint16_t>(name).second) return "uint16";
  if (s.property_map<std::int32_t>(name).second) return "int32";
  if (s.property_map<std::uint32_t>(name).second) return "uint32";
  if (s.property_map<std::int64_t>(name).second) return "int64";
  if (s.property_map<float>(name).second) return "float";
  if (s.property_map<double>(name).second) return "double";
  if (s.property_map<bool>(name).second) return "bool";
  return "other";
}

template <typename T>
static bool same_values(const Point_set& a, const Point_set& b, const std::string& name)
{
  const auto ma = a.property_map<T>(name).first;
  const auto mb = b.property_map<T>(name).first;
  auto ib = b.begin();
  for (auto ia = a.begin(); ia != a.end(); ++ia, ++ib)
    if (std::memcmp(&ma[*ia], &mb[*ib], sizeof(T)) != 0) return false;
  return true;
}

static bool same_triples(const Point_set& a, const Point_set& b, bool normals)
{
  auto ib = b.begin();
  for (auto ia = a.begin(); ia != a.end(); ++ia, ++ib) {
    const double u[3] = {normals ? a.normal(*ia).x() : a.point(*ia).x(), normals ? a.normal(*ia).y() : a.point(*ia).y(),
                         normals ? a.normal(*ia).z() : a.point(*ia).z()};
    const double v[3] = {normals ? b.normal(*ib).x() : b.point(*ib).x(), normals ? b.normal(*ib).y() : b.point(*ib).y(),
                         normals ? b.normal(*ib).z() : b.point(*ib).z()};
    if (std::memcmp(u, v, sizeof(u)) != 0) return false;
  }
  return true;
}

/// same points, same property names (in the same order if `ordered`), same types, same values bit for bit
static bool same_point_sets(const Point_set& a, const Point_set& b, const std::string& what, bool ordered = true)
{
  std::vector<std::string> pa = a.base().properties(), pb = b.base().properties();
  if (!ordered) {
    std::sort(pa.begin(), pa.end());
    std::sort(pb.begin(), pb.end());
  }
  bool ok = a.number_of_points() == b.number_of_points() && pa == pb;
  for (std::size_t k = 0; ok && k < pa.size(); ++k) {
    const std::string t = type_name(a, pa[k]);
    ok = t == type_name(b, pa[k]);
    if (!ok) break;
    if (t == "point") ok = same_triples(a, b, false);
    else if (t == "normal") ok = same_triples(a, b, true);
    else if (t == "int8") ok = same_values<std::int8_t>(a, b, pa[k]);
    else if (t == "uint8") ok = same_values<std::uint8_t>(a, b, pa[k]);
    else if (t == "int16") ok = same_values<std::int16_t>(a, b, pa[k]);
    else if (t == "uint16") ok = same_values<std::uint16_t>(a, b, pa[k]);
    else if (t == "int32") ok = same_values<std::int32_t>(a, b, pa[k]);
    else if (t == "uint32") ok = same_values<std::uint32_t>(a, b, pa[k]);
    else if (t == "float") ok = same_values<float>(a, b, pa[k]);
    else if (t == "double") ok = same_values<double>(a, b, pa[k]);
  }
  if (!ok) {
    std::cerr << what << ": point sets differ; properties:";
    for (const std::string& p : pa) std::cerr << " " << p << ":" << type_name(a, p);
    std::cerr << " /";
    for (const std::string& p : pb) std::cerr << " " << p << ":" << type_name(b, p);
    std::cerr << "\n";
  }
  return ok;
}

/// random bits: NaNs and infinities of the floats too, unless `finite` (ascii cannot hold them)
template <typename T, typename Random>
static void random_property(Point_set& s, const std::string& name, Random& random, bool finite = false)
{
  auto map = s.add_property_map<T>(name, T()).first;
  for (Point_set::Index i : s) {
    T value;
    std::uint64_t bits = random();
    if constexpr (std::is_same<T, bool>::value) bits &= 1;  // a bool holds 0 or 1 only
    std::memcpy(&value, &bits, sizeof(T));
    if (finite && std::is_floating_point<T>::value && !std::isfinite(static_cast<double>(value)))
      value = static_cast<T>(bits % 1000) / static_cast<T>(7);
    map[i] = value;
  }
}

/// random points, normals and properties of every PLY type (in a mixed order)
static Point_set random_cloud(std::size_t n, bool normals, unsigned seed, bool finite = false)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-10., 10.);
  Point_set s;
  if (normals) s.add_normal_map();
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = *s.insert(Point(u(random), u(random), u(random)));
    if (normals) s.normal(i) = Vector(u(random), u(random), u(random));
  }
  random_property<float>(s, "mean_curvature", random, finite);
  random_property<std::uint8_t>(s, "red", random, finite);
  random_property<double>(s, "weight", random, finite);
  random_property<std::int32_t>(s, "feature_type", random, finite);
  random_property<std::int8_t>(s, "sign", random, finite);
  random_property<std::int16_t>(s, "short", random, finite);
  random_property<std::uint16_t>(s, "ushort", random, finite);
  random_property<std::uint32_t>(s, "uint", random, finite);
  return s;
}

static bool cgal_read(const std::string& file, Point_set& s)
{
  std::ostringstream quiet;
  std::streambuf* previous = std::cerr.rdbuf(quiet.rdbuf());
  const bool ok = CGAL::IO::read_point_set(file, s);
  std::cerr.rdbuf(previous);
  return ok;
}

static void cgal_write(const std::string& file, const Point_set& s, bool binary)
{
  Point_set copy = s;  // CGAL 5.5's write_point_set() takes a non-const point set
  CGAL::IO::write_point_set(file, copy, CGAL::parameters::use_binary_mode(binary).stream_precision(17));
}

/// our writer: CGAL's bytes, and CGAL's reader gives the cloud back
static void test_writer()
{
  for (const bool normals : {true, false}) {
    const Point_set s = random_cloud(5000, normals, normals ? 1 : 2);
    const std::string ours = work_file("ours.ply"), theirs = work_file("theirs.ply");
    check(rv3_tool::write_binary_ply(ours, s), "our writer takes a double point set");
    cgal_write(theirs, s, true);
    check(contents(ours) == contents(theirs), "our binary PLY has CGAL's bytes");
    Point_set back;
    check(cgal_read(ours, back), "CGAL reads our binary PLY");
    // CGAL's reader adds the normal map after the other properties: the order is CGAL's own round trip's
    check(same_point_sets(s, back, "written by us, read by CGAL", false), "CGAL reads back what we wrote");
  }
  // types CGAL leaves out (bool, a struct) or narrows (64-bit integers), removed points, no point
  Point_set s = random_cloud(300, true, 3);
  std::mt19937_64 random(4);
  random_property<std::int64_t>(s, "wide", random);
  random_property<std::uint64_t>(s, "uwide", random);
  random_property<bool>(s, "is_feature", random);
  s.add_property_map<std::string>("label", "a");
  for (int k = 0; k < 10; ++k) s.remove(s.begin() + 7 * k);
  const std::string ours = work_file("ours.ply"), theirs = work_file("theirs.ply");
  check(rv3_tool::write_binary_ply(ours, s), "our writer takes a point set with other types");
  cgal_write(theirs, s, true);
  check(contents(ours) == contents(theirs), "our binary PLY has CGAL's bytes with other types and removed points");
  const Point_set copy = rv3_tool::ply_copy(s);
  check(copy.number_of_removed_points() == 0 && !copy.property_map<std::string>("label").second && !copy.property_map<bool>("is_feature").second, "ply_copy() keeps what a PLY holds");
  check(rv3_tool::write_binary_ply(ours, copy) && contents(ours) == contents(theirs), "ply_copy() is written as the original");
  // columns added by the writer, by position: the bytes of CGAL's writer on a copy that has them as properties
  std::vector<float> f(s.number_of_points());
  std::vector<int> g(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) { f[k] = float(k) * 0.25f - 3.f; g[k] = int(k % 7) - 3; }
  const std::vector<rv3_tool::Extra_column<Point_set> > extra = {
    rv3_tool::extra_column<float, Point_set>("fcol", [&f](std::size_t k) { return f[k]; }),
    rv3_tool::extra_column<int, Point_set>("icol", [&g](std::size_t k) { return g[k]; })};
  Point_set with = rv3_tool::ply_copy(s);
  auto fmap = with.add_property_map<float>("fcol", 0.f).first;
  auto gmap = with.add_property_map<int>("icol", 0).first;
  std::size_t k = 0;
  for (Point_set::Index i : with) { fmap[i] = f[k]; gmap[i] = g[k]; ++k; }
  cgal_write(theirs, with, true);
  check(rv3_tool::write_binary_ply(ours, s, extra) && contents(ours) == contents(theirs),
        "extra columns: CGAL's bytes of the point set with them as properties");
  const std::string through = work_file("through.ply");
  rv3_tool::write_point_cloud(through, "", s, extra, false);
  check(contents(through) == contents(theirs), "write_point_cloud with extra columns writes the same bytes");
  check(!rv3_tool::write_binary_ply(ours, with, extra), "extra columns of a name the point set has: left to the copy");
  const Point_set empty;
  check(rv3_tool::write_binary_ply(ours, empty), "our writer takes an empty point set");
  cgal_write(theirs, empty, true);
  check(contents(ours) == contents(theirs), "our binary PLY of no point has CGAL's bytes");
  bool thrown = false;
  try {
    rv3_tool::write_binary_ply(work_file("no_such_directory/x.ply"), s);
  } catch (const std::runtime_error&) {
    thrown = true;
  }
  check(thrown, "our writer reports a file it cannot write");
}

/// our reader gives the Point_set_3 CGAL's reader gives
static void test_reader()
{
  for (const bool normals : {true, false}) {
    const Point_set s = random_cloud(5000, normals, normals ? 5 : 6);
    const std::string file = work_file("cgal.ply");
    cgal_write(file, s, true);
    Point_set ours, theirs;
    check(rv3_tool::read_binary_ply(file, ours), "our reader takes CGAL's binary PLY");
    check(cgal_read(file, theirs), "CGAL reads its binary PLY");
    check(same_point_sets(ours, theirs, "CGAL's file, read by us and by CGAL"), "we read what CGAL reads");
    check(same_point_sets(ours, s, "written by CGAL, read by us", false), "we read what CGAL wrote");
  }
}

/// a PLY written by hand: `header` (without its first two lines), then `body`
static std::string hand_file(const std::string& name, const std::string& format, const std::string& header,
                             const std::string& body)
{
  const std::string file = work_file(name);
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat " << format << " 1.0\n" << header << "end_header\n" << body;
  return file;
}

template <typename T>
static void append(std::string& body, T value, bool big_endian = false)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  body.append(bytes, sizeof(T));
}

/// reads `file` with read_point_cloud() and with CGAL: the same point set, `fast` telling whether our
/// reader took it; returns the point set
static Point_set read_both(const std::string& file, bool fast, const std::string& what)
{
  Point_set probe, ours, theirs;
  bool taken = false;
  try {
    taken = rv3_tool::read_binary_ply(file, probe);
  } catch (const std::exception&) {
    taken = true;
  }
  check(taken == fast, what + (fast ? ": our reader takes it" : ": left to CGAL"));
  try {
    rv3_tool::read_point_cloud(file, ours);
  } catch (const std::exception& e) {
    check(false, what + ": read_point_cloud: " + e.what());
  }
  check(cgal_read(file, theirs), what + ": CGAL reads it");
  check(same_point_sets(ours, theirs, what), what + ": the same point set as CGAL's");
  return ours;
}

/// float points and normals, the other type spellings, elements before and after the vertices
static void test_hand_written()
{
  const std::string header =
    "comment a comment\nelement camera 2\nproperty uchar id\nelement vertex 3\nproperty float32 x\nproperty float y\n"
    "property float z\nproperty int8 a\nproperty float nx\nproperty uint16 b\nproperty float ny\nproperty float nz\n"
    "property float64 c\nproperty uint32 d\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n";
  std::string body;
  append<std::uint8_t>(body, 7);
  append<std::uint8_t>(body, 8);
  for (int k = 0; k < 3; ++k) {
    append<float>(body, 1.5f + k);
    append<float>(body, -2.25f * k);
    append<float>(body, 0.1f * k);
    append<std::int8_t>(body, static_cast<std::int8_t>(-100 + k));
    append<float>(body, 0.f);
    append<std::uint16_t>(body, static_cast<std::uint16_t>(60000 + k));
    append<float>(body, 0.6f);
    append<float>(body, 0.8f);
    append<double>(body, 1e300 * k);
    append<std::uint32_t>(body, 4000000000u + k);
  }
  append<std::int32_t>(body, 0);
  append<std::int32_t>(body, 1);
  const Point_set s = read_both(hand_file("hand.ply", "binary_little_endian", header, body), true, "float points, elements around");
  check(s.size() == 3 && s.point(*(s.begin() + 2)) == Point(3.5f, -4.5f, 0.2f), "float points read as CGAL reads them");
  // nx alone: no normal map, nx no property (as in CGAL)
  std::string partial;
  for (int k = 0; k < 2; ++k) {
    append<double>(partial, k);
    append<double>(partial, 1.);
    append<double>(partial, 2.);
    append<double>(partial, 0.5);
  }
  read_both(hand_file("partial.ply", "binary_little_endian", "element vertex 2\nproperty double x\nproperty double y\n"
                                                             "property double z\nproperty double nx\n", partial),
            true, "nx without ny, nz");
  // big endian: left to CGAL, read right
  std::string big;
  for (int k = 0; k < 2; ++k) {
    append<double>(big, 1. + k, true);
    append<double>(big, 2., true);
    append<double>(big, 3., true);
    append<std::int16_t>(big, -300, true);
  }
  const Point_set b = read_both(hand_file("big.ply", "binary_big_endian",
                                          "element vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                                          "property short s\n", big),
                                false, "big endian");
  check(b.size() == 2 && b.point(*(b.begin() + 1)) == Point(2., 2., 3.) &&
          b.property_map<std::int16_t>("s").first[*b.begin()] == -300,
        "big endian values");
  // a vertex list property, then faces: left to CGAL, read right
  std::string lists;
  for (int k = 0; k < 3; ++k) {
    append<double>(lists, k);
    append<double>(lists, 0.);
    append<double>(lists, 1.);
    append<std::uint8_t>(lists, 2);
    append<std::int32_t>(lists, k);
    append<std::int32_t>(lists, -k);
    append<float>(lists, 0.25f * k);
  }
  append<std::uint8_t>(lists, 3);
  for (int k = 0; k < 3; ++k) append<std::int32_t>(lists, k);
  const Point_set l = read_both(hand_file("lists.ply", "binary_little_endian",
                                          "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                                          "property list uchar int neighbours\nproperty float f\nelement face 1\n"
                                          "property list uchar int vertex_indices\n", lists),
                                false, "lists");
  check(l.size() == 3 && l.point(*(l.begin() + 2)) == Point(2., 0., 1.) &&
          l.property_map<float>("f").first[*(l.begin() + 1)] == 0.25f,
        "values after a list");
}

static void test_fallbacks()
{
  const Point_set s = random_cloud(200, true, 7, true);
  // ascii: left to CGAL
  const std::string ascii = work_file("ascii.ply");
  cgal_write(ascii, s, false);
  read_both(ascii, false, "ascii");
  // truncated: refused
  const std::string full = work_file("full.ply"), cut = work_file("cut.ply");
  cgal_write(full, s, true);
  const std::string bytes = contents(full);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  Point_set t;
  bool thrown = false;
  try {
    rv3_tool::read_binary_ply(cut, t);
  } catch (const std::runtime_error&) {
    thrown = true;
  }
  check(thrown, "our reader refuses a truncated body");
  thrown = false;
  Point_set u;
  try {
    rv3_tool::read_point_cloud(cut, u);
  } catch (const rv3_tool::Input_error&) {
    thrown = true;
  }
  check(thrown, "read_point_cloud refuses a truncated body");
  // a point set that is not empty is left to CGAL
  Point_set filled = s;
  check(!rv3_tool::read_binary_ply(full, filled), "our reader leaves a filled point set to CGAL");
  // the program's writer path: write_point_cloud gives CGAL's bytes
  const std::string through = work_file("through.ply");
  Point_set copy = s;
  rv3_tool::write_point_cloud(through, "", copy, false);
  check(contents(through) == bytes, "write_point_cloud writes CGAL's binary bytes");
}

int main()
{
  test_writer();
  test_reader();
  test_hand_written();
  test_fallbacks();
  for (const char* f : {"ours.ply", "theirs.ply", "cgal.ply", "hand.ply", "partial.ply", "big.ply", "lists.ply",
                        "ascii.ply", "full.ply", "cut.ply", "through.ply"})
    std::filesystem::remove(work_file(f));
  if (failures == 0) std::cout << "test_binary_ply: all passed\n";
  return failures == 0 ? 0 : 1;
}
