// The pictures of `--render`: the cloud coloured by mean curvature, the EPD heat map (Fig. 5(d) of
// the paper), the feature lines over the cloud, and the enhancement before/after side by side from
// one camera, shaded with the normals (the paper's argument: enhanced features show in shading).

#ifndef RV3_TOOL_PICTURES_H
#define RV3_TOOL_PICTURES_H

#include <rv3_tool/files.h>
#include <rv3_tool/outputs.h>
#include <rv3_tool/png_renderer.h>
#include <rv3_tool/splat_spacing.h>

#include <string>
#include <vector>

namespace rv3_tool {

struct Cloud_arrays
{
  std::vector<Vec3> positions, normals;
};

inline Cloud_arrays arrays_of(const Point_set& s)
{
  Cloud_arrays a;
  for (Point_set::Index i : s) {
    const Point& p = s.point(i);
    a.positions.push_back(Vec3{p.x(), p.y(), p.z()});
    if (s.has_normal_map()) {
      const Vector& n = s.normal(i);
      a.normals.push_back(Vec3{n.x(), n.y(), n.z()});
    }
  }
  return a;
}

class Pictures
{
public:
  Pictures(const Options& o, const Results& r)
    : o_(o), r_(r), cloud_(arrays_of(r.input)), box_(bounding_box(cloud_.positions))
  {
    splat_radius_ = splat_radius_of(cloud_.positions, r.rho);  // bridges the gaps of scan lines (splat_spacing.h)
    view_.azimuth_deg = o.azimuth;
    view_.elevation_deg = o.elevation;
    view_.width = o.image_width;
    view_.height = o.image_height;
    if (r.has_enhanced) box_ = united(box_, bounding_box(arrays_of(r.enhanced).positions));
  }

  /// writes `file` and returns its name
  void save(const Image& image, const std::string& file) const
  {
    write_atomically(file, o_.input, [&](const std::string& tmp) {
      std::string error;
      return image.write_png(tmp, error);
    });
  }

  Image colored(const std::vector<Rgb>& colors) const
  {
    Renderer renderer(view_, box_);
    renderer.draw_points(cloud_.positions, cloud_.normals, colors, splat_radius());
    return renderer.image();
  }

  Image mean_curvature() const { return colored(mean_curvature_colors(r_)); }

  Image epd(double tau) const { return colored(epd_colors(r_, tau)); }

  Image lines() const
  {
    Renderer renderer(view_, box_);
    renderer.draw_points(cloud_.positions, cloud_.normals, std::vector<Rgb>(cloud_.positions.size(), surface_color),
                         splat_radius());
    const Rgb dropped{120, 120, 120};  // the lines that the significance rule dropped: thin, grey
    draw_lines(renderer, r_.dropped_lines, &dropped, 1.5);
    draw_lines(renderer, r_.lines);
    return renderer.image();
  }

  /// the cloud coloured by patch, the lines over it
  Image segments() const
  {
    Renderer renderer(view_, box_);
    renderer.draw_points(cloud_.positions, cloud_.normals, patch_colors(r_), splat_radius());
    const Rgb dark{40, 40, 40};
    draw_lines(renderer, r_.lines, &dark, 2.);
    return renderer.image();
  }

  /// the augmented cloud before and the enhanced cloud after, grey, shaded by their normals
  Image before_after() const
  {
    return side_by_side(shaded(r_.augmented), shaded(r_.enhanced));
  }

private:
  /// `lines`, in their type's colour or in `color` if given, `width` pixels wide
  void draw_lines(Renderer& renderer, const std::vector<RV::Feature_line<Kernel> >& lines, const Rgb* color = nullptr,
                  double width = 3.) const
  {
    for (const auto& line : lines) {
      std::vector<Vec3> v;
      for (const auto& n : line.nodes) v.push_back(Vec3{n.position.x(), n.position.y(), n.position.z()});
      if (line.is_closed && !v.empty()) v.push_back(v.front());
      renderer.draw_polyline(v, color ? *color : feature_color(line.type), width);
    }
  }

  Image shaded(const Point_set& s) const
  {
    const Cloud_arrays a = arrays_of(s);
    Renderer renderer(view_, box_);
    renderer.draw_points(a.positions, a.normals, std::vector<Rgb>(a.positions.size(), surface_color), splat_radius());
    return renderer.image();
  }

  double splat_radius() const { return splat_radius_; }

  const Rgb surface_color{200, 200, 200};
  const Options& o_;
  const Results& r_;
  Cloud_arrays cloud_;
  Bounding_box box_;
  View view_;
  double splat_radius_ = 0.;
};

} // namespace rv3_tool

#endif // RV3_TOOL_PICTURES_H
