// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/animation.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>

#include "glossa/io/byte_order.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

Registration registration_to_keys(const SensorFrame& reference, const MeshArrays& rest, const KeyVertices& keys) {
  std::array<std::array<double, 2>, 3> key_xy{};
  for (int k = 0; k < 3; ++k) key_xy[k] = {rest.vertices.at(keys.index[k])[0], rest.vertices.at(keys.index[k])[1]};
  return estimate_registration(sensor_xy(reference), key_xy);
}

FrameResampler::FrameResampler(double in_rate, double out_rate) : in_rate_(in_rate), out_rate_(out_rate > 0 ? out_rate : in_rate) {
  if (!(in_rate > 0) || !std::isfinite(in_rate) || !std::isfinite(out_rate))
    throw Error("frame rates must be positive, got " + std::to_string(in_rate) + " and " + std::to_string(out_rate));
}

void FrameResampler::push(const SensorFrame& cur, std::vector<SensorFrame>& out) {
  out.clear();
  const long long index = in_++;
  if (index == 0) prev_ = cur;
  const double t_cur = static_cast<double>(index) / in_rate_;
  const double t_prev = static_cast<double>(index - 1) / in_rate_;
  for (;;) {
    const double t_out = static_cast<double>(out_) / out_rate_;
    if (t_out > t_cur + 1e-12) break;
    SensorFrame f = cur;
    if (index > 0 && t_out < t_cur) {
      const double a = (t_out - t_prev) * in_rate_;
      for (std::size_t j = 0; j < f.size(); ++j) f[j] = prev_[j] + a * (cur[j] - prev_[j]);
    }
    out.push_back(f);
    ++out_;
  }
  prev_ = cur;
}

TongueAnimator::TongueAnimator(const MeshArrays& rest, const KeyVertices& keys, const Registration& registration,
                               const DeformOptions& options)
    : deformer_(rest.vertices, rest.faces, keys.index, options), registration_(registration), key_index_(keys.index) {
  for (int k = 0; k < 3; ++k) rest_keys_[k] = rest.vertices.at(keys.index[k]);
}

std::array<Point3, 3> TongueAnimator::key_targets(const SensorFrame& f) const {
  std::array<Point3, 3> targets{};
  for (int k = 0; k < 3; ++k) {
    const auto xy = registration_.apply(f[2 * k], f[2 * k + 1]);
    const double z = lateral_reference_ ? rest_keys_[k][2] + registration_.scale * (f[6 + k] - (*lateral_reference_)[k]) : rest_keys_[k][2];
    targets[k] = {xy[0], xy[1], z};
  }
  return targets;
}

void TongueAnimator::restart() {
  deformer_.restart();
  stats_ = {};
}

const std::vector<Point3>& TongueAnimator::deform(const SensorFrame& sensors) {
  for (double v : sensors)
    if (!std::isfinite(v)) throw Error("sensor frame " + std::to_string(stats_.frames) + " holds a value that is not a number");
  const std::array<Point3, 3> targets = key_targets(sensors);
  report_ = deformer_.deform(targets, vertices_);
  for (int k = 0; k < 3; ++k) {
    const Point3& p = vertices_[key_index_[k]];
    stats_.max_key_miss = std::max(stats_.max_key_miss, std::hypot(p[0] - targets[k][0], p[1] - targets[k][1], p[2] - targets[k][2]));
  }
  const double v0 = deformer_.rest_volume();
  stats_.max_volume_error = std::max(stats_.max_volume_error, std::abs(report_.volume - v0) / v0);
  stats_.energy_sum += report_.energy;
  stats_.newton_steps += report_.newton_steps;
  stats_.cubic_steps += report_.cubic_steps;
  stats_.solves += report_.solves;
  stats_.solve_seconds += report_.solve_seconds;
  ++stats_.frames;
  return vertices_;
}

MeshSequenceWriter::MeshSequenceWriter(std::string dir, std::size_t vertices, const std::vector<std::array<int, 3>>& faces,
                                       const ShownMesh& shown, Format format)
    : dir_(std::move(dir)), format_(format), mesh_(vertices, faces, shown.subdivide, shown.tension) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw Error(dir_, "", "cannot create the directory: " + ec.message());
}

std::string MeshSequenceWriter::path_of(long long k) const {
  char name[40];
  std::snprintf(name, sizeof name, "frame_%05lld.%s", k, format_ == Format::obj ? "obj" : "ply");
  return (std::filesystem::path(dir_) / name).string();
}

void MeshSequenceWriter::write(const std::vector<Point3>& coarse) {
  mesh_.shape(coarse, vertices_, &normals_);
  write_file(path_of(written_),
             format_ == Format::obj ? format_obj(vertices_, normals_, mesh_.faces()) : format_ply(vertices_, normals_, mesh_.faces()));
  ++written_;
}

struct RawSequenceWriter::Impl {
  AtomicFile file;
  std::optional<FrameMesh> mesh;  // only when subdividing
  std::vector<Point3> vertices;
  std::vector<float> frame;
  bool live = false;  // a pipe or a terminal: each frame goes out when it is done
};

RawSequenceWriter::RawSequenceWriter(const std::string& path, std::size_t vertices, const std::vector<std::array<int, 3>>& faces,
                                     const ShownMesh& shown)
    : impl_(new Impl{AtomicFile(path), std::nullopt, {}, {}, false}) {
  if (shown.subdivide > 0) impl_->mesh.emplace(vertices, faces, shown.subdivide, shown.tension);
  struct stat st {};
  impl_->live = fstat(fileno(impl_->file.stream()), &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode) || S_ISSOCK(st.st_mode));
}

RawSequenceWriter::~RawSequenceWriter() = default;

void RawSequenceWriter::write(const std::vector<Point3>& coarse) {
  const std::vector<Point3>* v = &coarse;
  if (impl_->mesh) {
    impl_->mesh->shape(coarse, impl_->vertices, nullptr);  // raw frames carry no normals
    v = &impl_->vertices;
  }
  impl_->frame.resize(3 * v->size());
  for (std::size_t i = 0; i < v->size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) impl_->frame[3 * i + c] = static_cast<float>((*v)[i][c]);
  impl_->file.write(impl_->frame.data(), impl_->frame.size() * sizeof(float));
  if (impl_->live) std::fflush(impl_->file.stream());
  ++written_;
}

void RawSequenceWriter::finish() { impl_->file.commit(); }

std::string format_ply(const std::vector<Point3>& vertices, const std::vector<Point3>& normals,
                       const std::vector<std::array<int, 3>>& faces) {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
  const bool with_normals = normals.size() == vertices.size();
  if (with_normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const bool swap = io::native_order() != io::ByteOrder::little;
  auto put = [&](const void* p, std::size_t n) {
    char b[4];
    std::memcpy(b, p, n);
    if (swap && n == 4) {
      std::swap(b[0], b[3]);
      std::swap(b[1], b[2]);
    }
    out.append(b, n);
  };
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    for (double c : vertices[i]) {
      const float f = static_cast<float>(c);
      put(&f, 4);
    }
    if (with_normals)
      for (double c : normals[i]) {
        const float f = static_cast<float>(c);
        put(&f, 4);
      }
  }
  for (const auto& f : faces) {
    const unsigned char three = 3;
    put(&three, 1);
    for (int v : f) put(&v, 4);
  }
  return out;
}

}  // namespace glossa::mesh
