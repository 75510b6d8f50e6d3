// Segmentation quality: CGAL::segment_by_feature_lines() on blurred CAD parts against the
// segmentation of the mesh itself.
//
// For each mesh of CGAL's data set: N area-uniform random samples moved onto the mesh blurred by a
// Gaussian of sigma = B rho (rv3_samples/blurred_surface.h, with its exact normals), then the package's
// pipeline with its defaults: detect_ridge_valley_points(), extract_ridge_valley_lines(),
// segment_by_feature_lines(). The anchor is CGAL::Polygon_mesh_processing::sharp_edges_segmentation() of
// the mesh (dihedral angle above --angle degrees), each sample labelled by the patch of the face
// nearest to the point where it was drawn on the mesh, before blurring (AABB tree): the blurred
// point itself may lie nearer to the opposite face of a part thinner than a few sigma (the walls of
// joint's tube, fandisk's plates), whose samples the blur draws towards the midplane. Mesh patches that hold fewer samples than the package's default
// minimum_patch_size (the samples of a disc of radius 5 rho: N pi (5 rho)^2 / area) are merged,
// smallest first, into the adjacent patch with the longest common edge, the rule the package
// applies to its own patches. Prints, per mesh, the number of patches (ours, the mesh's after and
// before that merge) and the Rand index of the two labellings of the samples.
//
// Usage: bench_segmentation_quality [--meshes fandisk,joint,couplingdown] [--points 20000] [--blur 2]
//                                   [--angle 30] [--seed 1] [--dump PREFIX] [--significance auto|off]
// --significance auto segments by the lines that the automatic significance rule keeps (default: every line).
// --dump writes PREFIX_NAME.xyz (x y z nx ny nz, one sample a line: the program's input) and
// PREFIX_NAME_patches.txt (our patch and the mesh's, one sample a line).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Real_timer.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/segment_by_feature_lines.h>

#include <rv3_samples/blurred_surface.h>
#include <rv3_samples/rand_index.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

struct Mesh_segmentation
{
  std::size_t raw_patches = 0;       // sharp_edges_segmentation()
  std::size_t merged_patches = 0;    // after the minimum-size rule
  std::vector<std::size_t> of_sample;
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t p)
{
  while (parent[p] != p) p = parent[p] = parent[parent[p]];
  return p;
}

// the mesh patches of the samples, those of fewer than `min_samples` samples merged into the adjacent
// patch with the longest common edge (smallest first)
Mesh_segmentation segment_mesh(const Mesh& mesh, double angle, const std::vector<Point>& samples, std::size_t min_samples)
{
  Mesh_segmentation out;
  std::vector<std::size_t> face_patch(num_faces(mesh));
  auto patch_map = CGAL::make_property_map(face_patch);
  std::map<edge_descriptor, bool> sharp;
  auto sharp_map = boost::make_assoc_property_map(sharp);
  out.raw_patches = PMP::sharp_edges_segmentation(mesh, angle, sharp_map, patch_map, CGAL::parameters::first_index(0));
  auto patch_of = [&](face_descriptor f) { return face_patch[std::size_t(f)]; };

  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  std::vector<std::size_t> count(out.raw_patches, 0);
  for (const Point& p : samples) {
    const std::size_t patch = patch_of(tree.closest_point_and_primitive(p).second);
    out.of_sample.push_back(patch);
    ++count[patch];
  }
  std::vector<std::map<std::size_t, double> > common(out.raw_patches);  // common edge length
  for (edge_descriptor e : edges(mesh)) {
    if (is_border(e, mesh)) continue;
    const std::size_t a = patch_of(face(halfedge(e, mesh), mesh)), b = patch_of(face(opposite(halfedge(e, mesh), mesh), mesh));
    if (a == b) continue;
    const double l = PMP::edge_length(e, mesh);
    common[a][b] += l;
    common[b][a] += l;
  }
  std::vector<std::size_t> parent(out.raw_patches), order(out.raw_patches);
  for (std::size_t p = 0; p < out.raw_patches; ++p) parent[p] = order[p] = p;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return count[a] < count[b] || (count[a] == count[b] && a < b); });
  for (std::size_t small : order) {
    if (count[small] >= min_samples) continue;
    std::map<std::size_t, double> by_root;
    for (const auto& c : common[small]) {
      const std::size_t r = find_root(parent, c.first);
      if (r != small) by_root[r] += c.second;
    }
    if (by_root.empty()) continue;
    const auto best = std::max_element(by_root.begin(), by_root.end(),
                                       [](const auto& x, const auto& y) { return x.second < y.second; });
    parent[small] = best->first;
    count[best->first] += count[small];
    for (const auto& c : common[small]) common[best->first][c.first] += c.second;
  }
  std::map<std::size_t, std::size_t> kept;
  for (std::size_t& s : out.of_sample) {
    s = find_root(parent, s);
    kept[s];
  }
  out.merged_patches = kept.size();
  return out;
}

struct Options
{
  std::vector<std::string> meshes{"fandisk", "joint", "couplingdown"};
  std::size_t points = 20000;
  double blur = 2.;
  double angle = 30.;
  unsigned int seed = 1;
  std::string dump;
  bool significance = false;  // --significance auto: the lines kept by the automatic significance rule
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--meshes") {
      o.meshes.clear();
      std::stringstream ss(value);
      for (std::string m; std::getline(ss, m, ',');) o.meshes.push_back(m);
    } else if (key == "--points") o.points = std::size_t(std::stoul(value));
    else if (key == "--blur") o.blur = std::stod(value);
    else if (key == "--angle") o.angle = std::stod(value);
    else if (key == "--seed") o.seed = unsigned(std::stoul(value));
    else if (key == "--dump") o.dump = value;
    else if (key == "--significance") o.significance = value == "auto";
    else { std::fprintf(stderr, "unknown option %s\n", key.c_str()); std::exit(EXIT_FAILURE); }
  }
  return o;
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  std::printf("# mesh, points, blur (rho), angle (deg), lines, patches, mesh patches, mesh patches before merge, "
              "Rand index, seconds (segmentation)\n");
  for (const std::string& name : o.meshes) {
    const std::string file = std::string(RV3_CGAL_DATA_DIR) + "/" + name + ".off";
    const rv3_samples::Reference_mesh reference(file);
    const rv3_samples::Random_blurred_sample sample = rv3_samples::random_blurred_sample(reference, o.points, o.blur, o.seed);
    std::vector<PN> pts;
    std::vector<Point> positions, origins;
    for (std::size_t i = 0; i < sample.points.size(); ++i) {
      const auto& p = sample.points[i];
      const auto& n = sample.normals[i];
      pts.push_back(PN(Point(p[0], p[1], p[2]), Vector(n[0], n[1], n[2])));
      positions.push_back(pts.back().first);
      const auto& o = sample.origins[i];
      origins.push_back(Point(o[0], o[1], o[2]));
    }
    const auto np = RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>());
    std::vector<RV::Feature_point<K> > features;
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(pts, std::back_inserter(features), np);
    std::vector<RV::Feature_line<K> > lines;
    if (o.significance)
      CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines),
                                       RV_np::minimum_line_crease_angle(RV::automatic_threshold)
                                         .minimum_line_contrast(RV::automatic_threshold));
    else
      CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
    // the points by index, so that the patch ids go to a vector
    std::vector<std::size_t> indices(pts.size()), ours(pts.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    CGAL::Real_timer timer;
    timer.start();
    const std::size_t patches = CGAL::segment_by_feature_lines(indices, lines, CGAL::make_property_map(ours),
                                                               RV_np::point_map(CGAL::make_property_map(positions)));
    timer.stop();

    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(file, mesh)) { std::fprintf(stderr, "cannot read %s\n", file.c_str()); return EXIT_FAILURE; }
    const double pi = 3.14159265358979323846, rho = sample.spacing;
    const std::size_t min_samples = std::size_t(std::ceil(double(o.points) * pi * 25. * rho * rho / reference.area()));
    const Mesh_segmentation truth = segment_mesh(mesh, o.angle, origins, min_samples);
    std::printf("%s, %zu, %g, %g, %zu, %zu, %zu, %zu, %.4f, %.2f\n", name.c_str(), pts.size(), o.blur, o.angle,
                lines.size(), patches, truth.merged_patches, truth.raw_patches,
                rv3_samples::rand_index(ours, truth.of_sample), timer.time());
    if (!o.dump.empty()) {
      std::ofstream cloud(o.dump + "_" + name + ".xyz"), patches(o.dump + "_" + name + "_patches.txt");
      cloud.precision(17);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        cloud << pts[i].first << ' ' << pts[i].second << '\n';
        patches << ours[i] << ' ' << truth.of_sample[i] << '\n';
      }
    }
  }
  return EXIT_SUCCESS;
}
