// SPDX-License-Identifier: GPL-3.0-or-later
// The deformable tongue: meshes and keys, the loft from MR contours (mrcontour2mesh), the
// volume-preserving deformation of a frame or a whole trajectory (tdeform), mesh sequences.
#include <cmath>
#include <mutex>
#include "bindings.h"

#include "glossa/mesh/animation.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/mesh_arrays.h"
#include "glossa/mesh/mesh_check.h"
#include "glossa/mesh/tongue_mesh.h"
#include "glossa/util/error.h"

namespace glossa::python {

namespace {

py::array_t<int> faces_array(const std::vector<std::array<int, 3>>& f) {
  py::array_t<int> out({static_cast<py::ssize_t>(f.size()), static_cast<py::ssize_t>(3)});
  int* d = out.mutable_data();
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) d[3 * i + c] = f[i][c];
  return out;
}

std::vector<std::array<int, 3>> array_to_faces(const py::array_t<int, py::array::c_style | py::array::forcecast>& a, std::size_t vertices) {
  check_shape(a, {-1, 3}, "faces");
  std::vector<std::array<int, 3>> f(static_cast<std::size_t>(a.shape(0)));
  const int* d = a.data();
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
    for (int v : f[i])
      if (v < 0 || static_cast<std::size_t>(v) >= vertices)
        throw py::value_error("faces: row " + std::to_string(i) + " names vertex " + std::to_string(v) + " of " + std::to_string(vertices));
  }
  return f;
}

mesh::SensorFrame sensor_row(const double* d, std::size_t dim) { return mesh::sensor_frame(d, static_cast<int>(dim)); }

// A deformer with its mesh and keys, as tdeform reads them or from arrays. Every call holds the
// object's lock with the GIL released: one object's calls run one after the other (each frame
// starts from the one before), different objects' calls in parallel.
class PyTongue {
 public:
  PyTongue(mesh::MeshArrays rest, const std::string& name, mesh::KeyVertices keys, const mesh::DeformOptions& o)
      : rest_(std::move(rest)), keys_(keys), options_(o) {
    try {
      animator_.emplace(rest_, keys_, mesh::Registration{}, o);
    } catch (const Error& e) {
      throw Error(name, "", e.what());
    }
  }

  py::array_t<double> deform(const Doubles& targets) {
    check_shape(targets, {3, 3}, "targets");
    std::array<mesh::Point3, 3> t{};
    for (int k = 0; k < 3; ++k) {
      t[k] = {targets.at(k, 0), targets.at(k, 1), targets.at(k, 2)};
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(t[k][c]))
          throw py::value_error("targets: row " + std::to_string(k) + ", column " + std::to_string(c) + " is not a finite number");
    }
    std::vector<mesh::Point3> out;
    {
      py::gil_scoped_release free;
      std::lock_guard<std::mutex> hold(mutex_);
      report_ = animator_->deformer().deform(t, out);
    }
    return points_to_array(out);
  }

  py::array_t<double> animate(const Doubles& trajectory, const std::optional<std::array<double, 4>>& registration, int ref_frame,
                              double rate, double fps) {
    const std::size_t dim = trajectory.ndim() == 2 ? static_cast<std::size_t>(trajectory.shape(1)) : 0;
    check_shape(trajectory, {-1, dim == 9 ? 9 : 6}, "trajectory");
    if (!(rate > 0) || !std::isfinite(rate)) throw py::value_error("rate: the trajectory's frames per second must be positive");
    if (!(fps >= 0) || !std::isfinite(fps)) throw py::value_error("fps: frames per second out must be positive (or 0: rate)");
    const auto T = static_cast<std::size_t>(trajectory.shape(0));
    const py::ssize_t N = static_cast<py::ssize_t>(rest_.vertices.size());
    if (T == 0) return py::array_t<double>({py::ssize_t{0}, N, py::ssize_t{3}});
    if (ref_frame < 0 || static_cast<std::size_t>(ref_frame) >= T)
      throw py::value_error("ref_frame " + std::to_string(ref_frame) + " is not a frame of the " + std::to_string(T) + " given");
    const double* d = trajectory.data();
    for (std::size_t i = 0; i < T * dim; ++i)
      if (!std::isfinite(d[i]))
        throw py::value_error("trajectory: frame " + std::to_string(i / dim) + ", column " + std::to_string(i % dim) + " is " +
                              std::to_string(d[i]) + ", not a finite number");
    mesh::Registration reg;
    if (registration) {
      const auto& r = *registration;
      if (!(r[0] > 0) || !std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2]) || !std::isfinite(r[3]))
        throw py::value_error("registration: (scale > 0, angle_degrees, tx, ty), finite numbers");
      reg = {r[0], r[1] * 3.14159265358979323846 / 180.0, r[2], r[3]};
    } else {
      reg = mesh::registration_to_keys(sensor_row(d + dim * static_cast<std::size_t>(ref_frame), dim), rest_, keys_);
    }
    std::vector<double> frames;
    std::size_t count = 0;
    {
      py::gil_scoped_release free;
      std::lock_guard<std::mutex> hold(mutex_);
      registration_ = reg;
      animator_->restart();  // the same frames whatever this object deformed before
      animator_->set_registration(reg);
      if (dim == 9) {
        const mesh::SensorFrame r = sensor_row(d + dim * static_cast<std::size_t>(ref_frame), dim);
        animator_->set_lateral_reference({r[6], r[7], r[8]});
      }
      mesh::FrameResampler resampler(rate, fps);
      std::vector<mesh::SensorFrame> due;
      for (std::size_t t = 0; t < T; ++t) {
        resampler.push(sensor_row(d + dim * t, dim), due);
        for (const auto& s : due) {
          const auto& v = animator_->deform(s);
          for (const auto& p : v) frames.insert(frames.end(), p.begin(), p.end());
          ++count;
        }
      }
    }
    return to_array(frames, {static_cast<py::ssize_t>(count), N, 3});
  }

  // What is read while another thread may be deforming: under the lock.
  template <typename F>
  auto locked(F f) const {
    py::gil_scoped_release free;
    std::lock_guard<std::mutex> hold(mutex_);
    return f();
  }

  const mesh::MeshArrays rest_;
  const mesh::KeyVertices keys_;
  const mesh::DeformOptions options_;
  std::optional<mesh::TongueAnimator> animator_;
  mesh::FrameReport report_;
  mesh::Registration registration_;
  mutable std::mutex mutex_;
};

// A closed mesh from a file or from arrays, checked as tdeform checks it.
mesh::MeshArrays mesh_of(const py::object& m, std::string& name) {
  if (is_path(m)) {
    name = fspath(m);
    mesh::MeshArrays a = mesh::read_mesh_arrays(name);
    mesh::check_closed_mesh(a, name);
    return a;
  }
  name = "mesh";
  if (!py::isinstance<py::tuple>(m) || py::len(m) != 2) throw py::type_error("mesh: a mesh file's path or (vertices (N, 3), faces (M, 3))");
  const py::tuple t = py::reinterpret_borrow<py::tuple>(m);
  mesh::MeshArrays a;
  a.vertices = array_to_points(t[0].cast<Doubles>(), "vertices");
  a.faces = array_to_faces(t[1].cast<py::array_t<int, py::array::c_style | py::array::forcecast>>(), a.vertices.size());
  mesh::check_closed_mesh(a, name);
  return a;
}

mesh::KeyVertices keys_of(const py::object& k, const mesh::MeshArrays& m) {
  if (is_path(k)) return mesh::read_keys(fspath(k), m.vertices.size());
  const auto index = k.cast<std::array<long long, 3>>();
  mesh::KeyVertices keys;
  for (int i = 0; i < 3; ++i) {
    if (index[i] < 0 || static_cast<std::size_t>(index[i]) >= m.vertices.size())
      throw py::value_error("keys: T" + std::to_string(i + 1) + " is vertex " + std::to_string(index[i]) + " of " +
                            std::to_string(m.vertices.size()));
    keys.index[i] = static_cast<std::size_t>(index[i]);
    const auto& p = m.vertices[keys.index[i]];
    keys.position[i] = {p[0], p[1], p[2]};
  }
  return keys;
}

}  // namespace

void bind_mesh(py::module_& m) {
  m.def(
      "read_mesh",
      [](const py::object& path) {
        const mesh::MeshArrays a = mesh::read_mesh_arrays(fspath(path));
        return py::make_tuple(points_to_array(a.vertices), faces_array(a.faces));
      },
      py::arg("path"), "A triangle mesh (.off .obj .ply): (vertices (N, 3) mm, faces (M, 3) int, counter-clockwise from outside).");
  m.def(
      "write_mesh",
      [](const py::object& path, const Doubles& vertices, const py::array_t<int, py::array::c_style | py::array::forcecast>& faces) {
        mesh::MeshArrays a;
        a.vertices = array_to_points(vertices, "vertices");
        a.faces = array_to_faces(faces, a.vertices.size());
        mesh::write_mesh_arrays(fspath(path), a);
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"),
      "Write a triangle mesh (.off .obj .ply by extension; vertices (N, 3) mm, faces (M, 3), counter-clockwise from "
      "outside), whole or not at all.");
  m.def(
      "write_keys",
      [](const py::object& path, const std::array<long long, 3>& keys, const Doubles& vertices) {
        mesh::MeshArrays a;
        a.vertices = array_to_points(vertices, "vertices");
        mesh::write_keys(fspath(path), keys_of(py::cast(keys), a));
      },
      py::arg("path"), py::arg("keys"), py::arg("vertices"),
      "Write a keys file: the vertex indices of T1, T2, T3 and their rest positions, taken from `vertices` (N, 3).");
  m.def(
      "read_keys",
      [](const py::object& path) {
        const mesh::KeyVertices k = mesh::read_keys(fspath(path));
        return std::array<std::size_t, 3>{k.index[0], k.index[1], k.index[2]};
      },
      py::arg("path"), "A keys file's vertex indices of T1, T2, T3.");
  m.def(
      "read_contours",
      [](const py::object& path) {
        const mesh::ContourStack stack = mesh::read_contours(fspath(path));
        auto points = [](const std::vector<mesh::Vec3>& v) {
          std::vector<mesh::Point3> p;
          for (const auto& q : v) p.push_back({q.x, q.y, q.z});
          return points_to_array(p);
        };
        std::vector<py::array_t<double>> contours;
        for (const auto& c : stack.contours) contours.push_back(points(c.points));
        py::dict out;
        out["contours"] = contours;
        out["first_apex"] = points(stack.first_apex);
        out["last_apex"] = points(stack.last_apex);
        return out;
      },
      py::arg("path"),
      "A contour stack file: {'contours': one (P, 3) array per contour, 'first_apex', 'last_apex': (K, 3) arrays, "
      "K = 0 when an end has none} (mm), as loft(**stack) takes them.");
  m.def(
      "mesh_volume",
      [](const Doubles& v, const py::array_t<int, py::array::c_style | py::array::forcecast>& f) {
        const auto p = array_to_points(v, "vertices");
        return mesh::mesh_volume(p, array_to_faces(f, p.size()));
      },
      py::arg("vertices"), py::arg("faces"), "The volume a closed mesh encloses (eq. 14), mm^3.");
  m.def(
      "loft",
      [](const std::vector<Doubles>& contours, const std::optional<Doubles>& first_apex, const std::optional<Doubles>& last_apex,
         int points, std::array<double, 3> key_distances, double band, double remesh) {
        mesh::ContourStack stack;
        auto apex = [](const std::optional<Doubles>& a, const char* what) {
          std::vector<mesh::Vec3> out;
          if (a)
            for (const auto& p : array_to_points(*a, what)) out.push_back({p[0], p[1], p[2]});
          return out;
        };
        stack.first_apex = apex(first_apex, "first_apex");
        stack.last_apex = apex(last_apex, "last_apex");
        for (std::size_t i = 0; i < contours.size(); ++i) {
          const auto p = array_to_points(contours[i], ("contour " + std::to_string(i)).c_str());
          mesh::Contour c;
          c.label = std::to_string(i);
          for (const auto& q : p) c.points.push_back({q[0], q[1], q[2]});
          stack.contours.push_back(std::move(c));
        }
        mesh::TongueMeshOptions o;
        o.points = points;
        o.key_distances = key_distances;
        o.band = band;
        o.remesh = remesh;
        mesh::TongueMesh t;
        {
          py::gil_scoped_release free;
          t = mesh::build_tongue_mesh(stack, o, "contours");
        }
        const mesh::MeshArrays a = mesh::to_arrays(t.mesh);
        return py::make_tuple(points_to_array(a.vertices), faces_array(a.faces),
                              std::array<std::size_t, 3>{t.keys.index[0], t.keys.index[1], t.keys.index[2]});
      },
      py::arg("contours"), py::kw_only(), py::arg("first_apex") = py::none(), py::arg("last_apex") = py::none(), py::arg("points") = 18,
      py::arg("key_distances") = std::array<double, 3>{10, 30, 50}, py::arg("band") = 3.0, py::arg("remesh") = 0.0,
      "mrcontour2mesh: MR contours (a list of (P, 3) arrays, mm, in slice order; optional (K, 3) apexes where each end runs "
      "out to) -> the closed tongue mesh and its keys: "
      "(vertices (N, 3), faces (M, 3), (T1, T2, T3) vertex indices). Each contour is resampled to `points`; the keys "
      "lie along the upper midline at key_distances mm from the tip; remesh: isotropic edge length, mm (0: none).");

  py::class_<PyTongue>(
      m, "TongueDeformer",
      "The volume-preserving deformable tongue (eq. 5-16; tdeform): the rest mesh and its three key "
      "vertices (a mesh file and a keys file, or (vertices, faces) and three vertex indices); each frame puts the keys "
      "on their targets with the least deformation energy and the rest volume to 1e-9. One object's calls "
      "run one at a time (each frame starts from the one before); objects of their own run in parallel "
      "threads (the GIL is released), and pickle for processes. model: 'paper' (the paper's energy) or 'smooth' (with the bending of the "
      "displacement over bending_length mm, None: 10; no triangle turns over); handle_radius: the patch each "
      "key carries, mm of surface (None: the model's default, paper 0, smooth 4); as tdeform's options.")
      .def(py::init([](const py::object& mesh_in, const py::object& keys_in, bool preserve_volume, const std::string& model,
                       std::optional<double> handle_radius, std::optional<double> bending_length, double stationarity) {
             if (bending_length && !(*bending_length >= 0.1 && *bending_length <= 1000))
               throw py::value_error("bending_length must be in [0.1, 1000] mm");
             if (handle_radius && !(*handle_radius >= 0 && *handle_radius <= 1000))
               throw py::value_error("handle_radius must be in [0, 1000] mm");
             if (!(stationarity > 0 && stationarity < 1)) throw py::value_error("stationarity must be in (0, 1)");
             mesh::DeformOptions o = mesh::model_options(model, handle_radius, bending_length);  // std::invalid_argument: ValueError
             o.preserve_volume = preserve_volume;
             o.stationarity_tolerance = stationarity;
             o.report_energy = false;
             std::string name;
             mesh::MeshArrays rest = mesh_of(mesh_in, name);
             const mesh::KeyVertices keys = keys_of(keys_in, rest);
             py::gil_scoped_release free;
             return std::make_unique<PyTongue>(std::move(rest), name, keys, o);
           }),
           py::arg("mesh"), py::arg("keys"), py::kw_only(), py::arg("preserve_volume") = true, py::arg("model") = "paper",
           py::arg("handle_radius") = py::none(), py::arg("bending_length") = py::none(),
           py::arg("stationarity") = mesh::DeformOptions{}.stationarity_tolerance)
      .def(py::pickle(
          [](const PyTongue& t) {
            const mesh::DeformOptions& o = t.options_;
            return py::make_tuple(points_to_array(t.rest_.vertices), faces_array(t.rest_.faces), t.keys_.index, o.preserve_volume,
                                  o.handle_radius, o.bending_length, o.stationarity_tolerance);
          },
          [](const py::tuple& s) {
            if (s.size() != 7) throw py::value_error("TongueDeformer: a pickled state has 7 values");
            std::string name;
            mesh::MeshArrays rest = mesh_of(py::make_tuple(s[0], s[1]), name);
            const mesh::KeyVertices keys = keys_of(s[2], rest);
            mesh::DeformOptions o;
            o.preserve_volume = s[3].cast<bool>();
            o.handle_radius = s[4].cast<double>();
            o.bending_length = s[5].cast<double>();
            o.stationarity_tolerance = s[6].cast<double>();
            o.report_energy = false;
            return std::make_unique<PyTongue>(std::move(rest), name, keys, o);
          }))
      .def("deform", &PyTongue::deform, py::arg("targets"),
           "Deform with the keys T1 T2 T3 at targets, shape (3, 3), mm in the mesh's frame -> vertices (N, 3). Frames are "
           "meant to come in order (each starts from the previous one; restart() begins a new sequence).")
      .def(
          "restart",
          [](PyTongue& t) {
            t.locked([&] {
              t.animator_->restart();
              return 0;
            });
          },
          "Forget the frames deformed before: the next deform() is solved as a new deformer's first frame.")
      .def("animate", &PyTongue::animate, py::arg("trajectory"), py::kw_only(), py::arg("registration") = py::none(),
           py::arg("ref_frame") = 0, py::arg("rate") = 200.0, py::arg("fps") = 0.0,
           "tdeform: a trajectory of T1x T1y T2x T2y T3x T3y (mm, EMA frame), shape (T, 6), or of x y z per sensor, "
           "shape (T, 9), at `rate` Hz -> frames (F, N, 3). The sensors are registered to the keys (a midsagittal "
           "similarity: `registration` = (scale, angle_degrees, tx, ty), or estimated from frame `ref_frame`); a key's z "
           "is its rest z, and with (T, 9) moves by scale x the sensor's z change from frame `ref_frame`; fps resamples "
           "(0: rate). Each call is a sequence of its own: the same frames as tdeform gives, whatever was deformed "
           "before; 0 frames in, 0 out.")
      .def_property_readonly("rest_vertices", [](const PyTongue& t) { return points_to_array(t.rest_.vertices); })
      .def_property_readonly("faces", [](const PyTongue& t) { return faces_array(t.rest_.faces); })
      .def_property_readonly("keys", [](const PyTongue& t) { return t.keys_.index; })
      .def_property_readonly(
          "rest_volume", [](const PyTongue& t) { return t.locked([&] { return t.animator_->rest_volume(); }); }, "mm^3")
      .def_property_readonly(
          "registration",
          [](const PyTongue& t) {
            const mesh::Registration r = t.locked([&] { return t.registration_; });
            return std::array<double, 4>{r.scale, r.angle * 180.0 / 3.14159265358979323846, r.tx, r.ty};
          },
          "the last animate()'s registration: (scale, angle_degrees, tx, ty)")
      .def_property_readonly(
          "last_volume", [](const PyTongue& t) { return t.locked([&] { return t.report_.volume; }); }, "the last deform()'s volume, mm^3");

  m.def(
      "write_frames",
      [](const py::object& dir, const Doubles& frames, const py::array_t<int, py::array::c_style | py::array::forcecast>& faces,
         const std::string& format, int subdivide, double tension) {
        check_shape(frames, {-1, -1, 3}, "frames");
        if (format != "obj" && format != "ply") throw py::value_error("format: 'obj' or 'ply', not '" + format + "'");
        if (subdivide < 0 || subdivide > 3) throw py::value_error("subdivide: 0 to 3");
        const auto n = static_cast<std::size_t>(frames.shape(1));
        const auto f = array_to_faces(faces, n);
        mesh::MeshSequenceWriter w(fspath(dir), n, f, {subdivide, tension},
                                   format == "obj" ? mesh::MeshSequenceWriter::Format::obj : mesh::MeshSequenceWriter::Format::ply);
        const double* d = frames.data();
        std::vector<mesh::Point3> v(n);
        for (py::ssize_t k = 0; k < frames.shape(0); ++k) {
          for (std::size_t i = 0; i < n; ++i) {
            const double* p = d + (static_cast<std::size_t>(k) * n + i) * 3;
            v[i] = {p[0], p[1], p[2]};
          }
          w.write(v);
        }
        return w.frames();
      },
      py::arg("dir"), py::arg("frames"), py::arg("faces"), py::kw_only(), py::arg("format") = "obj", py::arg("subdivide") = 0,
      py::arg("tension") = mesh::FrameMesh::kDefaultTension,
      "Write frames (F, N, 3) as DIR/frame_00000.obj, ... (or .ply), each whole, with per-vertex normals, as tdeform -o "
      "does; subdivide: modified butterfly levels (0 to 3). Returns the number of frames written.");
}

}  // namespace glossa::python
