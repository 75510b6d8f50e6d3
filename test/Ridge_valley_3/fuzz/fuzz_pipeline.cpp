// libFuzzer target: the whole pipeline on a small cloud decoded from the bytes,
// CGAL::detect_ridge_valley_points() -> CGAL::extract_ridge_valley_lines() ->
// CGAL::Ridge_valley_3::augment_point_set() -> CGAL::enhance_features(), Sequential_tag.
//
// Input (missing bytes read as 0, so every input decodes):
//   21 header bytes
//     h[0]  bits 0-1: enhancement mode (0 CONFORMAL, 1 SHARPEN, 2 CAD, 3 CONFORMAL with adaptive regions);
//           bit 2: the points have normals; bit 3: no neighbour screening; bit 4: FREE_3D; bit 5: no rotation
//           optimisation; bit 6: add a synthetic feature line (from the last bytes); bit 7: one parameter
//           out of its domain (h[19] says which)
//     h[1]  bits 0-3: shape (modulo 5: 0 raw coordinates, 1 crease (roof or gutter), 2 smooth ridge,
//           3 box surface, 4 sphere); bit 4: planar (z = 0); bit 5: collinear (y = z = 0); bit 6: every odd
//           point repeats the previous one; bit 7: unoriented normals (signs flipped from the bytes)
//     h[2..3] number of points, little endian, modulo 301
//     h[4]  scale 2^(h[4]/2 - 64);  h[5] bit 7: offset +-2^(h[5] & 31) (sign: bit 6) added to the coordinates
//     h[6]  amplitude int8/16;  h[7] position weight (h[7] + 1)/256
//     h[8..11] neighbor_radius, epd_threshold, enhance_radius, maintain_radius: v/16 (0: default)
//     h[12..13] shape parameters;  h[14] noise (h[14]/255)^2 / 2
//     h[15] average_spacing of the detection and the enhancement: v/32 (0: default)
//     h[16] merge_distance (low nibble)/4 and maximum_link_length (high nibble)/2 (0: default)
//     h[17] minimum_spur_length (low nibble)/2 and minimum_line_length (high nibble)/2 (0: default)
//     h[18] bits 0-3: number of smoothing iterations of the lines (0: default); bit 4: the detection
//           runs twice (the outputs must be identical); bit 5: the callback cancels the detection, bit 6:
//           the enhancement, after 4 h[20] calls
//     h[19] out-of-domain parameter (with h[0] bit 7): which one (modulo 10) and its value (bits 4-5:
//           NaN, +inf, -1, 0 or 2 for the position weight)
//     h[20] see h[18]
//     lengths are in units of the local sampling step (about 1), times the scale
//   then per point: 6 bytes (raw: 3 x int16 / 2048, low bytes first; shapes: 3 x int8 jitter, 3 unused), and, with
//   normals, 3 bytes (raw: 3 x int8, possibly zero; shapes: the exact normal perturbed by the noise;
//   unoriented: the low bit of the first byte flips the sign)
//   then the synthetic line: 1 byte (bits 0-2: number of nodes - 2, bit 3: valley, bit 4: closed, bit 5:
//   also inserted in the cloud) and 6 bytes per node (3 x int8 position / 8, 3 x int8 normal)
//
// Allowed outcomes: std::invalid_argument from the detection or the lines when a documented
// precondition is violated (empty cloud, zero normal, length parameter negative or not finite), and
// every status of the enhancement. Findings: any other exception, an invalid_argument on valid input,
// a broken invariant (documented properties of the outputs, see check_* and FUZZ_CHECK below: finite
// values, unit vectors, arc lengths, bitwise unchanged inputs, nothing written after a failure or a
// cancellation, identical repeated runs, advancement in [0, 1]), a crash, a sanitizer report, a leak,
// a timeout.
//
// Built and run by scripts/run_fuzzers.sh; replay one input with `build-fuzz/fuzz_pipeline FILE`
// (RV3_FUZZ_VERBOSE=1 prints what each step gave).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Sequential_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "fuzz_pipeline: FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

#define FUZZ_CHECK(cond, what) \
  do { if (!(cond)) finding(std::string(what) + " [" #cond "]"); } while (false)

bool verbose()
{
  static const bool v = std::getenv("RV3_FUZZ_VERBOSE") != nullptr;
  return v;
}

/// the bytes, read in order; 0 once exhausted
struct Bytes
{
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  Bytes(const std::uint8_t* d, std::size_t n) : data(d), size(n) {}
  std::uint8_t u8() { return pos < size ? data[pos++] : 0; }
  int s8() { return int(static_cast<std::int8_t>(u8())); }
  int s16() { const int lo = u8(); return int(static_cast<std::int16_t>(std::uint16_t(lo | (u8() << 8)))); }
};

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
bool finite(const Vector& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool unit(const Vector& v) { return finite(v) && std::abs(std::sqrt(v.squared_length()) - 1.) < 1e-6; }
/// the test of the package (internal/Input/Point_cloud.h, copy_normals): what makes a normal valid
bool valid_normal(const Vector& v)
{
  const double l = std::sqrt(v.squared_length());
  return l > 0. && std::isfinite(l);
}

/// the progress callback: checks the advancement it is given, and asks to stop after `budget` calls
/// (never if `budget` < 0)
struct Progress_check
{
  long budget = -1, calls = 0;
  bool stopped = false;
  std::function<bool(double)> callback()
  {
    return [this](double advancement) {
      FUZZ_CHECK(advancement >= 0. && advancement <= 1., "callback: advancement outside [0, 1]");
      if (budget >= 0 && calls++ >= budget) stopped = true;
      return !stopped;
    };
  }
};

/// the out-of-domain parameter of h[19]
enum Bad_parameter
{
  BAD_NONE = -1, BAD_NEIGHBOR_RADIUS, BAD_EPD_THRESHOLD, BAD_AVERAGE_SPACING, BAD_MERGE_DISTANCE, BAD_LINK_LENGTH,
  BAD_AMPLITUDE, BAD_POSITION_WEIGHT, BAD_ENHANCE_RADIUS, BAD_MAINTAIN_RADIUS, BAD_ENHANCE_SPACING
};

struct Settings
{
  int mode = 0;
  bool adaptive = false, normals = false, screening = true, free_3d = false, rotation = true;
  bool synthetic_line = false;
  int shape = 0;
  bool planar = false, collinear = false, repeats = false, unoriented = false;
  std::size_t n = 0;
  double scale = 1., offset = 0.;
  double amplitude = 0., position_weight = 0.5;
  double neighbor_radius = 0., epd_threshold = 0., enhance_radius = 0., maintain_radius = 0.;
  double shape_a = 0., shape_b = 0., noise = 0.;
  double spacing = 0., enhance_spacing = 0.;
  double merge = 0., link = 0., spur = 0., shortest = 0.;
  unsigned int iterations = 0;
  bool repeat_detection = false, cancel_detection = false, cancel_enhancement = false;
  long calls_before_cancel = 0;
  Bad_parameter bad = BAD_NONE;
};

Settings read_settings(Bytes& in)
{
  Settings s;
  const int h0 = in.u8(), h1 = in.u8();
  s.mode = h0 & 3;
  s.adaptive = s.mode == 3;
  if (s.mode == 3) s.mode = 0;
  s.normals = h0 & 4;
  s.screening = !(h0 & 8);
  s.free_3d = h0 & 16;
  s.rotation = !(h0 & 32);
  s.synthetic_line = h0 & 64;
  const bool bad = h0 & 128;
  s.shape = (h1 & 15) % 5;
  s.planar = h1 & 16;
  s.collinear = h1 & 32;
  s.repeats = h1 & 64;
  s.unoriented = h1 & 128;
  const int lo = in.u8();
  s.n = std::size_t(lo | (in.u8() << 8)) % 301;
  s.scale = std::ldexp(1., int(in.u8()) / 2 - 64);
  const int h5 = in.u8();
  s.offset = (h5 & 128) ? ((h5 & 64) ? -1. : 1.) * std::ldexp(1., h5 & 31) : 0.;
  s.amplitude = in.s8() / 16. * s.scale;
  s.position_weight = (in.u8() + 1) / 256.;
  s.neighbor_radius = in.u8() / 16. * s.scale;
  s.epd_threshold = in.u8() / 16. * s.scale;
  s.enhance_radius = in.u8() / 16. * s.scale;
  s.maintain_radius = in.u8() / 16. * s.scale;
  s.shape_a = in.s8() / 32.;
  s.shape_b = in.u8() / 255.;
  const double noise = in.u8() / 255.;
  s.noise = 0.5 * noise * noise;
  s.spacing = s.enhance_spacing = in.u8() / 32. * s.scale;
  const int h16 = in.u8(), h17 = in.u8();
  s.merge = (h16 & 15) / 4. * s.scale;
  s.link = (h16 >> 4) / 2. * s.scale;
  s.spur = (h17 & 15) / 2. * s.scale;
  s.shortest = (h17 >> 4) / 2. * s.scale;
  const int h18 = in.u8();
  s.iterations = h18 % 16;
  s.repeat_detection = h18 & 16;
  s.cancel_detection = h18 & 32;
  s.cancel_enhancement = h18 & 64;
  const int h19 = in.u8();
  s.calls_before_cancel = 4 * long(in.u8());
  if (bad) {
    s.bad = Bad_parameter(h19 % 10);
    const int kind = (h19 >> 4) & 3;
    const double value = kind == 0 ? std::numeric_limits<double>::quiet_NaN()
                         : kind == 1 ? std::numeric_limits<double>::infinity()
                                     : -1.;
    switch (s.bad) {
      case BAD_NEIGHBOR_RADIUS: s.neighbor_radius = value; break;
      case BAD_EPD_THRESHOLD: s.epd_threshold = value; break;
      case BAD_AVERAGE_SPACING: s.spacing = value; break;
      case BAD_MERGE_DISTANCE: s.merge = value; break;
      case BAD_LINK_LENGTH: s.link = value; break;
      case BAD_AMPLITUDE:  // -1 is valid in CONFORMAL mode: take +inf then
        s.amplitude = kind >= 2 ? (s.mode == 1 ? -1. : std::numeric_limits<double>::infinity()) : value;
        break;
      case BAD_POSITION_WEIGHT: s.position_weight = kind == 2 ? 0. : (kind == 3 ? 2. : value); break;
      case BAD_ENHANCE_RADIUS: s.enhance_radius = value; break;
      case BAD_MAINTAIN_RADIUS: s.maintain_radius = value; break;
      case BAD_ENHANCE_SPACING: s.enhance_spacing = value; break;
      default: break;
    }
  }
  return s;
}

/// the points (and exact normals of the shapes) in local coordinates, sampling step about 1
void make_shape(const Settings& s, Bytes& in, std::vector<Point>& pts, std::vector<Vector>& nrm)
{
  const std::size_t n = s.n;
  const int m = std::max(1, int(std::ceil(std::sqrt(double(n)))));
  const double golden = CGAL_PI * (3. - std::sqrt(5.));
  for (std::size_t k = 0; k < n; ++k) {
    const int c0 = in.s8(), c1 = in.s8(), c2 = in.s8();  // jitter of the shapes / low bytes of raw
    const int c3 = in.s8(), c4 = in.s8(), c5 = in.s8();
    double x = 0., y = 0., z = 0., nx = 0., ny = 0., nz = 1.;
    const double i = double(int(k) % m) - 0.5 * m, j = double(int(k) / m) - 0.5 * m;
    switch (s.shape) {
      case 0:  // raw coordinates
        x = double(std::int16_t(std::uint16_t((c0 & 255) | ((c3 & 255) << 8)))) / 2048.;
        y = double(std::int16_t(std::uint16_t((c1 & 255) | ((c4 & 255) << 8)))) / 2048.;
        z = double(std::int16_t(std::uint16_t((c2 & 255) | ((c5 & 255) << 8)))) / 2048.;
        break;
      case 1: {  // crease z = a |x - c|: a ridge for a < 0 (normals +z), a valley for a > 0
        const double c = (s.shape_b - 0.5) * m;
        x = i; y = j; z = s.shape_a * std::abs(x - c);
        const double slope = x >= c ? s.shape_a : -s.shape_a;
        nx = -slope; ny = 0.; nz = 1.;
        break;
      }
      case 2: {  // smooth ridge z = A exp(-x^2 / 2w^2)
        const double w = 0.5 + 4. * s.shape_b, A = 2. * s.shape_a;
        x = i; y = j; z = A * std::exp(-x * x / (2. * w * w));
        nx = z * x / (w * w); ny = 0.; nz = 1.;
        break;
      }
      case 3: {  // box surface: 6 faces of q x q points
        const int q = std::max(1, int(std::ceil(std::sqrt(double(n) / 6.))));
        const int f = std::min(5, int(k) / (q * q));
        const double u = double(int(k) % q) + 0.5, v = double((int(k) / q) % q) + 0.5, h = 0.5 * q;
        const double side = f % 2 == 0 ? -h : h;
        const double a = u - h, b = (v - h) * (1. + s.shape_b);
        if (f < 2) { x = side; y = a; z = b; nx = side; ny = 0; nz = 0; }
        else if (f < 4) { x = a; y = side; z = b; nx = 0; ny = side; nz = 0; }
        else { x = a; y = b; z = side; nx = 0; ny = 0; nz = side; }
        break;
      }
      default: {  // sphere of radius about sqrt(n / 4 pi) (unit spacing), squashed by shape_b
        const double R = std::sqrt(double(n) / (4. * CGAL_PI)) + 0.1;
        const double t = 1. - 2. * (double(k) + 0.5) / double(n), r = std::sqrt(1. - t * t);
        nx = r * std::cos(golden * double(k)); ny = r * std::sin(golden * double(k)); nz = t;
        x = R * nx; y = R * ny; z = R * nz * (1. - 0.9 * s.shape_b);
        break;
      }
    }
    if (s.shape != 0) {
      x += s.noise * c0 / 128.;
      y += s.noise * c1 / 128.;
      z += s.noise * c2 / 128.;
    }
    if (s.planar) z = 0.;
    if (s.collinear) y = z = 0.;
    if (s.repeats && k % 2 == 1) { pts.push_back(pts.back()); nrm.push_back(Vector(nx, ny, nz)); continue; }
    pts.push_back(Point(x, y, z));
    nrm.push_back(Vector(nx, ny, nz));
  }
}

/// world coordinates: local * scale + offset (in three different directions)
Point to_world(const Settings& s, const Point& p)
{
  return Point(p.x() * s.scale + s.offset, p.y() * s.scale + 0.75 * s.offset, p.z() * s.scale - 0.5 * s.offset);
}

void read_normals(const Settings& s, Bytes& in, std::vector<Vector>& nrm)
{
  for (Vector& v : nrm) {
    const int a = in.s8(), b = in.s8(), c = in.s8();
    if (s.shape == 0)
      v = Vector(a, b, c);
    else
      v = v + (s.noise + 0.01) * Vector(a / 128., b / 128., c / 128.);
    if (s.unoriented && (a & 1)) v = -v;
  }
}

/// a polyline from the bytes, not necessarily on the cloud
RV::Feature_line<Kernel> synthetic_line(const Settings& s, Bytes& in, bool& insert)
{
  RV::Feature_line<Kernel> line;
  const int h = in.u8();
  const int count = 2 + (h & 7);
  line.type = (h & 8) ? RV::Feature_type::VALLEY : RV::Feature_type::RIDGE;
  line.is_closed = h & 16;
  insert = h & 32;
  std::vector<Point> p;
  std::vector<Vector> n;
  for (int k = 0; k < count; ++k) {
    const double x = in.s8() / 8., y = in.s8() / 8., z = in.s8() / 8.;
    p.push_back(to_world(s, Point(x, y, z)));
    n.push_back(Vector(in.s8(), in.s8(), in.s8()));
  }
  double arc = 0.;
  for (int k = 0; k < count; ++k) {
    RV::Feature_line_node<Kernel> node;
    node.position = p[k];
    const Vector t = k + 1 < count ? p[k + 1] - p[k] : p[k] - p[k - 1];
    const double lt = std::sqrt(t.squared_length());
    node.tangent = lt > 0. ? t / lt : t;
    node.normal = n[k];
    if (k > 0) arc += std::sqrt(CGAL::squared_distance(p[k - 1], p[k]));
    node.arc_length = arc;
    line.nodes.push_back(node);
  }
  return line;
}

void check_features(const std::vector<RV::Feature_point<Kernel> >& features, std::size_t n)
{
  std::size_t previous = 0;
  for (const RV::Feature_point<Kernel>& f : features) {
    FUZZ_CHECK(finite(f.position), "detection: non-finite feature position");
    FUZZ_CHECK(unit(f.normal), "detection: feature normal not unit");
    FUZZ_CHECK(unit(f.tangent), "detection: feature tangent not unit");
    FUZZ_CHECK(std::abs(f.normal * f.tangent) < 1e-6, "detection: tangent not orthogonal to the normal");
    FUZZ_CHECK(finite(f.side_normals[0]) && finite(f.side_normals[1]), "detection: non-finite side normal");
    FUZZ_CHECK(std::isfinite(f.strength) && f.strength >= 0., "detection: bad strength");
    FUZZ_CHECK(std::isfinite(f.epd) && f.epd >= 0., "detection: bad epd");
    FUZZ_CHECK(std::isfinite(f.spacing) && f.spacing > 0., "detection: bad spacing");
    FUZZ_CHECK(f.source_index < n, "detection: source_index out of range");
    FUZZ_CHECK(f.source_index >= previous, "detection: feature points not in increasing source order");
    previous = f.source_index;
  }
}

void check_lines(const std::vector<RV::Feature_line<Kernel> >& lines)
{
  for (const RV::Feature_line<Kernel>& line : lines) {
    FUZZ_CHECK(line.nodes.size() >= 2, "lines: a line with fewer than two nodes");
    double previous = 0.;
    for (std::size_t k = 0; k < line.nodes.size(); ++k) {
      const RV::Feature_line_node<Kernel>& node = line.nodes[k];
      FUZZ_CHECK(finite(node.position), "lines: non-finite node");
      FUZZ_CHECK(unit(node.tangent), "lines: tangent not unit");
      FUZZ_CHECK(unit(node.normal), "lines: normal not unit");
      FUZZ_CHECK(std::abs(node.normal * node.tangent) < 1e-6, "lines: normal not orthogonal to the tangent");
      const double s = node.arc_length;
      FUZZ_CHECK(std::isfinite(s), "lines: non-finite arc length");
      if (k == 0) {
        FUZZ_CHECK(s == 0., "lines: arc length of the first node is not 0");
      } else {
        // the nodes are computed recentred: their world coordinates are rounded at the offset's magnitude
        const Point& a = line.nodes[k - 1].position;
        const Point& b = node.position;
        const double magnitude = std::max({std::abs(a.x()), std::abs(a.y()), std::abs(a.z()),
                                           std::abs(b.x()), std::abs(b.y()), std::abs(b.z())});
        const double step = std::sqrt(CGAL::squared_distance(a, b));
        FUZZ_CHECK(std::abs(s - previous - step) <= 1e-9 * (s + step) + 8. * DBL_EPSILON * magnitude,
                   "lines: arc length does not add up the segment lengths");
      }
      previous = s;
    }
  }
}

struct Snapshot
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  explicit Snapshot(const Point_set& ps)
  {
    for (Point_set::Index i : ps) {
      points.push_back(ps.point(i));
      if (ps.has_normal_map()) normals.push_back(ps.normal(i));
    }
  }
  /// bitwise comparison of the first points.size() points (and normals if recorded)
  bool same(const Point_set& ps) const
  {
    std::size_t k = 0;
    for (Point_set::Index i : ps) {
      if (k == points.size()) break;
      const Point& p = ps.point(i);
      if (!(p.x() == points[k].x() && p.y() == points[k].y() && p.z() == points[k].z())) return false;
      if (!normals.empty()) {
        const Vector& v = ps.normal(i);
        if (!(v.x() == normals[k].x() && v.y() == normals[k].y() && v.z() == normals[k].z())) return false;
      }
      ++k;
    }
    return k == points.size();
  }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes in(data, size);
  const Settings s = read_settings(in);
  std::vector<Point> local;
  std::vector<Vector> normals;
  make_shape(s, in, local, normals);
  if (s.normals) read_normals(s, in, normals);
  if (verbose())
    std::fprintf(stderr,
                 "shape %d, %zu points, normals %d, scale %g, offset %g, mode %d%s, amplitude %g, lambda %g, "
                 "r %g, tau %g, R_e %g, R_m %g, rho %g, bad parameter %d\n",
                 s.shape, s.n, int(s.normals), s.scale, s.offset, s.mode, s.adaptive ? " adaptive" : "", s.amplitude,
                 s.position_weight, s.neighbor_radius, s.epd_threshold, s.enhance_radius, s.maintain_radius,
                 s.spacing, int(s.bad));

  Point_set ps;
  if (s.normals) ps.add_normal_map();
  bool normals_valid = true;
  for (std::size_t k = 0; k < local.size(); ++k) {
    if (s.normals) {
      ps.insert(to_world(s, local[k]), normals[k]);
      normals_valid = normals_valid && valid_normal(normals[k]);
    } else {
      ps.insert(to_world(s, local[k]));
    }
  }
  const std::size_t n = ps.size();

  // ---- detection
  const bool detection_may_throw = n == 0 || !normals_valid || s.bad == BAD_NEIGHBOR_RADIUS ||
                                   s.bad == BAD_EPD_THRESHOLD || s.bad == BAD_AVERAGE_SPACING;
  Point_set::Property_map<RV::Mls_curvature<Kernel> > curvature =
    ps.add_property_map<RV::Mls_curvature<Kernel> >("fuzz_curvature").first;
  RV::Mls_curvature<Kernel> unset;
  unset.mean_curvature = 12345.;  // a value the detection never writes: tells what it wrote
  for (Point_set::Index i : ps) curvature[i] = unset;
  std::vector<RV::Feature_point<Kernel> > features;
  const Snapshot input(ps);
  Progress_check detection_progress;
  if (s.cancel_detection) detection_progress.budget = s.calls_before_cancel;
  auto detect = [&](std::vector<RV::Feature_point<Kernel> >& out, Progress_check& progress) {
    CGAL::detect_ridge_valley_points<Concurrency_tag>(
      ps, std::back_inserter(out),
      RV_np::combine(ps.parameters(), RV_np::neighbor_radius(s.neighbor_radius)
                                        .epd_threshold(s.epd_threshold)
                                        .average_spacing(s.spacing)
                                        .neighbor_screening(s.screening)
                                        .curvature_map(curvature)
                                        .callback(progress.callback())));
  };
  try {
    detect(features, detection_progress);
  } catch (const std::invalid_argument& e) {
    if (verbose()) std::fprintf(stderr, "detection: invalid_argument: %s\n", e.what());
    if (!detection_may_throw) finding(std::string("detection: invalid_argument on valid input: ") + e.what());
    FUZZ_CHECK(features.empty(), "detection: feature points written before invalid_argument");
    return 0;
  } catch (const std::exception& e) {
    finding(std::string("detection: exception: ") + e.what());
  }
  FUZZ_CHECK(!detection_may_throw, "detection: no invalid_argument on invalid input");
  FUZZ_CHECK(input.same(ps), "detection: the input points changed");
  if (detection_progress.stopped) {
    if (verbose()) std::fprintf(stderr, "detection: cancelled after %ld calls\n", detection_progress.calls);
    FUZZ_CHECK(features.empty(), "detection: cancelled but wrote feature points");
    // the curvature map is written for every point once the finest scale is done: untouched or whole
    std::size_t unwritten = 0;
    for (Point_set::Index i : ps) unwritten += curvature[i].mean_curvature == 12345. ? 1 : 0;
    FUZZ_CHECK(unwritten == 0 || unwritten == ps.size(), "detection: cancelled with the curvature map written in part");
    return 0;
  }
  check_features(features, n);
  if (s.repeat_detection) {
    std::vector<RV::Feature_point<Kernel> > again;
    std::vector<RV::Mls_curvature<Kernel> > first;
    for (Point_set::Index i : ps) first.push_back(curvature[i]);
    Progress_check unlimited;
    detect(again, unlimited);
    FUZZ_CHECK(again.size() == features.size(), "detection: a second run gives another number of feature points");
    for (std::size_t k = 0; k < again.size(); ++k) {
      const RV::Feature_point<Kernel>& a = features[k];
      const RV::Feature_point<Kernel>& b = again[k];
      FUZZ_CHECK(a.position == b.position && a.normal == b.normal && a.tangent == b.tangent && a.type == b.type &&
                   a.strength == b.strength && a.epd == b.epd && a.spacing == b.spacing &&
                   a.source_index == b.source_index && a.side_normals == b.side_normals,
                 "detection: a second run gives another feature point");
    }
    std::size_t k = 0;
    for (Point_set::Index i : ps) {
      const RV::Mls_curvature<Kernel>& a = first[k++];
      const RV::Mls_curvature<Kernel>& b = curvature[i];
      FUZZ_CHECK(a.mean_curvature == b.mean_curvature && a.gaussian_curvature == b.gaussian_curvature &&
                   a.k_max == b.k_max && a.k_min == b.k_min && a.normal == b.normal &&
                   a.max_direction == b.max_direction && a.min_direction == b.min_direction,
                 "detection: a second run gives another curvature");
    }
  }
  for (Point_set::Index i : ps) {
    const RV::Mls_curvature<Kernel>& c = curvature[i];
    FUZZ_CHECK(std::isfinite(c.mean_curvature) && std::isfinite(c.gaussian_curvature) && std::isfinite(c.k_max) &&
                 std::isfinite(c.k_min) && finite(c.normal) && finite(c.max_direction) && finite(c.min_direction),
               "detection: non-finite curvature");
  }
  if (verbose()) std::fprintf(stderr, "%zu points, %zu feature points\n", n, features.size());

  // ---- lines
  const bool lines_may_throw = s.bad == BAD_MERGE_DISTANCE || s.bad == BAD_LINK_LENGTH;
  std::vector<RV::Feature_line<Kernel> > lines;
  try {
    CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines),
                                     RV_np::merge_distance(s.merge)
                                       .maximum_link_length(s.link)
                                       .minimum_spur_length(s.spur)
                                       .minimum_line_length(s.shortest)
                                       .number_of_iterations(s.iterations == 0 ? 10u : s.iterations));
  } catch (const std::invalid_argument& e) {
    if (verbose()) std::fprintf(stderr, "lines: invalid_argument: %s\n", e.what());
    if (!lines_may_throw) finding(std::string("lines: invalid_argument on valid input: ") + e.what());
    return 0;
  } catch (const std::exception& e) {
    finding(std::string("lines: exception: ") + e.what());
  }
  FUZZ_CHECK(!lines_may_throw, "lines: no invalid_argument on invalid input");
  check_lines(lines);
  if (verbose()) std::fprintf(stderr, "%zu lines\n", lines.size());
  // ---- the significance rule (automatic thresholds): half of values in [0, 180] degrees and [0, 1]
  const RV::Line_significance_thresholds significance = RV::line_significance_thresholds(lines);
  FUZZ_CHECK(significance.crease_angle >= 0. && significance.crease_angle <= 90. && significance.contrast >= 0. &&
               significance.contrast <= 0.5,
             "significance: automatic thresholds out of range");
  for (const RV::Feature_line<Kernel>& l : lines) {
    const double c = CGAL::to_double(l.contrast), a = RV::crease_angle(l);
    FUZZ_CHECK(c >= 0. && c <= 1. && (a == -1. || (a >= 0. && a <= 180.)), "lines: contrast or crease angle out of range");
    (void)RV::is_significant_line(l, significance);
  }

  // ---- normals for the enhancement: the MLS normals when the cloud has none (as the tool does)
  if (!ps.has_normal_map()) {
    ps.add_normal_map();
    for (Point_set::Index i : ps) {
      const Vector v = curvature[i].normal;
      ps.normal(i) = valid_normal(v) ? v : Vector(0., 0., 1.);
    }
  }
  ps.remove_property_map(curvature);

  // ---- augment
  bool insert_synthetic = false;
  RV::Feature_line<Kernel> synthetic;
  if (s.synthetic_line) synthetic = synthetic_line(s, in, insert_synthetic);
  if (s.synthetic_line && insert_synthetic) lines.push_back(synthetic);
  const Snapshot before_augment(ps);
  std::size_t nodes = 0;
  for (const RV::Feature_line<Kernel>& line : lines) nodes += line.nodes.size();
  const std::size_t inserted = RV::augment_point_set(ps, lines);
  FUZZ_CHECK(inserted <= nodes, "augment: more points inserted than nodes");
  FUZZ_CHECK(ps.size() == n + inserted, "augment: size does not match the count returned");
  FUZZ_CHECK(before_augment.same(ps), "augment: points already there changed");
  {
    Point_set::Property_map<bool> is_feature;
    Point_set::Property_map<int> type;
    bool found = false;
    std::tie(is_feature, found) = ps.property_map<bool>("is_feature");
    FUZZ_CHECK(found, "augment: no is_feature property");
    std::tie(type, found) = ps.property_map<int>("feature_type");
    FUZZ_CHECK(found, "augment: no feature_type property");
    std::size_t k = 0;
    for (Point_set::Index i : ps) {
      const bool added = k++ >= n;
      FUZZ_CHECK(is_feature[i] == added, "augment: wrong is_feature");
      FUZZ_CHECK(added ? (type[i] == 1 || type[i] == -1) : type[i] == 0, "augment: wrong feature_type");
    }
  }
  if (s.synthetic_line && !insert_synthetic) lines.push_back(synthetic);

  // ---- enhance
  const RV::Enhancement_mode mode = s.mode == 1   ? RV::Enhancement_mode::SHARPEN
                                    : s.mode == 2 ? RV::Enhancement_mode::CAD
                                                  : RV::Enhancement_mode::CONFORMAL;
  const bool enhancement_invalid = s.bad == BAD_AMPLITUDE || s.bad == BAD_POSITION_WEIGHT ||
                                   s.bad == BAD_ENHANCE_RADIUS || s.bad == BAD_MAINTAIN_RADIUS ||
                                   s.bad == BAD_ENHANCE_SPACING;
  const Snapshot before(ps);
  Progress_check enhancement_progress;
  if (s.cancel_enhancement) enhancement_progress.budget = s.calls_before_cancel;
  RV::Enhancement_result<Kernel> result;
  bool rejected = false;
  try {
    result = CGAL::enhance_features<Concurrency_tag>(
      ps, lines,
      RV_np::combine(ps.parameters(),
                     RV_np::enhancement_mode(mode)
                       .enhancement_amplitude(s.amplitude)
                       .position_weight(s.position_weight)
                       .enhance_radius(s.enhance_radius)
                       .maintain_radius(s.maintain_radius)
                       .adaptive_regions(s.adaptive)
                       .enhancement_parameterization(s.free_3d ? RV::Enhancement_parameterization::FREE_3D
                                                               : RV::Enhancement_parameterization::Z_ONLY)
                       .rotation_optimization(s.rotation)
                       .average_spacing(s.enhance_spacing)
                       .callback(enhancement_progress.callback())));
  } catch (const std::invalid_argument& e) {  // bad input: the package's error policy
    rejected = true;
    if (verbose()) std::fprintf(stderr, "enhancement: rejected: %s\n", e.what());
  } catch (const std::exception& e) {
    finding(std::string("enhancement: exception other than std::invalid_argument: ") + e.what());
  }
  // (other inputs may be rejected too: a zero amplitude in CONFORMAL mode, radii that contradict each other)
  if (enhancement_invalid) FUZZ_CHECK(rejected, "enhancement: invalid parameter accepted");
  if (rejected) {
    FUZZ_CHECK(before.same(ps), "enhancement: rejected but changed the points or normals");
    return 0;
  }
  if (verbose())
    std::fprintf(stderr, "enhancement: status %d: %s\n", int(result.status), result.message.c_str());
  FUZZ_CHECK(!result.message.empty(), "enhancement: no message");
  if (enhancement_progress.stopped)
    FUZZ_CHECK(result.status == RV::Enhancement_status::CANCELLED, "enhancement: cancelled but not CANCELLED");
  else
    FUZZ_CHECK(result.status != RV::Enhancement_status::CANCELLED, "enhancement: CANCELLED without a cancel");
  if (lines.empty())
    FUZZ_CHECK(result.status == RV::Enhancement_status::NOTHING_TO_ENHANCE,
               "enhancement: no line but a status other than NOTHING_TO_ENHANCE");
  if (!result.success()) {
    FUZZ_CHECK(before.same(ps), "enhancement: failed but changed the points or normals");
    return 0;
  }
  FUZZ_CHECK(result.enhanced_points + result.maintained_points <= ps.size(), "enhancement: counts exceed the size");
  std::size_t k = 0, changed = 0;
  for (Point_set::Index i : ps) {
    FUZZ_CHECK(finite(ps.point(i)), "enhancement: non-finite point");
    FUZZ_CHECK(finite(ps.normal(i)) && valid_normal(ps.normal(i)), "enhancement: zero or non-finite normal");
    const Point& p = before.points[k];
    const Vector& v = before.normals[k];
    ++k;
    const bool moved = !(ps.point(i).x() == p.x() && ps.point(i).y() == p.y() && ps.point(i).z() == p.z());
    const bool turned = !(ps.normal(i).x() == v.x() && ps.normal(i).y() == v.y() && ps.normal(i).z() == v.z());
    if (moved || turned) {
      FUZZ_CHECK(unit(ps.normal(i)), "enhancement: the normal of a moved point is not unit");
      ++changed;
    }
  }
  FUZZ_CHECK(changed <= result.enhanced_points, "enhancement: more points changed than enhanced_points");
  return 0;
}
