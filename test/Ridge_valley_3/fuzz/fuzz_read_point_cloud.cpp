// libFuzzer target: the point-file reader of the command-line program, rv3_tool::read_point_cloud()
// (CGAL::IO::read_point_set() plus the tool's checks), on arbitrary bytes.
//
// Input: the first byte chooses the extension, hence the reader (0: .ply, 1: .xyz, 2: .off,
// 3: .pwn, modulo 4); the other bytes are the file's content. The content is written to a temporary
// file (the reader takes a file name), one per process.
//
// Allowed outcomes: success (then the point set must satisfy what the reader promises: at least one
// point, finite coordinates, no zero or non-finite normal), or rv3_tool::Input_error. Anything else
// is a finding: another exception, a crash, a sanitizer report, a leak, a timeout or too much memory.
//
// Built and run by scripts/run_fuzzers.sh; replay one input with `build-fuzz/fuzz_read_point_cloud FILE`
// (RV3_FUZZ_VERBOSE=1 prints what the reader answered; RV3_FUZZ_SKIP_KNOWN=1 skips known bugs, see below).

#include <rv3_tool/files.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "fuzz_read_point_cloud: FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

const std::string& temporary_stem()
{
  static const std::string stem =
    (std::filesystem::temp_directory_path() / ("rv3_fuzz_read_" + std::to_string(::getpid()))).string();
  return stem;
}

/// RV3_FUZZ_VERBOSE=1: say what the reader answered (to check seeds)
bool verbose()
{
  static const bool v = std::getenv("RV3_FUZZ_VERBOSE") != nullptr;
  return v;
}

/// RV3_FUZZ_SKIP_KNOWN=1: skip the inputs that hit a known bug already kept in regressions/, to look
/// for others (CGAL 5.5's PLY reader dereferences the last element of an empty vector when a
/// "property" line comes before any "element" line: regressions/read_point_cloud/ply_property_before_element.ply)
bool known_bug(const std::uint8_t* data, std::size_t size)
{
  static const bool skip = std::getenv("RV3_FUZZ_SKIP_KNOWN") != nullptr;
  if (!skip || data[0] % 4 != 0) return false;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  std::string line, keyword;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (number <= 2) continue;  // signature and format: the reader does not look for keywords there
    std::istringstream words(line);
    if (!(words >> keyword)) return false;
    if (keyword == "element") return false;
    if (keyword == "property") return true;
    if (keyword == "end_header") return false;
  }
  return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0 || known_bug(data, size)) return 0;
  static const char* const extensions[] = {".ply", ".xyz", ".off", ".pwn"};
  const std::string file = temporary_stem() + extensions[data[0] % 4];
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    if (!out) finding("cannot write the temporary file " + file);
  }

  Point_set points;
  try {
    rv3_tool::read_point_cloud(file, points);
  } catch (const rv3_tool::Input_error& e) {
    if (verbose()) std::fprintf(stderr, "Input_error: %s\n", e.what());
    std::remove(file.c_str());
    return 0;  // the documented answer to a bad file
  } catch (const std::exception& e) {
    finding(std::string("exception other than rv3_tool::Input_error: ") + e.what());
  } catch (...) {
    finding("non-standard exception");
  }
  std::remove(file.c_str());

  // what the reader promises on success
  if (points.empty()) finding("success with an empty point set");
  for (Point_set::Index i : points) {
    const Kernel::Point_3& p = points.point(i);
    if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
      finding("success with a non-finite point");
  }
  if (points.has_normal_map())
    for (Point_set::Index i : points) {
      const double l2 = points.normal(i).squared_length();
      if (!(std::isfinite(l2) && l2 > 0.)) finding("success with a zero or non-finite normal");
    }
  if (verbose())
    std::fprintf(stderr, "read %zu points%s, %zu properties\n", points.size(),
                 points.has_normal_map() ? " with normals" : "", points.properties().size());
  return 0;
}
