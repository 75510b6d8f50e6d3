// Files of ridge_valley_3: reading point clouds with checks, and writing every output through a
// temporary file renamed at the end, so that a failure never leaves a partial file behind and the
// input is never overwritten.

#ifndef RV3_TOOL_FILES_H
#define RV3_TOOL_FILES_H

#include <rv3_tool/binary_ply.h>
#include <rv3_tool/ply_header_check.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace rv3_tool {

/// an output that cannot be written: exit code 4
struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

inline std::string lower_extension(const std::string& file)
{
  std::string e = std::filesystem::path(file).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// CGAL's OFF reader accepts a file that ends before its announced vertices: count them ourselves
inline void check_off_vertex_count(const std::string& file, std::size_t read)
{
  std::ifstream in(file);
  std::string word;
  in >> word;  // OFF, NOFF, COFF, ...: the counts follow, after comments
  std::string line;
  long vertices = -1;
  while (vertices < 0 && std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream counts(line);
    if (!(counts >> vertices)) vertices = -1;
  }
  if (vertices >= 0 && static_cast<std::size_t>(vertices) != read)
    throw Input_error("'" + file + "' is truncated: " + std::to_string(vertices) + " vertices announced, " +
                      std::to_string(read) + " read");
}

/// Reads a PLY, XYZ, OFF or PWN point file into `points` (PLY properties are kept). Throws
/// Input_error naming the problem: missing file, unknown format, unreadable content, no point,
/// non-finite coordinates or normals.
template <typename PointSet>
void read_point_cloud(const std::string& file, PointSet& points)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Input_error("cannot open '" + file + "': no such file");
  if (fs::is_directory(file, ec)) throw Input_error("'" + file + "' is a directory, not a point file");
  if (fs::file_size(file, ec) == 0) throw Input_error("'" + file + "' is empty");
  const std::string ext = lower_extension(file);
  if (ext != ".ply" && ext != ".xyz" && ext != ".off" && ext != ".pwn")
    throw Input_error("'" + file + "': unknown format '" + ext + "' (expected .ply, .xyz, .off or .pwn)");
  if (ext == ".ply") check_ply_file(file);
  bool ok = false;
  std::string reader_message;
  {
    // CGAL's readers report on std::cerr: keep their words for our one-line error
    std::ostringstream captured;
    std::streambuf* previous = std::cerr.rdbuf(captured.rdbuf());
    try {
      // binary PLY of scalar vertex properties in large blocks; every other file through CGAL
      ok = (ext == ".ply" && read_binary_ply(file, points)) || CGAL::IO::read_point_set(file, points);
    } catch (const std::exception& e) {
      captured << e.what();
      ok = false;
    }
    std::cerr.rdbuf(previous);
    reader_message = captured.str();
    const std::size_t eol = reader_message.find('\n');
    if (eol != std::string::npos) reader_message.resize(eol);
  }
  const std::string detail = reader_message.empty() ? std::string() : " (reader: " + reader_message + ")";
  if (!ok) throw Input_error("'" + file + "' is malformed or truncated, not a readable " + ext.substr(1) + " point file" + detail);
  if (points.empty()) throw Input_error("'" + file + "' contains no point" + detail);
  if (ext == ".off") check_off_vertex_count(file, points.size());
  std::size_t bad = 0;
  for (typename PointSet::Index i : points) {
    const auto& p = points.point(i);
    bad += !(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }
  if (bad > 0)
    throw Input_error("'" + file + "': " + std::to_string(bad) + " point(s) with NaN or infinite coordinates");
  if (points.has_normal_map()) {
    std::size_t zero = 0;
    for (typename PointSet::Index i : points) {
      const auto& n = points.normal(i);
      const double l2 = n.squared_length();
      zero += !(std::isfinite(l2) && l2 > 0.);
    }
    if (zero == points.size()) points.remove_normal_map();  // e.g. OFF/XYZ readers giving null normals
    else if (zero > 0)
      throw Input_error("'" + file + "': " + std::to_string(zero) + " point(s) with a zero or non-finite normal");
  }
}

/// `true` if `a` and `b` name the same existing file
inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  return std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

/// Writes `file` through `write(temporary_name)`, then renames; the temporary keeps the extension so
/// that CGAL picks the format from it. Throws Output_error (nothing left behind) on failure.
inline void write_atomically(const std::string& file, const std::string& input,
                             const std::function<bool(const std::string&)>& write)
{
  namespace fs = std::filesystem;
  if (same_file(input, file)) throw Output_error("refusing to overwrite the input '" + input + "'");
  const fs::path target(file);
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".partial" + target.extension().string());
  bool ok = false;
  try {
    ok = write(tmp.string());
  } catch (const std::exception&) {
    ok = false;
  }
  std::error_code ec;
  if (ok) fs::rename(tmp, target, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    throw Output_error("cannot write '" + file + "'");
  }
}

/// A text output (summary, polylines) through write_atomically()
inline void write_text_atomically(const std::string& file, const std::string& input, const std::string& text)
{
  write_atomically(file, input, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    return static_cast<bool>(out);
  });
}

template <typename PointSet>
void write_point_cloud(const std::string& file, const std::string& input, PointSet& points, bool ascii)
{
  const bool binary_ply = !ascii && lower_extension(file) == ".ply";
  write_atomically(file, input, [&](const std::string& tmp) {
    // the binary PLY in large blocks, the same bytes as CGAL's writer; ascii and other formats through CGAL
    return (binary_ply && write_binary_ply(tmp, points)) ||
           CGAL::IO::write_point_set(tmp, points, CGAL::parameters::use_binary_mode(!ascii).stream_precision(10));
  });
}

/// `points` with the columns `extra` after their own PLY properties. A binary PLY is written
/// straight from them (no copy of the cloud: at 10^6 points the copy and its columns took 90 MiB
/// more than the program's peak elsewhere); the other formats, and point sets that
/// write_binary_ply() leaves to CGAL, through a copy with the columns as properties (ply_copy()).
template <typename PointSet>
void write_point_cloud(const std::string& file, const std::string& input, const PointSet& points,
                       const std::vector<Extra_column<PointSet> >& extra, bool ascii)
{
  const bool binary_ply = !ascii && lower_extension(file) == ".ply";
  write_atomically(file, input, [&](const std::string& tmp) {
    if (binary_ply && write_binary_ply(tmp, points, extra)) return true;
    PointSet copy = ply_copy(points, [&](PointSet& t) {
      for (const Extra_column<PointSet>& c : extra) c.add_to(t);
    });
    for (const Extra_column<PointSet>& c : extra) c.fill(copy);
    return (binary_ply && write_binary_ply(tmp, copy)) ||
           CGAL::IO::write_point_set(tmp, copy, CGAL::parameters::use_binary_mode(!ascii).stream_precision(10));
  });
}

} // namespace rv3_tool

#endif // RV3_TOOL_FILES_H
