// SPDX-License-Identifier: GPL-3.0-or-later
// tdeform — the volume-preserving deformable tongue driven by three key vertices (section 4.2
// of the paper, eq. 5-16), as an OBJ sequence.
//
// In:  the rest mesh (-m, closed, OFF/OBJ/PLY) and its keys (-k); a trajectory of T1x T1y T2x
//      T2y T3x T3y (mm, EMA frame) per frame: float32 native order from a file or stdin (so
//      `mlpg ... | tdeform ...` works and frames come out as they go in), or an HTK parameter
//      file (--htk, first 6 values of each frame).
// Out: -o DIR: DIR/frame_00000.obj, ... (or --format ply), each written whole; or
//      --raw FILE: N x 3 float32 vertex positions per frame. Memory does not grow with frames.
//
// Registration EMA -> mesh (midsagittal similarity, p' = s R p + t): the reference sensor
// positions (--ref-frame N, default the first frame, or --ref-positions) are matched to the
// keys' rest positions; or --registration FILE; --save-registration writes what was used.
// --fit-keys moves the keys first to the upper-midsagittal vertices nearest the registered
// reference sensors (this speaker's sensor spacing; scale held), --save-keys writes them.
// The key vertices then sit exactly on the registered sensors (z: the keys' rest z, moved by
// the sensors' z from the reference frame's with --dim 9: x y z per sensor), the
// rest of the mesh follows with the least deformation energy, and the volume stays the rest
// volume to 1e-9 (--no-volume: unconstrained, the paper's Fig. 4 comparison). --model smooth
// adds the bending of the displacement to the paper's energy, so that no triangle turns over.
//
// Example:
//   mlpg -H tied/hmmdefs --tree tied/trees --triphones utt.lab | tdeform -m tongue.off -k tongue.keys -o frames
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>

#include "cli/cli.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/raw_float.h"
#include "glossa/mesh/animation.h"
#include "glossa/mesh/key_fitting.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/mesh_check.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;
using namespace glossa::mesh;
using Frame = SensorFrame;

// Frames from a raw stream (as they arrive) or an HTK file (read whole: it is a file).
class FrameSource {
 public:
  FrameSource(const std::string& path, bool htk, int dim) : path_(path), dim_(dim) {
    if (htk) {
      io::ParamFile p = io::read_param_file(path);
      if (p.dim < dim)
        throw Error(path, at_byte(8), "frames have " + std::to_string(p.dim) + " values, " + std::to_string(dim) + " needed");
      for (std::size_t t = 0; t < p.frames(); ++t) htk_.push_back(sensor_frame(p.frame(t), dim));
      rate_ = p.rate_hz();
    } else {
      raw_ = std::make_unique<io::RawFrameReader>(path, dim);
    }
  }
  bool next(Frame& f) {
    if (raw_) {
      float v[9];
      if (!raw_->next(v)) return false;
      f = sensor_frame(v, dim_);
      return true;
    }
    if (htk_.empty()) return false;
    f = htk_.front();
    htk_.pop_front();
    return true;
  }
  double rate() const { return rate_; }

 private:
  std::string path_;
  int dim_;
  std::unique_ptr<io::RawFrameReader> raw_;
  std::deque<Frame> htk_;
  double rate_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path, keys_path, input = "-", out_dir, raw_out, ref_positions, reg_in, reg_out, keys_out;
  std::string mesh_out, format = "obj", model = "paper";
  int ref_frame = 0, subdivide = 0, dim = 6;
  double tension = FrameMesh::kDefaultTension;
  double rate = 200, fps = 0, handle_radius = 0, bending_length = kSmoothBendingLength, band = 3.0,
         stationarity = DeformOptions{}.stationarity_tolerance;
  bool htk = false, no_volume = false, echo = false, report_energy = false, fit_keys = false;
  CLI::App app{
      "The volume-preserving tongue driven by three key vertices: trajectory in, OBJ sequence out.\n"
      "Usage: tdeform -m MESH -k KEYS (-o DIR | --raw FILE) [options] [TRAJECTORY]",
      "tdeform"};
  app.add_option("TRAJECTORY", input, "T1x T1y T2x T2y T3x T3y per frame (--dim 9: T1x T1y T1z ...), float32 ('-' = stdin)")
      ->capture_default_str();
  app.add_option("-m,--mesh", mesh_path, "rest mesh (closed; .off .obj .ply)")->required()->type_name("FILE");
  app.add_option("-k,--keys", keys_path, "key vertices (mrcontour2mesh's keys file)")->required()->type_name("FILE");
  app.add_option("-o,--out", out_dir, "write DIR/frame_%05d.obj (or .ply)")->type_name("DIR");
  app.add_option("--format", format, "-o's mesh format: obj (text, with normals) or ply (binary, float32, with normals)")
      ->capture_default_str()
      ->check(CLI::IsMember({"obj", "ply"}));
  app.add_option("--raw", raw_out, "write vertex positions as float32 (N x 3 per frame; '-' = stdout)")->type_name("FILE");
  app.add_option("--dim", dim, "values per frame: 6 (x y of T1 T2 T3) or 9 (x y z of each: 3-D EMA, the keys follow z)")
      ->capture_default_str()
      ->check(CLI::IsMember({6, 9}));
  app.add_flag("--htk", htk, "the trajectory is an HTK parameter file (its first --dim values per frame)");
  app.add_option("--rate", rate, "input frame rate, Hz (an HTK file gives its own)")->capture_default_str()->check(CLI::Range(0.001, 1e6));
  app.add_option("--fps", fps, "output frame rate (0 = the input's); frames interpolated linearly")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--ref-frame", ref_frame, "frame whose sensors map onto the keys' rest positions")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  app.add_option("--ref-positions", ref_positions,
                 "reference sensor positions instead: \"T1x T1y T2x T2y T3x T3y\" (mm; --dim 9: x y z each)");
  auto* fit = app.add_flag("--fit-keys", fit_keys, "move the keys to the upper-midline vertices nearest the registered reference sensors");
  app.add_option("--registration", reg_in, "use this registration (scale angle_degrees tx ty)")->type_name("FILE")->excludes(fit);
  app.add_option("--save-registration", reg_out, "write the registration used")->type_name("FILE");
  app.add_option("--band", band, "--fit-keys: half-width of the midsagittal band for key vertices, mm")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--save-keys", keys_out, "write the keys used (after --fit-keys)")->type_name("FILE");
  app.add_option("--stationarity", stationarity, "Newton stops when the volume gradient moves less than this (relative)")
      ->capture_default_str()
      ->check(CLI::Range(1e-14, 1e-2));
  app.add_option("--model", model,
                 "paper: the paper's energy (eq. 10-11); smooth: the bending of the displacement too, so that a key spreads its "
                 "strain over --bending-length mm of tongue and no triangle turns over")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "smooth"}));
  auto* radius_opt = app.add_option("--handle-radius", handle_radius,
                                    "each key carries the surface within R mm of it along the surface: paper, rigidly translated; "
                                    "smooth, as a stiffer piece of surface (0 = the key vertex alone) (default: paper 0, "
                                    "smooth " +
                                        std::to_string(static_cast<int>(kSmoothHandleRadius)) + ")")
                         ->check(CLI::Range(0.0, 1000.0))
                         ->type_name("R");
  auto* bending_opt =
      app.add_option("--bending-length", bending_length, "--model smooth: the length, mm, over which a key spreads its strain")
          ->capture_default_str()
          ->check(CLI::Range(0.1, 1000.0))
          ->type_name("L");
  app.add_flag("--no-volume", no_volume, "no volume constraint (the paper's Fig. 4 comparison)");
  app.add_option("--subdivide", subdivide, "write each frame subdivided N times (modified butterfly: the deformed vertices stay)")
      ->capture_default_str()
      ->check(CLI::Range(0, 3))
      ->type_name("N");
  app.add_option("--tension", tension, "--subdivide: each new vertex's move from its edge's midpoint, scaled (1 = the published scheme)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0))
      ->type_name("T");
  app.add_option("--save-mesh", mesh_out, "write the rest mesh as the frames are written (OBJ with normals, after --subdivide)")
      ->type_name("FILE");
  app.add_flag("--energy", report_energy, "compute the deformation energy of every frame for the summary");
  app.add_flag("-A", echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&]() -> int {
    if (echo) cli::echo_command_line(argc, argv);
    if (out_dir.empty() == raw_out.empty()) throw CLI::ValidationError("-o/--raw", "give -o DIR or --raw FILE");
    const auto started = std::chrono::steady_clock::now();
    Mesh m = read_mesh(mesh_path);
    check_closed_mesh(m, mesh_path);
    const MeshArrays rest = to_arrays(m);
    KeyVertices keys = read_keys(keys_path, rest.vertices.size());
    DeformOptions opt;
    try {
      opt = model_options(model, radius_opt->count() ? std::optional(handle_radius) : std::nullopt,
                          bending_opt->count() ? std::optional(bending_length) : std::nullopt);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--model", e.what());
    }
    opt.preserve_volume = !no_volume;
    opt.report_energy = report_energy;
    opt.stationarity_tolerance = stationarity;
    std::optional<TongueAnimator> animator;
    auto make_animator = [&] {
      try {
        animator.emplace(rest, keys, Registration{}, opt);
      } catch (const Error& e) {
        throw Error(mesh_path, "", e.what());
      }
    };
    if (!fit_keys) make_animator();  // a bad mesh is reported before any input is waited for
    SensorFrame reference{};

    FrameSource src(input, htk, dim);
    if (htk) rate = src.rate();
    std::deque<Frame> pending;  // frames read before the reference frame is known
    std::optional<Registration> reg;
    if (!reg_in.empty()) reg = read_registration(reg_in);
    bool have_reference = false;
    if (!ref_positions.empty()) {
      auto tok = split_blanks(ref_positions);
      if (static_cast<int>(tok.size()) != dim)
        throw CLI::ValidationError("--ref-positions", "expected " + std::to_string(dim) + " numbers");
      std::vector<double> v;
      for (const auto& t : tok) {
        auto x = parse_double(t);
        if (!x) throw CLI::ValidationError("--ref-positions", "expected numbers");
        v.push_back(*x);
      }
      reference = sensor_frame(v.data(), dim);
      have_reference = true;
      if (!reg) reg = registration_to_keys(reference, rest, keys);
    }
    // The reference frame gives the registration, or with --registration and --dim 9 the z
    // the keys' rest z stand for.
    if (!reg || (dim == 9 && !have_reference)) {
      Frame f;
      while (static_cast<int>(pending.size()) <= ref_frame && src.next(f)) pending.push_back(f);
      if (static_cast<int>(pending.size()) <= ref_frame)
        throw Error(
            input, "",
            "the trajectory has " + std::to_string(pending.size()) + " frames; --ref-frame " + std::to_string(ref_frame) + " is beyond it");
      const Frame& r = pending[static_cast<std::size_t>(ref_frame)];
      if (reg) {
        std::copy(r.begin() + 6, r.end(), reference.begin() + 6);
      } else {
        reference = r;
        reg = registration_to_keys(reference, rest, keys);
      }
    }
    if (fit_keys) {
      try {
        const FittedKeys fitted = fit_keys_to_sensors(m, keys, sensor_xy(reference), band);
        keys = fitted.keys;
        reg = fitted.registration;
      } catch (const Error& e) {
        throw Error(mesh_path, "", std::string("--fit-keys: ") + e.what());
      }
      make_animator();
    }
    animator->set_registration(*reg);
    if (dim == 9) animator->set_lateral_reference({reference[6], reference[7], reference[8]});
    if (opt.handle_radius > 0) {
      const auto patches = animator->deformer().handles();
      const double disk = M_PI * opt.handle_radius * opt.handle_radius;
      std::fprintf(stderr, "tdeform: handle patches (radius %g mm of surface, disk %.1f mm^2):", opt.handle_radius, disk);
      for (int k = 0; k < 3; ++k)
        std::fprintf(stderr, " T%d %d vertices %.1f mm^2%s", k + 1, patches[k].vertices, patches[k].area, k < 2 ? "," : "\n");
      // a patch is resolved to about half a vertex's share of the surface: warn when the mesh is too coarse for it
      for (int k = 0; k < 3; ++k)
        if (std::abs(patches[k].area - disk) > 0.2 * disk)
          std::fprintf(stderr,
                       "tdeform: warning: T%d's patch covers %.1f mm^2 of the %.1f asked: the mesh is too coarse for --handle-radius "
                       "%g\n",
                       k + 1, patches[k].area, disk, opt.handle_radius);
    }
    if (!keys_out.empty()) write_keys(keys_out, keys);
    if (!reg_out.empty()) write_registration(reg_out, *reg);
    const ShownMesh shown{subdivide, tension};
    if (!mesh_out.empty()) {
      FrameMesh rest_shown(rest.vertices.size(), rest.faces, subdivide, tension);
      std::vector<Point3> vertices, normals;
      rest_shown.shape(rest.vertices, vertices, &normals);
      write_file(mesh_out, format_obj(vertices, normals, rest_shown.faces()));
    }
    std::unique_ptr<FrameWriter> writer;
    if (raw_out.empty())
      writer = std::make_unique<MeshSequenceWriter>(out_dir, rest.vertices.size(), rest.faces, shown,
                                                    format == "ply" ? MeshSequenceWriter::Format::ply : MeshSequenceWriter::Format::obj);
    else
      writer = std::make_unique<RawSequenceWriter>(raw_out, rest.vertices.size(), rest.faces, shown);

    FrameResampler resampler(rate, fps);
    std::vector<SensorFrame> due;
    auto pull = [&](Frame& f) {
      if (!pending.empty()) {
        f = pending.front();
        pending.pop_front();
        return true;
      }
      return src.next(f);
    };
    for (Frame f; pull(f);) {
      resampler.push(f, due);
      for (const SensorFrame& s : due) {
        try {
          writer->write(animator->deform(s));
        } catch (const Error& e) {
          throw Error(input, "", e.what());
        }
      }
    }
    writer->finish();
    const AnimationStats& st = animator->stats();
    const long long written = writer->frames();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(
        stderr,
        "tdeform: %lld frames in, %lld out, %.2f s (%.0f frames/s), max volume error %.2e, max key miss %.1e mm, mean energy %s, "
        "%.1f Newton steps (%.2f by the cubic) and %.2f solves a frame (%.0f%% of the time%s)%s\n",
        resampler.frames_in(), written, secs, static_cast<double>(written) / std::max(secs, 1e-9), st.max_volume_error, st.max_key_miss,
        report_energy && written ? std::to_string(st.energy_sum / static_cast<double>(written)).c_str() : "(--energy)",
        written ? static_cast<double>(st.newton_steps) / static_cast<double>(written) : 0.0,
        written ? static_cast<double>(st.cubic_steps) / static_cast<double>(written) : 0.0,
        written ? static_cast<double>(st.solves) / static_cast<double>(written) : 0.0, 100 * st.solve_seconds / std::max(secs, 1e-9),
        st.solves
            ? ("; alone " + std::to_string(std::lround(static_cast<double>(written) / std::max(st.solve_seconds, 1e-9))) + " frames/s")
                  .c_str()
            : "",
        no_volume ? " (no volume constraint)" : "");
    return 0;
  });
}
