// Named parameters: every package parameter chained with CGAL's point_map / normal_map / callback
// in both orders, combine() with a pack built by CGAL, and the same packs accepted by CGAL's own
// functions (which ignore the package's tags). Geometric traits: a minimal model of the concept
// RidgeValleyTraits_3 of the test's own (no CGAL kernel) through every public function; the models
// that are not are in compile_fail/ (negative compile tests). segment_by_feature_lines() with
// Simple_cartesian<double>, Epick and Epeck on a crease, whose ridge splits it in two (the same patches
// sequentially and in parallel), and its bad input.
// A prepared cloud (Prepared_cloud.h) changes no result, with each kernel, and is refused for other input.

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
#include <CGAL/Ridge_valley_3/Prepared_cloud.h>
#include <CGAL/Eigen_solver_traits.h>

#include "test_utils.h"

#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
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
  may go either way. Two points isolated above the faces (no other point within the graph radius)
  join the patch of their side, not patches of their own. The same with each kernel (the package
  computes in double).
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
  std::vector<Point> points;
  for (const Item& item : cloud) points.push_back(item.first);
  // two isolated points 0.3 above the faces (0.21, 3.7 rho, from the surface): no graph link reaches them
  const std::size_t on_surface = points.size();
  points.push_back(Point(-0.6, 0., 0.6 - 0.15 + 0.3));
  points.push_back(Point(0.6, 0.3, 0.6 - 0.15 + 0.3));
  std::vector<std::size_t> index(points.size()), patch(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) index[i] = i;
  const std::size_t patches =
    CGAL::segment_by_feature_lines(index, lines, CGAL::make_property_map(patch), RV_np::point_map(CGAL::make_property_map(points)));
  std::size_t left = patches, right = patches, wrong = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = CGAL::to_double(points[i].x());
    if (std::abs(x) < 0.025) continue;
    std::size_t& side = x < 0. ? left : right;
    if (side == patches) side = patch[i];
    wrong += patch[i] != side;
  }
  std::vector<std::size_t> parallel_patch(points.size());
  const std::size_t parallel_patches = CGAL::segment_by_feature_lines<CGAL::Parallel_if_available_tag>(
    index, lines, CGAL::make_property_map(parallel_patch), RV_np::point_map(CGAL::make_property_map(points)));
  std::cout << "  " << name << ": " << lines.size() << " lines, " << patches << " patches, " << wrong
            << " points off their side's patch (the " << points.size() - on_surface << " isolated ones counted); Parallel_if_available_tag "
            << (parallel_patches == patches && parallel_patch == patch ? "identical" : "DIFFERENT") << std::endl;
  CHECK(patches == 2 && left != right && wrong == 0);
  CHECK(parallel_patches == patches && parallel_patch == patch);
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

/*
  What the functions wrote on `cloud` (curvatures, fit statuses, feature points, enhanced points),
  each given the prepared cloud `prepared` if it is not empty; `with_normals`: the curvature and the
  detection read the normals (otherwise they estimate them; the enhancement always reads them).
*/
template <typename Kernel>
std::vector<double> results_of_calls(const std::vector<std::pair<typename Kernel::Point_3, typename Kernel::Vector_3> >& cloud,
                                     bool with_normals, const RV::Prepared_cloud& prepared, std::size_t& features)
{
  std::vector<typename Kernel::Point_3> points;
  std::vector<typename Kernel::Vector_3> normals;
  for (const auto& item : cloud) { points.push_back(item.first); normals.push_back(item.second); }
  std::vector<std::size_t> index(cloud.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  const auto point_map = CGAL::make_property_map(points);
  const auto normal_map = CGAL::make_property_map(normals);
  std::vector<double> values;
  auto keep = [&](const auto& p) {
    values.push_back(CGAL::to_double(p.x()));
    values.push_back(CGAL::to_double(p.y()));
    values.push_back(CGAL::to_double(p.z()));
  };
  std::vector<RV::Mls_curvature<Kernel> > curvature(cloud.size());
  std::vector<RV::Fit_status> status(cloud.size());
  std::vector<RV::Feature_point<Kernel> > found;
  // every call with the prepared cloud if there is one
  auto with_prepared = [&](const auto& np, const auto& call) {
    if (prepared.number_of_points() > 0) call(RV_np::combine(np, RV_np::prepared_cloud(prepared)));
    else call(np);
  };
  auto curvature_and_points = [&](const auto& np) {
    CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
      index, CGAL::make_property_map(curvature), RV_np::combine(np, RV_np::fit_status_map(CGAL::make_property_map(status))));
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(index, std::back_inserter(found), np);
  };
  if (with_normals) with_prepared(RV_np::point_map(point_map).normal_map(normal_map), curvature_and_points);
  else with_prepared(RV_np::point_map(point_map), curvature_and_points);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    values.push_back(CGAL::to_double(curvature[i].mean_curvature));
    values.push_back(double(int(status[i])));
  }
  for (const auto& f : found) { keep(f.position); keep(f.normal); }
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(found, std::back_inserter(lines));
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Solver;
  with_prepared(RV_np::point_map(point_map).normal_map(normal_map).sparse_linear_solver(Solver())
                  .enhancement_mode(RV::Enhancement_mode::CAD),
                [&](const auto& np) { CGAL::enhance_features<CGAL::Sequential_tag>(index, lines, np); });
  for (std::size_t i = 0; i < cloud.size(); ++i) { keep(points[i]); keep(normals[i]); }
  features = found.size();
  return values;
}

/// the crease with Gaussian noise of 0.2 rho along z and `outliers` points 10 rho above it
template <typename Kernel>
std::vector<std::pair<typename Kernel::Point_3, typename Kernel::Vector_3> > noisy_crease(std::size_t outliers)
{
  typedef typename Kernel::Point_3 Point;
  std::vector<std::pair<Point, typename Kernel::Vector_3> > cloud = crease_cloud<Point, typename Kernel::Vector_3>();
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0., 0.01);  // rho = 0.05
  for (auto& item : cloud)
    item.first = Point(item.first.x(), item.first.y(), item.first.z() + noise(random));
  for (std::size_t k = 0; k < outliers; ++k) {
    auto item = cloud[(k * 337) % cloud.size()];
    item.first = Point(item.first.x(), item.first.y(), item.first.z() + 0.5);
    cloud.push_back(item);
  }
  return cloud;
}

/*
  The same calls with and without a prepared cloud write the same numbers, bit for bit: on the crease
  with its normals, and on a noisy crease with 5 outliers without normals (estimated normals, the
  noise smoothing, the stray points left out).
*/
template <typename Kernel>
bool test_prepared_cloud_with_kernel(const char* name)
{
  typedef std::pair<typename Kernel::Point_3, typename Kernel::Vector_3> Item;
  typedef CGAL::First_of_pair_property_map<Item> Pmap;
  for (int with_normals = 1; with_normals >= 0; --with_normals) {
    const std::vector<Item> cloud = with_normals ? crease_cloud<typename Kernel::Point_3, typename Kernel::Vector_3>()
                                                 : noisy_crease<Kernel>(5);
    const RV::Prepared_cloud prepared =
      with_normals ? RV::prepare_cloud(cloud, RV_np::point_map(Pmap()).normal_map(CGAL::Second_of_pair_property_map<Item>()))
                   : RV::prepare_cloud(cloud, RV_np::point_map(Pmap()));
    std::size_t features_alone = 0, features_prepared = 0;
    const std::vector<double> alone = results_of_calls<Kernel>(cloud, with_normals, RV::Prepared_cloud(), features_alone);
    const std::vector<double> shared = results_of_calls<Kernel>(cloud, with_normals, prepared, features_prepared);
    std::cout << "  " << name << (with_normals ? ", crease with normals: " : ", noisy crease without normals: ")
              << prepared.number_of_points() << " points, " << prepared.number_of_stray_points() << " stray, rho "
              << prepared.average_spacing() << ", " << features_alone << " / " << features_prepared
              << " feature points, " << alone.size() << " numbers, " << (alone == shared ? "identical" : "DIFFERENT")
              << std::endl;
    CHECK(features_alone > 0 && alone.size() > 4 * cloud.size());
    CHECK(alone == shared);
    CHECK(prepared.has_normals() == bool(with_normals));
    CHECK(with_normals || prepared.number_of_stray_points() == 5);
  }
  return true;
}

// a prepared cloud is refused for other points, other normals, another spacing or no normals
bool test_prepared_cloud_refused()
{
  typedef std::pair<K::Point_3, K::Vector_3> Item;
  typedef CGAL::First_of_pair_property_map<Item> Pmap;
  typedef CGAL::Second_of_pair_property_map<Item> Nmap;
  std::vector<Item> cloud = crease_cloud<K::Point_3, K::Vector_3>();
  const RV::Prepared_cloud prepared = RV::prepare_cloud(cloud, RV_np::point_map(Pmap()).normal_map(Nmap()));
  auto throws = [&](const std::vector<Item>& points, const auto& np) {
    std::vector<RV::Feature_point<K> > found;
    try {
      CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(points, std::back_inserter(found),
                                                             RV_np::combine(RV_np::point_map(Pmap()), np));
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  CHECK(!throws(cloud, RV_np::normal_map(Nmap()).prepared_cloud(prepared)));
  CHECK(throws(cloud, RV_np::normal_map(Nmap()).prepared_cloud(RV::Prepared_cloud())));
  CHECK(throws(cloud, RV_np::prepared_cloud(prepared)));  // without the normals it was prepared with
  CHECK(throws(cloud, RV_np::normal_map(Nmap()).prepared_cloud(prepared).average_spacing(0.05)));
  std::vector<Item> moved = cloud;
  moved[17].first = K::Point_3(moved[17].first.x(), moved[17].first.y(), moved[17].first.z() + 1e-9);
  CHECK(throws(moved, RV_np::normal_map(Nmap()).prepared_cloud(prepared)));
  std::vector<Item> turned = cloud;
  turned[3].second = K::Vector_3(0., 0.1, 1.);
  CHECK(throws(turned, RV_np::normal_map(Nmap()).prepared_cloud(prepared)));
  std::vector<Item> fewer(cloud.begin(), cloud.end() - 1);
  CHECK(throws(fewer, RV_np::normal_map(Nmap()).prepared_cloud(prepared)));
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
  bool prepared = test_prepared_cloud_with_kernel<K>("Simple_cartesian<double>");
  prepared = test_prepared_cloud_with_kernel<CGAL::Epick>("Epick") && prepared;
  prepared = test_prepared_cloud_with_kernel<CGAL::Epeck>("Epeck") && prepared;
  prepared = test_prepared_cloud_with_kernel<Minimal_traits>("minimal traits") && prepared;
  ok = test::report("a prepared cloud changes no result", prepared) && ok;
  ok = test::report("a prepared cloud refused for other input", test_prepared_cloud_refused()) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
