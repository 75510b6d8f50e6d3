// Named parameters: every package parameter chained with CGAL's point_map / normal_map / callback
// in both orders, combine() with a pack built by CGAL, and the same packs accepted by CGAL's own
// functions (which ignore the package's tags). Geometric traits: a minimal model of the concept
// RidgeValleyTraits_3 of the test's own (no CGAL kernel) through every public function; the models
// that are not are in compile_fail/ (negative compile tests). segment_by_feature_lines() with
// Simple_cartesian<double>, Epick and Epeck on a crease, whose ridge splits it in two, and its bad input.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/estimate_mls_curvature.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>
#include <CGAL/segment_by_feature_lines.h>
#include <CGAL/Eigen_solver_traits.h>

#include "test_utils.h"

#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Point_set_3<K::Point_3> Point_set;

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

// Reads back every value; the expected values are the ones the chains below set.
template <typename NP>
bool read_back(const NP& np, bool expect_cgal_maps, bool expect_geom_traits)
{
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::epd_threshold), 0.) == 0.25);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::normal_radius), 0.) == 6.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::gaussian_width), 0.) == 1.5);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::average_spacing), 0.) == 0.5);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::neighbor_screening), true) == false);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_amplitude), 0.) == 2.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::position_weight), 0.) == 0.3);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_mode), RV::Enhancement_mode::CONFORMAL) ==
        RV::Enhancement_mode::CAD);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::number_of_scales), 0u) == 3u);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhance_radius), 0.) == 4.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::maintain_radius), 0.) == 7.);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::adaptive_regions), false) == true);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::rotation_optimization), true) == false);
  CHECK(choose_parameter(get_parameter(np, RV::internal_np::enhancement_parameterization),
                         RV::Enhancement_parameterization::Z_ONLY) == RV::Enhancement_parameterization::FREE_3D);
  CHECK(choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), 0.) == 3.);
  CHECK((!is_default_parameter<NP, CGAL::internal_np::callback_t>::value));
  if (expect_cgal_maps) {
    CHECK((!is_default_parameter<NP, CGAL::internal_np::point_t>::value));
    CHECK((!is_default_parameter<NP, CGAL::internal_np::normal_t>::value));
  }
  // only Point_set_3::parameters() adds a geom_traits
  CHECK((is_default_parameter<NP, CGAL::internal_np::geom_traits_t>::value) == !expect_geom_traits);
  return true;
}

bool test_chains()
{
  Point_set ps;
  ps.add_normal_map();
  const std::function<bool(double)> cb = [](double) { return true; };
  // package names first, then CGAL's
  CHECK(read_back(RV_np::epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5).average_spacing(0.5)
                    .neighbor_screening(false).enhancement_amplitude(2.).position_weight(0.3)
                    .enhancement_mode(RV::Enhancement_mode::CAD)
                    .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                    .rotation_optimization(false).enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D)
                    .point_map(ps.point_map()).normal_map(ps.normal_map()).callback(cb).neighbor_radius(3.),
                  true, false));
  // CGAL's names first, then the package's
  CHECK(read_back(RV_np::point_map(ps.point_map()).normal_map(ps.normal_map()).callback(cb).neighbor_radius(3.)
                    .epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5).average_spacing(0.5)
                    .neighbor_screening(false).enhancement_amplitude(2.).position_weight(0.3)
                    .enhancement_mode(RV::Enhancement_mode::CAD)
                    .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                    .rotation_optimization(false).enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D),
                  true, false));
  // a pack built by CGAL, combined with package parameters
  CHECK(read_back(RV_np::combine(ps.parameters().callback(cb).neighbor_radius(3.),
                                 RV_np::epd_threshold(0.25).normal_radius(6.).gaussian_width(1.5)
                                   .average_spacing(0.5).neighbor_screening(false).enhancement_amplitude(2.)
                                   .position_weight(0.3).enhancement_mode(RV::Enhancement_mode::CAD)
                                   .number_of_scales(3u).enhance_radius(4.).maintain_radius(7.).adaptive_regions(true)
                                   .rotation_optimization(false)
                                   .enhancement_parameterization(RV::Enhancement_parameterization::FREE_3D)),
                  true, true));
  // in combine(), the second pack wins
  auto both = RV_np::combine(RV_np::epd_threshold(1.), RV_np::epd_threshold(2.));
  CHECK(choose_parameter(get_parameter(both, RV::internal_np::epd_threshold), 0.) == 2.);
  // defaults stay defaults
  CHECK((is_default_parameter<decltype(RV_np::default_values()), RV::internal_np::epd_threshold_t>::value));
  return true;
}

// CGAL's own functions accept the package's packs and ignore its tags.
bool test_cgal_accepts_packs()
{
  Point_set ps;
  for (int i = 0; i < 100; ++i) ps.insert(K::Point_3(i % 10, i / 10, 0.));
  const double a = CGAL::compute_average_spacing<CGAL::Sequential_tag>(ps, 4, ps.parameters());
  const double b = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
    ps, 4, RV_np::epd_threshold(0.1).point_map(ps.point_map()).enhancement_mode(RV::Enhancement_mode::SHARPEN));
  const double c = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
    ps, 4, RV_np::combine(ps.parameters(), RV_np::epd_threshold(0.1)));
  CHECK(a == b && b == c);
  // unit grid; CGAL divides the distances to the k = 4 nearest other points by k + 1:
  // (1 + 1 + 1 + 1) / 5 inside, more at the border
  CHECK(a >= 0.8 && a < 1.);
  return true;
}

// A model of RidgeValleyTraits_3 with nothing of a CGAL kernel: double coordinates, its own point and
// vector types with what the concept asks (construction from three FT, x(), y(), z(), and for
// enhance_features() Point_3 + Vector_3). The nested R makes CGAL::Kernel_traits find the traits
// class from the point type, as CGAL's point-set functions require to deduce a default geom_traits.
struct Minimal_traits;
template <int tag>  // 0: point, 1: vector
struct Minimal_xyz
{
  typedef Minimal_traits R;
  double c[3] = {0., 0., 0.};
  Minimal_xyz() {}
  Minimal_xyz(double x, double y, double z) : c{x, y, z} {}
  double x() const { return c[0]; }
  double y() const { return c[1]; }
  double z() const { return c[2]; }
};
struct Minimal_traits
{
  typedef double FT;
  typedef Minimal_xyz<0> Point_3;
  typedef Minimal_xyz<1> Vector_3;
};
Minimal_xyz<0> operator+(const Minimal_xyz<0>& p, const Minimal_xyz<1>& v)
{
  return Minimal_xyz<0>(p.x() + v.x(), p.y() + v.y(), p.z() + v.z());
}

/*
  Every public function on a cloud with Minimal_traits, and the same cloud with
  Simple_cartesian<double>: the package computes in double either way, so the results must be the
  same bit for bit (curvatures, feature points, lines, inserted points, enhanced positions), and the
  cloud must hold features (a crease: z = |x| rounded over 0.3, on a 41 x 41 grid).
*/
template <typename Traits>
struct Pipeline_output
{
  std::vector<double> values;  // every number the functions wrote, in order
  std::size_t features = 0, lines = 0, inserted = 0;
  bool enhanced = false;
};

/// the crease z = |x| rounded over |x| < 0.3, on a 41 x 41 grid of step 0.05 over [-1, 1]^2, with its normals
template <typename Point, typename Vector>
std::vector<std::pair<Point, Vector> > crease_cloud()
{
  std::vector<std::pair<Point, Vector> > cloud;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double x = -1. + 0.05 * i, y = -1. + 0.05 * j, r = 0.3;
      const double z = std::abs(x) > r ? std::abs(x) - r / 2. : x * x / (2. * r);
      const double slope = std::abs(x) > r ? (x > 0. ? 1. : -1.) : x / r, l = std::sqrt(1. + slope * slope);
      cloud.push_back(std::make_pair(Point(x, y, z), Vector(-slope / l, 0., 1. / l)));
    }
  return cloud;
}

template <typename Traits, typename Point, typename Vector>
Pipeline_output<Traits> run_pipeline()
{
  std::vector<std::pair<Point, Vector> > cloud = crease_cloud<Point, Vector>();  // enhanced in place
  typedef std::pair<Point, Vector> Item;
  typedef CGAL::First_of_pair_property_map<Item> Pmap;
  typedef CGAL::Second_of_pair_property_map<Item> Nmap;
  Pipeline_output<Traits> out;
  auto keep = [&](const auto& p) {
    out.values.push_back(CGAL::to_double(p.x()));
    out.values.push_back(CGAL::to_double(p.y()));
    out.values.push_back(CGAL::to_double(p.z()));
  };
  std::vector<RV::Mls_curvature<Traits> > curvature(cloud.size());
  std::vector<std::size_t> index(cloud.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::vector<Point> points;
  std::vector<Vector> normals;
  for (const Item& it : cloud) { points.push_back(it.first); normals.push_back(it.second); }
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    index, CGAL::make_property_map(curvature),
    RV_np::point_map(CGAL::make_property_map(points)).normal_map(CGAL::make_property_map(normals)).geom_traits(Traits()));
  for (const auto& c : curvature) { out.values.push_back(c.mean_curvature); keep(c.max_direction); }
  std::vector<RV::Feature_point<Traits> > features;
  CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(cloud, std::back_inserter(features),
                                                         RV_np::point_map(Pmap()).normal_map(Nmap()).geom_traits(Traits()));
  for (const auto& f : features) { keep(f.position); keep(f.normal); }
  std::vector<RV::Feature_line<Traits> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
  for (const auto& l : lines)
    for (const auto& nd : l.nodes) keep(nd.position);
  CGAL::Point_set_3<CGAL::Epick::Point_3> augmented;
  for (const Item& it : cloud) augmented.insert(CGAL::Epick::Point_3(it.first.x(), it.first.y(), it.first.z()));
  out.inserted = RV::augment_point_set(augmented, lines);
  for (auto i : augmented) keep(augmented.point(i));
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Solver;
  const RV::Enhancement_result<Traits> result = CGAL::enhance_features<CGAL::Sequential_tag>(
    cloud, lines,
    RV_np::point_map(Pmap()).normal_map(Nmap()).geom_traits(Traits()).sparse_linear_solver(Solver())
      .enhancement_mode(RV::Enhancement_mode::CAD));
  out.enhanced = result.status == RV::Enhancement_status::SUCCESS;
  for (const Item& it : cloud) { keep(it.first); keep(it.second); }
  std::vector<std::size_t> patch(cloud.size());
  out.values.push_back(double(CGAL::segment_by_feature_lines(
    index, lines, CGAL::make_property_map(patch), RV_np::point_map(CGAL::make_property_map(points)).geom_traits(Traits()))));
  for (std::size_t p : patch) out.values.push_back(double(p));
  out.features = features.size();
  out.lines = lines.size();
  return out;
}

bool test_minimal_traits()
{
  typedef CGAL::Simple_cartesian<double> Sc;
  const Pipeline_output<Minimal_traits> m = run_pipeline<Minimal_traits, Minimal_traits::Point_3, Minimal_traits::Vector_3>();
  const Pipeline_output<Sc> k = run_pipeline<Sc, Sc::Point_3, Sc::Vector_3>();
  std::cout << "  minimal traits: " << m.features << " feature points, " << m.lines << " lines, " << m.inserted
            << " points inserted, enhancement " << (m.enhanced ? "done" : "FAILED") << ", " << m.values.size() << " numbers written (Simple_cartesian<double>: " << k.features
            << ", " << k.lines << ", " << k.inserted << ", " << k.values.size() << ")" << std::endl;
  CHECK(m.features > 0 && m.lines > 0 && m.inserted > 0 && m.enhanced && k.enhanced);
  CHECK(m.values == k.values);
  return true;
}

/*
  The crease's ridge line runs along x = 0 over the whole grid (its ends extended to the border): two
  patches, the points with x < 0 in one and x > 0 in the other; the column x = 0 lies on the line and
  may go either way. The same with each kernel (the package computes in double).
*/
template <typename Kernel>
bool test_segmentation_with_kernel(const char* name)
{
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  typedef std::pair<Point, Vector> Item;
  const std::vector<Item> cloud = crease_cloud<Point, Vector>();
  std::vector<RV::Feature_point<Kernel> > features;
  CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
    cloud, std::back_inserter(features),
    RV_np::point_map(CGAL::First_of_pair_property_map<Item>()).normal_map(CGAL::Second_of_pair_property_map<Item>()));
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
  std::vector<std::size_t> index(cloud.size()), patch(cloud.size());
  std::vector<Point> points;
  for (std::size_t i = 0; i < cloud.size(); ++i) { index[i] = i; points.push_back(cloud[i].first); }
  const std::size_t patches =
    CGAL::segment_by_feature_lines(index, lines, CGAL::make_property_map(patch), RV_np::point_map(CGAL::make_property_map(points)));
  std::size_t left = patches, right = patches, wrong = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double x = CGAL::to_double(points[i].x());
    if (std::abs(x) < 0.025) continue;
    std::size_t& side = x < 0. ? left : right;
    if (side == patches) side = patch[i];
    wrong += patch[i] != side;
  }
  std::cout << "  " << name << ": " << lines.size() << " lines, " << patches << " patches, " << wrong
            << " points off their side's patch" << std::endl;
  CHECK(patches == 2 && left != right && wrong == 0);
  return true;
}

// bad lengths and non-finite line nodes throw std::invalid_argument
bool test_segmentation_bad_input()
{
  typedef std::pair<K::Point_3, K::Vector_3> Item;
  const std::vector<Item> cloud = crease_cloud<K::Point_3, K::Vector_3>();
  std::vector<K::Point_3> points;
  for (const Item& it : cloud) points.push_back(it.first);
  std::vector<std::size_t> index(points.size()), patch(points.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::vector<RV::Feature_line<K> > lines(1);
  lines[0].nodes.resize(2);
  lines[0].nodes[1].position = K::Point_3(0., 1., 0.);
  auto throws = [&](const auto& np) {
    try {
      CGAL::segment_by_feature_lines(index, lines, CGAL::make_property_map(patch),
                                     RV_np::combine(RV_np::point_map(CGAL::make_property_map(points)), np));
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  CHECK(throws(RV_np::barrier_width(-1.)));
  CHECK(throws(RV_np::gap_closing_length(std::numeric_limits<double>::quiet_NaN())));
  CHECK(throws(RV_np::average_spacing(-0.1)));
  CHECK(!throws(RV_np::barrier_width(0.1)));
  lines[0].nodes[1].position = K::Point_3(0., std::numeric_limits<double>::infinity(), 0.);
  CHECK(throws(RV_np::default_values()));
  return true;
}

int main()
{
  bool ok = true;
  ok = test::report("parameter chains", test_chains()) && ok;
  ok = test::report("CGAL functions accept the packs", test_cgal_accepts_packs()) && ok;
  ok = test::report("a minimal traits class of RidgeValleyTraits_3", test_minimal_traits()) && ok;
  bool segmentation = test_segmentation_with_kernel<K>("Simple_cartesian<double>");
  segmentation = test_segmentation_with_kernel<CGAL::Epick>("Epick") && segmentation;
  segmentation = test_segmentation_with_kernel<CGAL::Epeck>("Epeck") && segmentation;
  ok = test::report("segmentation with each kernel", segmentation) && ok;
  ok = test::report("segmentation: bad input", test_segmentation_bad_input()) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
