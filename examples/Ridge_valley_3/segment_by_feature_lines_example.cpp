// Segmentation of a point cloud by its feature lines: detection, lines, then the patches that the
// lines bound, written as PLY with the property "patch" (an integer per point, from 0). On the sine
// surface z = 2 sin x (1 + y / 10) the ridge and the valley cut the cloud into three strips.
// Usage: segment_by_feature_lines_example [input] [segments.ply]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/segment_by_feature_lines.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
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
  const std::string output = argc > 2 ? argv[2] : "sine_surface_segments.ply";
  Point_set points;
  if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(points, std::back_inserter(features), points.parameters());
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));

  // The sine's ridge and valley are smooth (no crease): every line bounds patches, whatever the
  // angle between its side normals (the default, 20 degrees, keeps the creases of CAD parts only).
  Point_set::Property_map<int> patch = points.add_property_map<int>("patch", 0).first;
  const std::size_t patches = CGAL::segment_by_feature_lines<Concurrency_tag>(
    points, lines, patch, RV::parameters::combine(points.parameters(), RV::parameters::minimum_crease_angle(0.)));

  std::cout << points.size() << " points, " << lines.size() << " feature lines: " << patches << " patches" << std::endl;
  std::ofstream out(output, std::ios::binary);
  if (!CGAL::IO::write_PLY(out, points)) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << std::endl;
  return EXIT_SUCCESS;
}
