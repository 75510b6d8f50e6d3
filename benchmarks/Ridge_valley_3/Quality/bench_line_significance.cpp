// Line significance: which of the detected lines the significance rule keeps, against the lines a
// person would draw.
//
// Models: CGAL's kitten scan (data/points_3/kitten.xyz, its normals), armadillo and bunny00 (the
// vertices of data/meshes/*.off, normals estimated by the package), and the blurred CAD parts of the
// detection benchmark (mesh:NAME: 20000 area-uniform random samples of the mesh blurred by a Gaussian
// of sigma = 2 rho, exact normals; Quality/mesh_cases.h). For each: the package's detection and lines
// with their defaults (the rule off), then the rules below applied to those lines.
//
// Truth, never from the package's measures: a detected line is a feature when at least half of its
// nodes lie within 2 rho (the package's spacing; --tolerance) of
//   - a CAD part's crest lines (the images of its sharp edges, dihedral angle above 30 degrees, on the
//     blurred surface: mesh_cases.h);
//   - a freeform model's labelled strokes (Quality/line_labels/NAME.xyz): the lines judged by hand, by
//     looking at renderings of the model with every detected line numbered, to be lines a person would
//     draw (the rims of ears and of a base, a tail, the valley of a neck), written as points along them;
//     models without a label file are reported without scores.
// Rules: auto (the package's automatic thresholds: half the length-weighted 90th percentile of the
// crease angle and of the contrast), the same with only one of the two tests, fixed thresholds
// (20 degrees, 0.5), and none. Scores: precision and recall of the kept lines, by count and by length.
//
// Then, on the models without a truth of crest lines (freeform), the program's default enhancement
// (conformal, 3 rho, enhance region 9 rho) of the augmented cloud with the kept lines (auto), the same
// with adaptive regions (the program's --adaptive), and with every line (none), as the `# enhancement` rows: the input points moved, and over the points outside
// the enhanced band (the point and its 8 nearest farther than 9 rho from every line node) the largest
// displacement and the normal field's variation (mean angle between a point's normal and its 8
// nearest neighbours'), before and after. Normals of a model without them: the package's (the MLS
// normals of the detection, as the program gives them).
//
// Usage: bench_line_significance [--models kitten,armadillo,bunny00,mesh:fandisk,mesh:joint]
//                                [--data DIR (default: the package's data/cgal)] [--labels DIR]
//                                [--tolerance T: in rho, default 2]
//                                [--lines yes: a `# line` row per line (length in rho, crease angle,
//                                 contrast, feature, kept by the automatic rule)]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <boost/iterator/counting_iterator.hpp>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/Ridge_valley_3/Prepared_cloud.h>

#include "mesh_cases.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::Search_traits_3<K> Search_traits;
typedef CGAL::Orthogonal_k_neighbor_search<Search_traits> Neighbor_search;
typedef Neighbor_search::Tree Tree;
// the same over point indices, for neighbours of the cloud's own points (coincident points kept apart)
typedef CGAL::Search_traits_adapter<std::size_t, CGAL::Pointer_property_map<Point>::type, Search_traits> Index_traits;
typedef CGAL::Orthogonal_k_neighbor_search<Index_traits> Index_search;
typedef CGAL::Point_set_3<Point, Vector> Point_set;

struct Model
{
  std::string name;
  std::vector<PN> points;
  bool normals = false;
  std::vector<Point> truth;  // points along the lines a person would draw (empty: not labelled)
};

// x y z per line, '#' comments
std::vector<Point> read_strokes(const std::string& file)
{
  std::vector<Point> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double x, y, z;
    if (s >> x >> y >> z) out.push_back(Point(x, y, z));
  }
  return out;
}

Model load(const std::string& name, const std::string& data, const std::string& labels)
{
  Model m;
  m.name = name;
  if (name.rfind("mesh:", 0) == 0) {
    const quality::Case c = quality::mesh_case(data, name.substr(5), 20000, 2., 1);
    for (const bench::Sample& s : c.samples)
      m.points.push_back(PN(Point(s.p[0], s.p[1], s.p[2]), Vector(s.n[0], s.n[1], s.n[2])));
    m.normals = true;
    for (const quality::Line& l : c.lines)
      for (const quality::P3& p : l.pts) m.truth.push_back(Point(p[0], p[1], p[2]));
    return m;
  }
  const std::string file = data + "/" + name + (name == "kitten" ? ".xyz" : ".off");
  m.normals = name == "kitten";
  if (!CGAL::IO::read_points(file, std::back_inserter(m.points),
                             CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
                               .normal_map(CGAL::Second_of_pair_property_map<PN>()))) {
    std::fprintf(stderr, "cannot read %s (scripts/fetch_cgal_data.sh fetches it)\n", file.c_str());
    std::exit(1);
  }
  std::ifstream probe(labels + "/" + name + ".xyz");
  if (probe) m.truth = read_strokes(labels + "/" + name + ".xyz");
  return m;
}

// whether at least half of the line's nodes lie within `tolerance` of the truth
bool is_feature(const RV::Feature_line<K>& line, const Tree& truth, double tolerance)
{
  std::size_t near = 0;
  for (const auto& n : line.nodes) {
    Neighbor_search search(truth, n.position, 1);
    near += std::sqrt(search.begin()->second) <= tolerance;
  }
  return 2 * near >= line.nodes.size();
}

// the mean angle (degrees) between the normal of each of `which` and those of its `nearest`
double normal_variation(const std::vector<Vector>& n, const std::vector<std::size_t>& which,
                        const std::vector<std::vector<std::size_t> >& nearest)
{
  double sum = 0.;
  std::size_t count = 0;
  for (std::size_t i : which)
    for (std::size_t j : nearest[i]) {
      const double c = std::abs(n[i] * n[j]) / std::sqrt(n[i].squared_length() * n[j].squared_length());
      sum += std::acos((std::min)(1., c)) * 180. / CGAL_PI;
      ++count;
    }
  return count ? sum / count : 0.;
}

// the `# enhancement` row of `lines` on the model (see the header)
void enhancement_row(const std::string& name, const char* rule, const std::vector<PN>& points,
                     const std::vector<RV::Feature_line<K> >& lines, double rho, bool adaptive = false)
{
  Point_set cloud(true);
  for (const PN& p : points) cloud.insert(p.first, p.second);
  RV::augment_point_set(cloud, lines);
  // the program's defaults: 3 rho, or with --adaptive the amplitude and regions of each node from its
  // affiliated points (amplitude 0: automatic)
  const RV::Enhancement_result<K> result = CGAL::enhance_features<CGAL::Parallel_if_available_tag>(
    cloud, lines, RV::parameters::combine(cloud.parameters(), RV::parameters::enhancement_mode(RV::Enhancement_mode::CONFORMAL)
                                                                .enhancement_amplitude(adaptive ? 0. : 3. * rho)
                                                                .adaptive_regions(adaptive)
                                                                .average_spacing(rho)));
  std::vector<Point> before, after;
  std::vector<Vector> n_before, n_after;
  for (std::size_t i = 0; i < points.size(); ++i) {
    before.push_back(points[i].first);
    n_before.push_back(points[i].second);
    after.push_back(cloud.point(Point_set::Index(std::uint32_t(i))));
    n_after.push_back(cloud.normal(Point_set::Index(std::uint32_t(i))));
  }
  std::vector<Point> nodes;
  for (const auto& l : lines)
    for (const auto& nd : l.nodes) nodes.push_back(nd.position);
  const CGAL::Pointer_property_map<Point>::type positions = CGAL::make_property_map(before);
  const Index_search::Tree cloud_tree(boost::counting_iterator<std::size_t>(0),
                                      boost::counting_iterator<std::size_t>(before.size()), Index_search::Splitter(),
                                      Index_traits(positions));
  const Index_search::Distance distance(positions);
  std::vector<std::vector<std::size_t> > nearest(before.size());
  std::vector<double> to_line(before.size(), std::numeric_limits<double>::infinity());
  const Tree node_tree(nodes.begin(), nodes.end());
  for (std::size_t i = 0; i < before.size(); ++i) {
    Index_search search(cloud_tree, before[i], 9, 0, true, distance);
    for (const auto& hit : search)
      if (hit.first != i) nearest[i].push_back(hit.first);
    if (!nodes.empty()) to_line[i] = std::sqrt(Neighbor_search(node_tree, before[i], 1).begin()->second);
  }
  const double band = 9. * rho;
  std::vector<std::size_t> outside;
  std::size_t moved = 0;
  double worst = 0., squared = 0.;
  for (std::size_t i = 0; i < before.size(); ++i) {
    moved += before[i] != after[i];
    squared += CGAL::squared_distance(before[i], after[i]);
    bool out = to_line[i] > band;
    for (std::size_t j : nearest[i]) out = out && to_line[j] > band;
    if (!out) continue;
    outside.push_back(i);
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(before[i], after[i])) / rho);
  }
  std::printf("# enhancement, %s, %s, %zu lines, %s, moved %zu of %zu (RMS move of all %.3f rho), outside the band %zu, "
              "largest move there %.3g rho, normal variation there %.3f -> %.3f degrees\n",
              name.c_str(), rule, lines.size(), result.message.c_str(), moved, before.size(),
              std::sqrt(squared / double(before.size())) / rho, outside.size(), worst,
              normal_variation(n_before, outside, nearest), normal_variation(n_after, outside, nearest));
}

struct Rule
{
  const char* name;
  double angle, contrast;  // RV::automatic_threshold or a value
};

int main(int argc, char** argv)
{
  std::string models = "kitten,armadillo,bunny00,mesh:fandisk,mesh:joint", data = RV3_CGAL_DATA_DIR,
              labels = RV3_LINE_LABELS_DIR;
  bool each_line = false;
  double tolerance = 2.;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--models") models = argv[i + 1];
    else if (flag == "--data") data = argv[i + 1];
    else if (flag == "--labels") labels = argv[i + 1];
    else if (flag == "--lines") each_line = std::string(argv[i + 1]) == "yes";
    else if (flag == "--tolerance") tolerance = std::atof(argv[i + 1]);
    else { std::fprintf(stderr, "unknown option %s\n", argv[i]); return 2; }
  }
  const double A = RV::automatic_threshold;
  const Rule rules[] = {{"auto", A, A}, {"auto_angle_only", A, 0.}, {"auto_contrast_only", 0., A},
                        {"fixed_20deg_0.5", 20., 0.5}, {"none", 0., 0.}};
  std::printf("# model, points, rho, rule, angle_threshold, contrast_threshold, lines, features, kept, kept_features, "
              "precision, recall, length_precision, length_recall\n");
  for (const std::string& name : bench::split_list(models)) {
    const Model m = load(name, data, labels);
    // the points by index, so that the curvature map (the MLS normals) has a key
    std::vector<RV::Feature_point<K> > features;
    std::vector<RV::Mls_curvature<K> > curvature(m.points.size());
    std::vector<Point> positions;
    std::vector<Vector> normals;
    std::vector<std::size_t> indices;
    for (const PN& p : m.points) {
      indices.push_back(positions.size());
      positions.push_back(p.first);
      normals.push_back(p.second);
    }
    const auto np = RV_np::point_map(CGAL::make_property_map(positions)).curvature_map(CGAL::make_property_map(curvature));
    std::vector<PN> points = m.points;
    if (m.normals)
      CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
        indices, std::back_inserter(features), np.normal_map(CGAL::make_property_map(normals)));
    else {  // the package estimates the normals; the points then take its MLS normals, as in the program
      CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(indices, std::back_inserter(features), np);
      for (std::size_t i = 0; i < points.size(); ++i) points[i].second = curvature[i].normal;
    }
    std::vector<RV::Feature_line<K> > lines;
    CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
    const double rho = RV::prepare_cloud(points, RV_np::point_map(CGAL::First_of_pair_property_map<PN>())).average_spacing();
    std::vector<char> truth(lines.size(), 0);
    double feature_length = 0.;
    std::size_t feature_count = 0;
    if (!m.truth.empty()) {
      const Tree tree(m.truth.begin(), m.truth.end());
      for (std::size_t i = 0; i < lines.size(); ++i) {
        truth[i] = is_feature(lines[i], tree, tolerance * rho);
        feature_count += truth[i];
        if (truth[i]) feature_length += CGAL::to_double(lines[i].length);
      }
    }
    for (const Rule& rule : rules) {
      const RV::Line_significance_thresholds t = RV::line_significance_thresholds(
        lines, RV_np::minimum_line_crease_angle(rule.angle).minimum_line_contrast(rule.contrast));
      std::size_t kept = 0, hits = 0;
      double kept_length = 0., hit_length = 0.;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!RV::is_significant_line(lines[i], t)) continue;
        const double l = CGAL::to_double(lines[i].length);
        ++kept;
        kept_length += l;
        if (truth[i]) { ++hits; hit_length += l; }
      }
      if (m.truth.empty())
        std::printf("%s, %zu, %.5g, %s, %.1f, %.2f, %zu, -, %zu, -, -, -, -, -\n", name.c_str(), m.points.size(), rho,
                    rule.name, t.crease_angle, t.contrast, lines.size(), kept);
      else
        std::printf("%s, %zu, %.5g, %s, %.1f, %.2f, %zu, %zu, %zu, %zu, %.3f, %.3f, %.3f, %.3f\n", name.c_str(),
                    m.points.size(), rho, rule.name, t.crease_angle, t.contrast, lines.size(), feature_count, kept, hits,
                    kept ? double(hits) / kept : 0., feature_count ? double(hits) / feature_count : 0.,
                    kept_length > 0. ? hit_length / kept_length : 0., feature_length > 0. ? hit_length / feature_length : 0.);
    }
    if (each_line) {
      const RV::Line_significance_thresholds t = RV::line_significance_thresholds(lines);
      for (std::size_t i = 0; i < lines.size(); ++i)
        std::printf("# line, %s, %zu, %s, length %.1f rho, crease angle %.1f, contrast %.2f, %s, %s\n", name.c_str(), i,
                    lines[i].type == RV::Feature_type::RIDGE ? "ridge" : "valley", CGAL::to_double(lines[i].length) / rho,
                    RV::crease_angle(lines[i]), CGAL::to_double(lines[i].contrast),
                    m.truth.empty() ? "unlabelled" : (truth[i] ? "feature" : "not a feature"),
                    RV::is_significant_line(lines[i], t) ? "kept" : "dropped");
    }
    if (name.rfind("mesh:", 0) != 0) {
      const RV::Line_significance_thresholds t = RV::line_significance_thresholds(lines);
      std::vector<RV::Feature_line<K> > kept;  // as the program keeps them: joined where dropped lines cut them
      RV::select_significant_lines(lines, t, std::back_inserter(kept), CGAL::Emptyset_iterator());
      enhancement_row(name, "auto", points, kept, rho);
      enhancement_row(name, "auto, adaptive regions", points, kept, rho, true);
      enhancement_row(name, "none", points, lines, rho);
    }
    std::fflush(stdout);
  }
  return 0;
}
