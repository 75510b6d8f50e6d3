// Ridge and valley points of a point cloud by the extreme-point-distance criterion, and the
// feature polylines through them. Writes the feature points as PLY (with their type) and the
// lines in CGAL's polylines text format (one line per polyline: vertex count, then coordinates).
// Also writes the augmented cloud P' = P u Pf (input points plus feature points, flagged).
// Usage: detect_ridge_valley_points_example [input] [features.ply] [lines.polylines.txt] [augmented.ply]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : RV3_EXAMPLE_DATA_DIR "/sine_surface.xyz";
  const std::string features_file = argc > 2 ? argv[2] : "sine_surface_features.ply";
  const std::string lines_file = argc > 3 ? argv[3] : "sine_surface_lines.polylines.txt";
  const std::string augmented_file = argc > 4 ? argv[4] : "sine_surface_augmented.ply";

  Point_set points;
  if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }

  // Every default follows from the sampling density rho (mean distance to the 6 nearest other
  // points): r = 3 rho, EPD threshold = rho, coarser scales of spacing 2^k rho. Each feature point
  // records the spacing of the scale that found it, from which the lines take their link lengths.
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(points, std::back_inserter(features), points.parameters());

  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));

  // Which lines matter: the significance rule keeps the lines whose crease angle and contrast reach
  // half those of the model's most pronounced lines (both of the sine's lines; on a freeform scan it
  // drops the faint crests over its rounded parts). The extraction applies it when asked, with
  // .minimum_line_crease_angle(RV::automatic_threshold).minimum_line_contrast(RV::automatic_threshold);
  // here the lines are kept and the rule is shown line by line.
  const RV::Line_significance_thresholds significance = RV::line_significance_thresholds(lines);
  std::size_t significant = 0;
  for (const RV::Feature_line<Kernel>& line : lines) significant += RV::is_significant_line(line, significance);

  std::size_t ridges = 0;
  for (const RV::Feature_point<Kernel>& f : features) ridges += f.type == RV::Feature_type::RIDGE;
  std::cout << points.size() << " points: " << features.size() << " feature points (" << ridges << " ridge, "
            << features.size() - ridges << " valley), " << lines.size() << " feature lines, " << significant
            << " significant (crease angle >= " << significance.crease_angle << " degrees, contrast >= "
            << significance.contrast << ")" << std::endl;

  // Feature points with their normals and type (+1 ridge, -1 valley) for MeshLab / CloudCompare.
  Point_set out;
  out.add_normal_map();
  Point_set::Property_map<int> type = out.add_property_map<int>("feature_type", 0).first;
  for (const RV::Feature_point<Kernel>& f : features) {
    Point_set::Index i = *out.insert(f.position, f.normal);
    type[i] = f.type == RV::Feature_type::RIDGE ? 1 : -1;
  }
  std::ofstream polylines(lines_file);
  polylines.precision(10);
  for (const RV::Feature_line<Kernel>& line : lines) {
    const std::size_t count = line.nodes.size() + (line.is_closed ? 1 : 0);
    polylines << count;
    for (std::size_t k = 0; k < count; ++k) polylines << " " << line.nodes[k % line.nodes.size()].position;
    polylines << "\n";
    std::cout << "  " << (line.type == RV::Feature_type::RIDGE ? "ridge" : "valley") << " line, "
              << line.nodes.size() << " nodes, length " << line.nodes.back().arc_length << ", crease angle "
              << RV::crease_angle(line) << " degrees, contrast " << line.contrast << std::endl;
  }
  // P' = P u Pf with the properties "is_feature" and "feature_type"
  Point_set augmented = points;
  CGAL::Ridge_valley_3::augment_point_set(augmented, features);
  if (!CGAL::IO::write_point_set(features_file, out, CGAL::parameters::stream_precision(10)) || !polylines ||
      !CGAL::IO::write_point_set(augmented_file, augmented, CGAL::parameters::stream_precision(10))) {
    std::cerr << "Error: cannot write the outputs" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << features_file << ", " << lines_file << " and " << augmented_file << std::endl;
  return EXIT_SUCCESS;
}
