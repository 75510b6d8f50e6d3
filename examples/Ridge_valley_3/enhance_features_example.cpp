// Feature enhancement: detection of the ridge and valley points, feature lines, then conformal
// enhancement of the lines by an amplitude of 3 rho (ridges rise, valleys deepen). The feature-line
// nodes are first inserted into the cloud (P' = P u Pf), so that they end on the enhanced lines.
// Writes the enhanced cloud as PLY, with normals and "feature_type" (+1 ridge, -1 valley, 0 other).
// Usage: enhance_features_example [input] [output.ply]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>

#include <cstdlib>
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
  const std::string output = argc > 2 ? argv[2] : "sine_surface_enhanced.ply";

  Point_set points;
  if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }
  // enhancement needs oriented normals: estimate them if the file has none
  if (!points.has_normal_map()) {
    points.add_normal_map();
    CGAL::jet_estimate_normals<Concurrency_tag>(points, 18, points.parameters());
    CGAL::mst_orient_normals(points, 18, points.parameters());
  }

  // the sampling density rho, passed to every step (see the detection example)
  const double rho = CGAL::compute_average_spacing<Concurrency_tag>(points, 6) * 7. / 6.;
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(
    points, std::back_inserter(features),
    RV::parameters::combine(points.parameters(), RV::parameters::average_spacing(rho)));
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines), RV::parameters::average_spacing(rho));

  // P' = P u Pf: the line nodes become points of the cloud
  RV::augment_point_set(points, lines);

  // conformal enhancement by delta = 3 rho: enhance region 3 delta, maintain region 3 delta to 5 delta
  const RV::Enhancement_result<Kernel> result = CGAL::enhance_features<Concurrency_tag>(
    points, lines,
    RV::parameters::combine(points.parameters(),
                            RV::parameters::enhancement_mode(RV::Enhancement_mode::CONFORMAL)
                              .enhancement_amplitude(3. * rho)
                              .average_spacing(rho)));
  std::cout << points.size() << " points, " << lines.size() << " feature lines: " << result.message << std::endl;
  if (!result.success()) return EXIT_FAILURE;

  if (!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(10))) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << std::endl;
  return EXIT_SUCCESS;
}
