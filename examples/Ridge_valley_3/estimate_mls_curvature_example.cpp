// Mean, Gaussian and principal curvatures of a point cloud on its MLS surface, written as PLY
// properties, then the ridge and valley points of the same cloud: both calls share one prepared
// cloud (kd-tree, spacing, stray points, normals computed once).
// Usage: estimate_mls_curvature_example [input.ply|.xyz|.off] [output.ply]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/estimate_mls_curvature.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/Ridge_valley_3/Prepared_cloud.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::FT FT;
typedef Kernel::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
typedef CGAL::Ridge_valley_3::Mls_curvature<Kernel> Curvature;
namespace RV = CGAL::Ridge_valley_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : RV3_EXAMPLE_DATA_DIR "/sine_surface.xyz";
  const std::string output = argc > 2 ? argv[2] : "sine_surface_curvature.ply";

  Point_set points;
  if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
    std::cerr << "Error: cannot read points from " << input << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << points.size() << " points, " << (points.has_normal_map() ? "with" : "without")
            << " normals (estimated and oriented when absent)" << std::endl;

  // What every function computes first, once for both calls below; each call checks that it gets
  // the points the cloud was prepared from.
  const RV::Prepared_cloud prepared = RV::prepare_cloud<Concurrency_tag>(points, points.parameters());
  const auto parameters = RV::parameters::combine(points.parameters(), RV::parameters::prepared_cloud(prepared));
  std::cout << "average spacing " << prepared.average_spacing() << ", " << prepared.number_of_stray_points()
            << " stray points" << std::endl;

  // Default radius: 3 x the average spacing; the curvature of each point goes to a property.
  Point_set::Property_map<Curvature> curvature =
    points.add_property_map<Curvature>("curvature").first;
  CGAL::estimate_mls_curvature<Concurrency_tag>(points, curvature, parameters);
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<Concurrency_tag>(points, std::back_inserter(features), parameters);
  std::cout << features.size() << " ridge and valley points" << std::endl;

  // Scalar properties that viewers (MeshLab, CloudCompare) display.
  Point_set::Property_map<FT> mean = points.add_property_map<FT>("mean_curvature", 0).first;
  Point_set::Property_map<FT> gauss = points.add_property_map<FT>("gaussian_curvature", 0).first;
  FT lowest = 0, highest = 0;
  for (Point_set::Index i : points) {
    mean[i] = curvature[i].mean_curvature;
    gauss[i] = curvature[i].gaussian_curvature;
    lowest = (std::min)(lowest, mean[i]);
    highest = (std::max)(highest, mean[i]);
  }
  points.remove_property_map(curvature);  // a struct property cannot be written to PLY

  std::cout << "mean curvature from " << lowest << " (valleys) to " << highest << " (ridges)" << std::endl;
  if (!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(10))) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << std::endl;
  return EXIT_SUCCESS;
}
