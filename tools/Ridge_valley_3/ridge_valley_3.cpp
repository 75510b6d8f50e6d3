// ridge_valley_3: the package's steps and the whole pipeline on files (see `ridge_valley_3 --help`).
// Exit codes: 0 success, 1 processing failure, 2 bad command line or parameter, 3 unreadable or
// malformed input, 4 an output cannot be written. Outputs are written through temporary files.

#include <rv3_samples/blurred_mesh_sample.h>
#include <rv3_samples/blurred_surface.h>
#include <rv3_tool/free_memory.h>
#include <rv3_tool/options.h>
#include <rv3_tool/outputs.h>
#include <rv3_tool/pictures.h>
#include <rv3_tool/pipeline.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace {

using namespace rv3_tool;

class Run
{
public:
  explicit Run(const Options& o) : o_(o), pipeline_(o, json_)
  {
    namespace fs = std::filesystem;
    name_ = !o.name.empty() ? o.name : fs::path(o.input).stem().string();
    std::error_code ec;
    fs::create_directories(o.output_dir, ec);
    if (ec || !fs::is_directory(o.output_dir))
      throw Output_error("cannot create the output directory '" + o.output_dir + "'");
    json_.value("program", "ridge_valley_3");
    json_.value("step", step_name());
  }

  void execute()
  {
    if (o_.step == Step::SAMPLE) return sample();
    Results r;
    CGAL::Real_timer read_timer;
    read_timer.start();
    read_point_cloud(o_.input, r.input);
    read_timer.stop();
    read_seconds_ = read_timer.time();
    pipeline_.prepare(r);
    return_free_memory();
    if (o_.step == Step::CURVATURE) {
      pipeline_.curvature(r);
    } else {
      pipeline_.detect(r);
      return_free_memory();
      if (wanted("features")) timed([&] { write_feature_points(output("_features.ply"), o_, r); });
    }
    if (wanted("points")) timed([&] { write_annotated_cloud(output("_points.ply"), o_, r); });
    // without pictures, what only the pictures read later is freed once written: the per-point
    // records now, the input cloud after its last step, so that they do not add to the peaks of the
    // lines, the segmentation and the enhancement
    if (!o_.render) release_point_records(r);
    return_free_memory();
    const bool lines = o_.step == Step::LINES || o_.step == Step::ENHANCE || o_.step == Step::ALL || o_.step == Step::SEGMENT;
    if (lines) {
      pipeline_.lines(r);
      if (wanted("lines")) timed([&] {
        write_polylines(output("_lines.polylines.txt"), o_, r);
        write_lines_ply(output("_lines.ply"), o_, r);
      });
      if (wanted("augmented"))
        timed([&] { write_flagged_cloud(output("_augmented.ply"), o_, o_.twofold_normals ? r.twofold : r.augmented); });
      r.twofold = Point_set();  // only written: no second copy of the cloud through the later steps
      return_free_memory();
    }
    // without pictures the augmented cloud is not held through the segmentation: the enhancement
    // builds it again from the input and the lines (the same cloud)
    const bool rebuild_augmented = !o_.render && o_.step == Step::ALL;
    if (rebuild_augmented) {
      r.augmented = Point_set();
      return_free_memory();
    }
    if (o_.step == Step::SEGMENT || o_.step == Step::ALL) {
      pipeline_.segment(r);
      if (wanted("segments")) timed([&] { write_segments(output("_segments.ply"), o_, r); });
    }
    if (o_.step == Step::ENHANCE || o_.step == Step::ALL) {
      if (!o_.render) {  // the enhancement reads r.augmented
        if (rebuild_augmented) pipeline_.augment(r);
        r.input = Point_set();
        std::vector<std::size_t>().swap(r.patch);
      }
      return_free_memory();
      pipeline_.enhance(r);
      if (r.has_enhanced && wanted("enhanced")) timed([&] { write_flagged_cloud(output("_enhanced.ply"), o_, r.enhanced_cloud()); });
    }
    if (o_.render) render(r);
    finish();
  }

private:
  static void release_point_records(Results& r)
  {
    std::vector<Point_curvature_values>().swap(r.curvature);
    std::vector<RV::Fit_status>().swap(r.status);
    std::vector<double>().swap(r.epd);
  }

  void sample()
  {
    Progress_bar bar("sampling the mesh", o_.quiet);
    Mesh_sample s;
    try {
      s = sample_mesh();
    } catch (const std::runtime_error& e) {
      throw Input_error(e.what());
    }
    json_.value("sample_seconds", bar.finish());
    Point_set points;
    points.add_normal_map();
    CGAL::Random random(o_.seed + 1);
    // Box-Muller: Gaussian noise of o_.noise spacings per coordinate (a scanner's range noise)
    auto gaussian = [&]() {
      const double u = 1. - random.get_double(), v = random.get_double();
      return std::sqrt(-2. * std::log(u)) * std::cos(2. * CGAL_PI * v);
    };
    const double sigma = o_.noise * s.spacing;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const double dx = sigma > 0. ? sigma * gaussian() : 0., dy = sigma > 0. ? sigma * gaussian() : 0.,
                   dz = sigma > 0. ? sigma * gaussian() : 0.;
      points.insert(Point(s.points[i][0] + dx, s.points[i][1] + dy, s.points[i][2] + dz),
                    Vector(s.normals[i][0], s.normals[i][1], s.normals[i][2]));
    }
    if (sigma > 0.) points.remove_normal_map();  // as from a scanner: the pipeline estimates them
    const std::string file = output(o_.noise > 0. ? "_noisy.ply" : o_.blur > 0. ? "_blurred.ply" : "_sample.ply");
    write_point_cloud(file, o_.input, points, o_.ascii);
    json_.begin("sample");
    json_.value("points", points.size());
    json_.value("spacing", s.spacing);
    json_.value("sampling", o_.sampling);
    if (o_.sampling == "scans") json_.value("scan_gap_spacings", o_.scan_gap);
    json_.value("left_out", s.left_out);
    json_.value("blur_spacings", o_.blur);
    json_.value("noise_spacings", o_.noise);
    json_.value("seed", o_.seed);
    json_.end();
    pipeline_.say() << points.size() << " points sampled (" << o_.sampling << ") on " << o_.input << " (spacing " << s.spacing
                    << (o_.blur > 0. ? ", edges blurred over " : "");
    if (o_.blur > 0.) pipeline_.say() << o_.blur << " spacings";
    if (o_.noise > 0.) pipeline_.say() << ", Gaussian noise of " << o_.noise << " spacings";
    pipeline_.say() << ")\n";
    if (s.left_out > 0)
      pipeline_.say() << s.left_out << " samples of parts thinner than the blur left out (no blurred surface there)\n";
    finish();
  }

  struct Mesh_sample
  {
    std::vector<rv3_samples::Vec3> points, normals;
    double spacing = 0.;
    std::size_t left_out = 0;  // random and scan samples of parts thinner than the blur
  };

  /// the samples of --sampling: blue noise with jet normals (sample_blurred_mesh()), or area-uniform
  /// random / scan lines moved onto the Gaussian blur of standard deviation --blur / 2 spacings, with
  /// the exact normals of the blurred surface (blurred_surface.h)
  Mesh_sample sample_mesh() const
  {
    Mesh_sample out;
    if (o_.sampling == "even") {
      rv3_samples::Blurred_sample s = rv3_samples::sample_blurred_mesh(o_.input, o_.sample_points, o_.blur, o_.seed);
      out.points = std::move(s.points);
      out.normals = std::move(s.normals);
      out.spacing = s.spacing;
      return out;
    }
    const rv3_samples::Reference_mesh mesh(o_.input);
    const double sigma = 0.5 * o_.blur;
    rv3_samples::Random_blurred_sample s =
      o_.sampling == "random" ? rv3_samples::random_blurred_sample(mesh, o_.sample_points, sigma, o_.seed)
                              : rv3_samples::scan_line_blurred_sample(mesh, o_.sample_points, o_.scan_gap, sigma, o_.seed);
    out.points = std::move(s.points);
    out.normals = std::move(s.normals);
    out.spacing = s.spacing;
    out.left_out = s.left_out;
    return out;
  }

  void render(const Results& r)
  {
    Progress_bar bar("pictures", o_.quiet);
    Pictures pictures(o_, r);
    pictures.save(pictures.mean_curvature(), output("_mean_curvature.png"));
    if (!r.epd.empty()) {
      const double tau = o_.epd_threshold.set ? o_.epd_threshold.resolve(r.rho) : r.rho;
      pictures.save(pictures.epd(tau), output("_epd.png"));
    }
    if (o_.step != Step::CURVATURE && o_.step != Step::DETECT) pictures.save(pictures.lines(), output("_lines.png"));
    if (r.has_enhanced) pictures.save(pictures.before_after(), output("_before_after.png"));
    if (!r.patch.empty()) pictures.save(pictures.segments(), output("_segments.png"));
    json_.value("render_seconds", bar.finish());
  }

  /// runs `write` (the writing of outputs other than pictures) and adds its time to the I/O record
  template <typename Write>
  void timed(Write&& write)
  {
    CGAL::Real_timer timer;
    timer.start();
    write();
    timer.stop();
    write_seconds_ += timer.time();
  }

  /// the summary's "io": the input read and the outputs other than pictures written, bytes, seconds and
  /// MB/s (10^6 bytes; the summary itself not counted)
  void record_io()
  {
    namespace fs = std::filesystem;
    std::error_code input_error;
    const std::uintmax_t input_size = fs::file_size(o_.input, input_error);
    const double read_bytes = input_error ? 0. : double(input_size);
    double written = 0.;
    for (const std::string& f : outputs_)
      if (fs::path(f).extension() != ".png") {
        std::error_code ec;
        const std::uintmax_t size = fs::file_size(f, ec);
        if (!ec) written += double(size);
      }
    json_.begin("io");
    json_.value("read_bytes", read_bytes);
    json_.value("read_seconds", read_seconds_);
    json_.value("read_MB_per_s", read_seconds_ > 0. ? read_bytes / read_seconds_ / 1e6 : 0.);
    json_.value("written_bytes", written);
    json_.value("write_seconds", write_seconds_);
    json_.value("write_MB_per_s", write_seconds_ > 0. ? written / write_seconds_ / 1e6 : 0.);
    json_.end();
  }

  void finish()
  {
    pipeline_.record_timings();
    if (o_.step != Step::SAMPLE) record_io();
    json_.value("outputs", outputs_);
    const std::string summary = path("_summary.json");
    write_text_atomically(summary, o_.input, json_.str());
    pipeline_.say() << "outputs in " << o_.output_dir << ":";
    for (const std::string& f : outputs_) pipeline_.say() << " " << std::filesystem::path(f).filename().string();
    pipeline_.say() << " " << std::filesystem::path(summary).filename().string() << "\n";
  }

  std::string path(const std::string& suffix) const
  {
    return (std::filesystem::path(o_.output_dir) / (name_ + suffix)).string();
  }

  /// whether --outputs asks for the file `name` (no --outputs: every file)
  bool wanted(const char* name) const
  {
    return o_.outputs.empty() || std::find(o_.outputs.begin(), o_.outputs.end(), name) != o_.outputs.end();
  }

  /// the path of an output, recorded for the summary
  std::string output(const std::string& suffix)
  {
    outputs_.push_back(path(suffix));
    return outputs_.back();
  }

  const char* step_name() const
  {
    switch (o_.step) {
      case Step::CURVATURE: return "curvature";
      case Step::DETECT: return "detect";
      case Step::LINES: return "lines";
      case Step::ENHANCE: return "enhance";
      case Step::SAMPLE: return "sample";
      case Step::SEGMENT: return "segment";
      default: return "all";
    }
  }

  const Options& o_;
  Json_writer json_;
  Pipeline pipeline_;
  std::string name_;
  std::vector<std::string> outputs_;
  double read_seconds_ = 0., write_seconds_ = 0.;  // the input's reading, the outputs' writing (pictures apart)
};

int fail(int code, const std::string& message)
{
  std::cerr << "ridge_valley_3: error: " << message << std::endl;
  return code;
}

} // namespace

int main(int argc, char** argv)
{
  restart_with_huge_pages(argv);
  map_large_blocks();
  Options o;
  bool help = false, version = false;
  try {
    o = parse_options(argc, argv, help, version);
  } catch (const Usage_error& e) {
    std::cerr << "ridge_valley_3: error: " << e.what() << "\n(see ridge_valley_3 --help)" << std::endl;
    return 2;
  }
  if (help) { std::cout << usage_text(); return 0; }
  if (version) { std::cout << "ridge_valley_3 " << RV3_VERSION << std::endl; return 0; }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
#endif
  try {
    Run run(o);
    run.execute();
  } catch (const Usage_error& e) {
    return fail(2, e.what());
  } catch (const std::invalid_argument& e) {  // the package's precondition checks
    return fail(2, std::string("invalid parameter: ") + e.what());
  } catch (const Input_error& e) {
    return fail(3, e.what());
  } catch (const Output_error& e) {
    return fail(4, e.what());
  } catch (const Processing_error& e) {
    return fail(1, e.what());
  } catch (const std::bad_alloc&) {
    return fail(1, "out of memory");
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 0;
}
