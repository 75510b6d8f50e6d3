// Negative compile test of the concept RidgeValleyTraits_3: each case (RV3_CASE = 1, 2, ...) calls a
// public function with a traits class that misses one requirement. The build must fail with the
// message of internal/Input/Traits_check.h that names it (test/Ridge_valley_3/CMakeLists.txt checks it).

#include <CGAL/estimate_mls_curvature.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/enhance_features.h>
#include <CGAL/segment_by_feature_lines.h>
#include <CGAL/Eigen_solver_traits.h>

#include <iterator>
#include <type_traits>
#include <vector>

namespace RV_np = CGAL::Ridge_valley_3::parameters;

struct With_coordinates
{
  double x() const { return 0.; }
  double y() const { return 0.; }
  double z() const { return 0.; }
};
struct Without_coordinates {};

// a point or vector type: with x(), y(), z() if `Coordinates`, built from three doubles if `Constructible`
template <typename Traits, bool Constructible = true, bool Coordinates = true>
struct Xyz : std::conditional_t<Coordinates, With_coordinates, Without_coordinates>
{
  typedef Traits R;  // for CGAL::Kernel_traits
  Xyz() {}
  template <bool C = Constructible, typename = std::enable_if_t<C> >
  Xyz(double, double, double) {}
};

#if RV3_CASE == 1
// no nested FT
struct Traits { typedef Xyz<Traits> Point_3; typedef Xyz<Traits> Vector_3; };
#elif RV3_CASE == 2
// Point_3 not constructible from three FT
struct Traits { typedef double FT; typedef Xyz<Traits, false> Point_3; typedef Xyz<Traits> Vector_3; };
#elif RV3_CASE == 3 || RV3_CASE == 5
// Vector_3 without x(), y(), z() (case 5: in segment_by_feature_lines())
struct Traits { typedef double FT; typedef Xyz<Traits> Point_3; typedef Xyz<Traits, true, false> Vector_3; };
#elif RV3_CASE == 4
// a model, but without Point_3 + Vector_3, which enhance_features() needs
struct Traits { typedef double FT; typedef Xyz<Traits> Point_3; typedef Xyz<Traits, true, true> Vector_3; };
#else
#error "RV3_CASE must be 1 to 5"
#endif

int main()
{
  std::vector<Traits::Point_3> points(100);
#if RV3_CASE == 2
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    points, CGAL::Constant_property_map<Traits::Point_3, CGAL::Ridge_valley_3::Mls_curvature<Traits> >(),
    RV_np::geom_traits(Traits()));
#elif RV3_CASE == 4
  std::vector<Traits::Vector_3> normals(100);
  std::vector<std::size_t> index(100);
  std::vector<CGAL::Ridge_valley_3::Feature_line<Traits> > lines;
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Solver;
  CGAL::enhance_features<CGAL::Sequential_tag>(
    index, lines,
    RV_np::point_map(CGAL::make_property_map(points)).normal_map(CGAL::make_property_map(normals))
      .geom_traits(Traits()).sparse_linear_solver(Solver()).enhancement_mode(CGAL::Ridge_valley_3::Enhancement_mode::CAD));
#elif RV3_CASE == 5
  std::vector<std::size_t> index(100), patch(100);
  std::vector<CGAL::Ridge_valley_3::Feature_line<Traits> > lines;
  CGAL::segment_by_feature_lines(index, lines, CGAL::make_property_map(patch),
                                 RV_np::point_map(CGAL::make_property_map(points)).geom_traits(Traits()));
#else
  std::vector<int> out;
  CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(points, std::back_inserter(out), RV_np::geom_traits(Traits()));
#endif
  return 0;
}
