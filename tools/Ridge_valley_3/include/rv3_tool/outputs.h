// The output files of ridge_valley_3: the annotated cloud, the feature points, the feature lines
// (CGAL's polylines text format and a PLY with edges), the augmented and the enhanced clouds.
// Colours are the PLY properties red/green/blue that MeshLab and CloudCompare display.

#ifndef RV3_TOOL_OUTPUTS_H
#define RV3_TOOL_OUTPUTS_H

#include <rv3_tool/color_maps.h>
#include <rv3_tool/files.h>
#include <rv3_tool/pipeline.h>

#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rv3_tool {

const Rgb ridge_color{220, 30, 30};
const Rgb valley_color{30, 70, 220};

inline Rgb feature_color(RV::Feature_type t) { return t == RV::Feature_type::RIDGE ? ridge_color : valley_color; }

/// colour of each input point by its mean curvature (blue concave, white flat, red convex)
inline std::vector<Rgb> mean_curvature_colors(const Results& r)
{
  std::vector<double> h;
  h.reserve(r.curvature.size());  // part of the output's writing time: no regrowth
  for (const Point_curvature_values& c : r.curvature) h.push_back(c.mean);
  const double range = robust_abs_range(h);
  std::vector<Rgb> colors;
  colors.reserve(h.size());
  for (const double v : h) colors.push_back(diverging_color(v, range));
  return colors;
}

/// EPD heat map (Fig. 5(d)): bright where the curvature peak is at the point, dark from 8 tau on
/// (about the reach of the EPD fits, r = 3 rho, at the coarser scales) and where there is no peak
inline std::vector<Rgb> epd_colors(const Results& r, double tau)
{
  std::vector<Rgb> colors;
  for (const double d : r.epd) colors.push_back(std::isfinite(d) ? heat_color(1. - (std::min)(d / (8. * tau), 1.)) : heat_color(0.));
  return colors;
}

template <typename T>
typename Point_set::template Property_map<T> new_property(Point_set& s, const std::string& name)
{
  return s.add_property_map<T>(name, T()).first;
}

inline void add_colors(Point_set& s, const std::vector<Rgb>& colors)
{
  auto red = new_property<unsigned char>(s, "red");
  auto green = new_property<unsigned char>(s, "green");
  auto blue = new_property<unsigned char>(s, "blue");
  std::size_t k = 0;
  for (Point_set::Index i : s) {
    red[i] = colors[k].r;
    green[i] = colors[k].g;
    blue[i] = colors[k].b;
    ++k;
  }
}

typedef Extra_column<Point_set> Column;

/// red, green, blue columns of the colours
inline void add_color_columns(std::vector<Column>& columns, std::shared_ptr<const std::vector<Rgb> > colors)
{
  columns.push_back(extra_column<unsigned char, Point_set>("red", [colors](std::size_t k) { return (*colors)[k].r; }));
  columns.push_back(extra_column<unsigned char, Point_set>("green", [colors](std::size_t k) { return (*colors)[k].g; }));
  columns.push_back(extra_column<unsigned char, Point_set>("blue", [colors](std::size_t k) { return (*colors)[k].b; }));
}

/// The input cloud with its normals and the per-point results: curvatures, outlier (1 for a stray
/// point, which every function leaves out), EPD (-1 where no peak), feature_type (+1 / -1 at the
/// sources of feature points, else 0), colours by mean curvature.
inline void write_annotated_cloud(const std::string& file, const Options& o, const Results& r)
{
  const std::vector<Point_curvature_values>& c = r.curvature;
  std::vector<Column> columns;
  columns.push_back(extra_column<float, Point_set>("mean_curvature", [&c](std::size_t k) { return static_cast<float>(c[k].mean); }));
  columns.push_back(extra_column<float, Point_set>("gaussian_curvature", [&c](std::size_t k) { return c[k].gaussian; }));
  columns.push_back(extra_column<float, Point_set>("k_max", [&c](std::size_t k) { return c[k].k_max; }));
  columns.push_back(extra_column<float, Point_set>("k_min", [&c](std::size_t k) { return c[k].k_min; }));
  columns.push_back(extra_column<unsigned char, Point_set>("outlier", [&r](std::size_t k) -> unsigned char {
    return r.status[k] == RV::Fit_status::STRAY_POINT ? 1 : 0;
  }));
  auto type = std::make_shared<std::vector<signed char> >();
  if (!r.epd.empty()) {
    type->assign(r.input.size(), 0);
    for (const auto& f : r.features) (*type)[f.source_index] = static_cast<signed char>(RV::internal::sign_of(f.type));
    columns.push_back(extra_column<float, Point_set>("epd", [&r](std::size_t k) {
      return std::isfinite(r.epd[k]) ? static_cast<float>(r.epd[k]) : -1.f;
    }));
    columns.push_back(extra_column<int, Point_set>("feature_type", [type](std::size_t k) { return int((*type)[k]); }));
  }
  add_color_columns(columns, std::make_shared<const std::vector<Rgb> >(mean_curvature_colors(r)));
  write_point_cloud(file, o.input, r.input, columns, o.ascii);
}

/// a colour per patch: hues spread by the golden angle, so that neighbouring ids differ
inline Rgb patch_color(std::size_t patch)
{
  const double h = std::fmod(double(patch) * 0.381966, 1.) * 6.;
  const int sector = int(h);
  const double f = h - sector;
  const double v = patch % 2 ? 0.95 : 0.75, s = patch % 3 == 0 ? 0.55 : 0.8;
  const double p = v * (1. - s), q = v * (1. - s * f), t = v * (1. - s * (1. - f));
  double rgb[3];
  switch (sector) {
    case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
    case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
    case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
    case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
    case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
    default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  return Rgb{static_cast<unsigned char>(255. * rgb[0]), static_cast<unsigned char>(255. * rgb[1]),
             static_cast<unsigned char>(255. * rgb[2])};
}

inline std::vector<Rgb> patch_colors(const Results& r)
{
  std::vector<Rgb> colors;
  for (std::size_t p : r.patch) colors.push_back(patch_color(p));
  return colors;
}

/// the input with its patch (`patch`, from 0) and a colour per patch
inline void write_segments(const std::string& file, const Options& o, const Results& r)
{
  std::vector<Column> columns;
  columns.push_back(extra_column<int, Point_set>("patch", [&r](std::size_t k) { return static_cast<int>(r.patch[k]); }));
  add_color_columns(columns, std::make_shared<const std::vector<Rgb> >(patch_colors(r)));
  write_point_cloud(file, o.input, r.input, columns, o.ascii);
}

/// feature points with normal, type, strength, k_max, width, EPD and the spacing of the scale that found them
inline void write_feature_points(const std::string& file, const Options& o, const Results& r)
{
  Point_set s;
  s.add_normal_map();
  auto type = new_property<int>(s, "feature_type");
  auto strength = new_property<float>(s, "strength");
  auto kmax = new_property<float>(s, "k_max");
  auto width = new_property<float>(s, "width");
  auto epd = new_property<float>(s, "epd");
  auto spacing = new_property<float>(s, "scale_spacing");
  std::vector<Rgb> colors;
  for (const auto& f : r.features) {
    const Point_set::Index i = *s.insert(f.position, f.normal);
    type[i] = RV::internal::sign_of(f.type);
    strength[i] = static_cast<float>(CGAL::to_double(f.strength));
    kmax[i] = static_cast<float>(CGAL::to_double(f.k_max));
    width[i] = static_cast<float>(CGAL::to_double(f.width));
    epd[i] = static_cast<float>(CGAL::to_double(f.epd));
    spacing[i] = static_cast<float>(CGAL::to_double(f.spacing));
    colors.push_back(feature_color(f.type));
  }
  add_colors(s, colors);
  write_point_cloud(file, o.input, s, o.ascii);
}

/// CGAL's polylines format: per line, the vertex count then the coordinates (a loop repeats its first vertex)
inline void write_polylines(const std::string& file, const Options& o, const Results& r)
{
  std::ostringstream out;
  out << std::setprecision(10);
  for (const auto& line : r.lines) {
    const std::size_t count = line.nodes.size() + (line.is_closed ? 1 : 0);
    out << count;
    for (std::size_t k = 0; k < count; ++k) out << " " << line.nodes[k % line.nodes.size()].position;
    out << "\n";
  }
  write_text_atomically(file, o.input, out.str());
}

/// the lines as a PLY of vertices (normal, tangent, arc length, the twofold normal side0/side1, the node's
/// strength (|k_max|), sharpness (angle between side0 and side1, radians), width and contrast, line
/// index, type, colour, and the measures of the vertex's line, repeated on each of its vertices:
/// line_length, line_strength, line_sharpness, line_width, line_contrast, line_crease_angle (degrees))
/// and edges
inline void write_lines_ply(const std::string& file, const Options& o, const Results& r)
{
  std::size_t vertices = 0, edges = 0;
  for (const auto& l : r.lines) {
    vertices += l.nodes.size();
    edges += l.nodes.size() - 1 + (l.is_closed ? 1 : 0);
  }
  std::ostringstream out;
  out << std::setprecision(10)
      << "ply\nformat ascii 1.0\ncomment Ridge_valley_3 feature lines\nelement vertex " << vertices
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\nproperty float ny\n"
         "property float nz\nproperty float tx\nproperty float ty\nproperty float tz\nproperty float arc_length\n"
         "property float side0_nx\nproperty float side0_ny\nproperty float side0_nz\n"
         "property float side1_nx\nproperty float side1_ny\nproperty float side1_nz\n"
         "property float strength\nproperty float sharpness\nproperty float width\nproperty float contrast\n"
         "property int line\nproperty int feature_type\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "property float line_length\nproperty float line_strength\nproperty float line_sharpness\nproperty float line_width\n"
         "property float line_contrast\nproperty float line_crease_angle\n"
         "element edge "
      << edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (std::size_t l = 0; l < r.lines.size(); ++l) {
    const auto& line = r.lines[l];
    const Rgb c = feature_color(line.type);
    const double crease = RV::crease_angle(line);
    for (const auto& n : line.nodes)
      out << n.position << " " << n.normal << " " << n.tangent << " " << n.arc_length << " " << n.side_normals[0]
          << " " << n.side_normals[1] << " " << n.strength << " " << n.sharpness << " " << n.width << " " << n.contrast << " " << l << " "
          << RV::internal::sign_of(line.type) << " " << int(c.r) << " " << int(c.g) << " " << int(c.b) << " "
          << line.length << " " << line.strength << " " << line.sharpness << " " << line.width << " " << line.contrast << " "
          << crease << "\n";
  }
  std::size_t first = 0;
  for (const auto& line : r.lines) {
    const std::size_t n = line.nodes.size();
    for (std::size_t k = 0; k + 1 < n; ++k) out << first + k << " " << first + k + 1 << "\n";
    if (line.is_closed) out << first + n - 1 << " " << first << "\n";
    first += n;
  }
  write_text_atomically(file, o.input, out.str());
}

/// P' with feature_type (0 input, +1 ridge node, -1 valley node); the Boolean is_feature is
/// implied by it (PLY has no Boolean type: ply_copy() leaves it out)
inline void write_flagged_cloud(const std::string& file, const Options& o, const Point_set& cloud)
{
  write_point_cloud(file, o.input, cloud, std::vector<Column>(), o.ascii);
}

} // namespace rv3_tool

#endif // RV3_TOOL_OUTPUTS_H
