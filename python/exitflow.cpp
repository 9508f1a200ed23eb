// The Python module `exitflow` (docs/python.md): show, run and World, with the CLI's names.
//
// Nothing here simulates, validates or formats: the scene goes through load_scene with the same
// "key=value" overrides the CLI's --set makes (yaml_text below turns Python values into that text),
// show() is show_json, run() is run_scene (the one run loop, the same writers), and World is the
// engine's World. So the same scene, overrides and seed give the same bits as `exitflow run`.
//
// Errors: SceneError and CheckpointError become ValueError with the CLI's message (file, key, value,
// allowed range); InstabilityError becomes exitflow.UnstableError. Stepping releases the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "exitflow/checkpoint.hpp"
#include "exitflow/output.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using exitflow::Params;

namespace {

// A row of forces_K.csv (docs/outputs.md): bodies by id, j < 0 the wall -1 - j.
struct ContactRow {
  double t;
  int i, j;
  double cx, cy, nx, ny, fn, ft, f;
};
// A body's shape (bodies.hpp, Shape), with snapshot_K.csv's column names.
struct ShapeRow {
  double r, half_length;
  int sides;
};

// The text `exitflow run --set key=TEXT` would be given for the Python value v (YAML): the same text,
// so the same bits. Strings go as they are (YAML text, as on the command line: "helbing", ".inf").
std::string yaml_text(py::handle v, const std::string& key) {
  if (v.is_none()) return "null";
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    if (std::isnan(d)) return ".nan";
    if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
    return py::repr(py::float_(d)).cast<std::string>();  // the shortest text that reads back as d
  }
  if (PyIndex_Check(v.ptr())) {  // int, numpy's integers
    if (PyObject* i = PyNumber_Index(v.ptr())) return py::str(py::reinterpret_steal<py::object>(i));
    PyErr_Clear();
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s = "[";
    for (py::handle x : v) s += (s.size() > 1 ? ", " : "") + yaml_text(x, key);
    return s + "]";
  }
  throw py::type_error("set: the value of '" + key + "' is a " + py::str(py::type::of(v)).cast<std::string>() +
                       ": give a bool, int, float, str, None or a list of them");
}

// set= (a dict {key: value}, or a list of "key=value" strings as the CLI's --set takes them), then
// seed= as the CLI's --seed (appended last, as main() does).
std::vector<std::string> overrides(py::handle set, py::handle seed, py::handle threads = py::none()) {
  std::vector<std::string> out;
  if (py::isinstance<py::dict>(set)) {
    for (auto kv : py::reinterpret_borrow<py::dict>(set)) {
      const std::string key = py::str(kv.first);
      out.push_back(key + "=" + yaml_text(kv.second, key));
    }
  } else if (!set.is_none()) {
    for (py::handle s : set) {
      if (!py::isinstance<py::str>(s)) throw py::type_error("set: give a dict {key: value} or a list of 'key=value' strings");
      out.push_back(s.cast<std::string>());
    }
  }
  if (!threads.is_none()) out.push_back("contact.threads=" + yaml_text(threads, "threads"));
  if (!seed.is_none()) out.push_back("seed=" + yaml_text(seed, "seed"));
  return out;
}

Params load(const fs::path& scene, py::handle set, py::handle seed, py::handle threads = py::none()) {
  if (!fs::exists(scene)) {
    PyErr_SetString(PyExc_FileNotFoundError, ("no such scene file: " + scene.string()).c_str());
    throw py::error_already_set();
  }
  return exitflow::load_scene(scene.string(), overrides(set, seed, threads));
}

// JSON as Python objects (summary.json, show's dict). A number that is not finite is None, as in the
// file (nlohmann::json writes it as null), so that run(...).summary == json.load(summary.json).
py::object to_python(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<std::int64_t>());
    case T::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case T::number_float: {
      const double d = j.get<double>();
      return std::isfinite(d) ? py::object(py::float_(d)) : py::object(py::none());
    }
    case T::string: return py::str(j.get<std::string>());
    case T::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return std::move(l);
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return std::move(d);
    }
    default: return py::none();
  }
}

py::array_t<exitflow::ExitEvent> exits_array(const std::vector<exitflow::ExitEvent>& e) {
  return py::array_t<exitflow::ExitEvent>(static_cast<py::ssize_t>(e.size()), e.data());
}

// What run() returns.
struct RunOutput {
  py::object summary;                      // summary.json as a dict
  py::array_t<exitflow::ExitEvent> exits;  // exits.csv: t (s), id, x (m)
  py::object out;                          // the folder of the files, None when run wrote to a temporary one
  std::string status;                      // summary["status"]
};

// exitflow.UnstableError, made at import and held for the life of the process (never released: a
// Python object must not be freed after the interpreter has finished).
py::handle g_unstable;

// Sets exitflow.UnstableError as Python's error: the message and what the engine says of it.
void set_unstable(const std::string& what, py::object result, int particle, long step, double time) {
  py::object e = g_unstable(what);
  e.attr("result") = result;
  e.attr("particle") = particle;
  e.attr("step") = step;
  e.attr("time") = time;
  PyErr_SetObject(g_unstable.ptr(), e.ptr());
}

RunOutput run(const fs::path& scene, py::object out, py::object set, py::object seed, py::object threads) {
  const Params p = load(scene, set, seed, threads);
  fs::path dir;
  bool temporary = out.is_none();
  if (temporary) {
    std::string pattern = (fs::temp_directory_path() / "exitflow-run-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("exitflow.run: cannot make a temporary folder in " + fs::temp_directory_path().string());
    dir = pattern;
  } else {
    dir = py::module_::import("os").attr("fspath")(out).cast<std::string>();
  }
  struct Remove {  // the temporary folder goes whatever happens
    const fs::path& dir;
    bool on;
    ~Remove() {
      std::error_code ec;
      if (on) fs::remove_all(dir, ec);
    }
  } remove{dir, temporary};
  exitflow::RunOptions opt;
  opt.out_dir = dir.string();
  exitflow::RunResult r;
  {
    py::gil_scoped_release nogil;
    r = exitflow::run_scene(p, opt);
  }
  RunOutput o{to_python(r.summary), exits_array(r.exits), temporary ? py::none() : py::object(py::str(dir.string())),
              exitflow::to_string(r.status)};
  if (r.status == exitflow::RunStatus::unstable) {
    set_unstable(r.error, py::cast(o), -1, r.summary.value("steps", -1L), r.summary.value("sim_time", NAN));
    throw py::error_already_set();
  }
  return o;
}

py::object show(const fs::path& scene, py::object set, py::object seed) {
  const Params p = load(scene, set, seed);
  const exitflow::World w(p);
  return to_python(exitflow::show_json(scene.string(), p, w));
}

// A World checkpoint: its own first line, the resolved scene (so that resume needs no scene file),
// then what `exitflow run` writes first (header, the engine's state). The run loop's and writers'
// parts are not there: a World has none.
constexpr char kWorldMagic[] = "exitflow world checkpoint\n";

// exitflow.World: the engine's World, stepped from Python. `busy` (read and written with the GIL held)
// refuses a second thread while one steps, which runs without the GIL.
class PyWorld {
 public:
  explicit PyWorld(const Params& p) : p_(p), w_(p) {}

  void step(long n) {
    if (n < 0) throw py::value_error("step: n must be >= 0");
    Busy busy(*this);
    using Clock = std::chrono::steady_clock;
    for (long done = 0; done < n;) {
      {  // without the GIL, for up to 0.1 s; then a look at Python's signals (Ctrl-C)
        py::gil_scoped_release nogil;
        const auto t0 = Clock::now();
        do {
          w_.step();
          ++done;
        } while (done < n && Clock::now() - t0 < std::chrono::milliseconds(100));
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }
  // To the step at or after time t, as the run loop reaches integration.t_end = t.
  void advance(double t) {
    if (!std::isfinite(t)) throw py::value_error("advance: t must be a finite time (s)");
    const long last = static_cast<long>(std::ceil(t / w_.dt() - 1e-9));
    step(std::max(0L, last - w_.steps()));
  }

  double time() const { return idle().time(); }
  long steps() const { return idle().steps(); }
  double dt() const { return idle().dt(); }
  int size() const { return idle().bodies().size(); }

  // Per body, in id order (row k is the body of id k), copied.
  template <class T>
  py::array_t<T> column(const std::vector<T>& v) const {
    const std::vector<int> order = idle().bodies().by_id();
    py::array_t<T> a(static_cast<py::ssize_t>(order.size()));
    T* out = a.mutable_data();
    for (size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    return a;
  }
  py::array_t<ShapeRow> shape() const {
    const exitflow::Bodies& b = idle().bodies();
    const std::vector<int> order = b.by_id();
    py::array_t<ShapeRow> a(static_cast<py::ssize_t>(order.size()));
    ShapeRow* out = a.mutable_data();
    for (size_t k = 0; k < order.size(); ++k) out[k] = {b.r[order[k]], b.h[order[k]], b.sides[order[k]]};
    return a;
  }
  py::array_t<bool> active() const {
    const exitflow::Bodies& b = idle().bodies();
    const std::vector<int> order = b.by_id();
    py::array_t<bool> a(static_cast<py::ssize_t>(order.size()));
    bool* out = a.mutable_data();
    for (size_t k = 0; k < order.size(); ++k) out[k] = b.active[order[k]] != 0;
    return a;
  }
  const exitflow::Bodies& bodies() const { return idle().bodies(); }
  py::array_t<exitflow::ExitEvent> exits() const { return exits_array(idle().exits()); }

  // The contacts of the current state, as forces_K.csv's rows (World::contacts_now).
  py::array_t<ContactRow> contacts() {
    Busy busy(*this);
    const std::vector<exitflow::ContactRecord> rec = w_.contacts_now();
    const exitflow::Bodies& b = w_.bodies();
    py::array_t<ContactRow> a(static_cast<py::ssize_t>(rec.size()));
    ContactRow* out = a.mutable_data();
    for (size_t k = 0; k < rec.size(); ++k) {
      const auto& c = rec[k];
      out[k] = {w_.time(), b.id[c.i], c.j < 0 ? c.j : b.id[c.j], c.cx, c.cy, c.nx, c.ny, c.fn, c.ft, std::hypot(c.fn, c.ft)};
    }
    return a;
  }

  void checkpoint(const fs::path& path) const {
    exitflow::CheckpointOut out;
    out.put(std::string(kWorldMagic));
    out.put(exitflow::to_yaml(p_));
    exitflow::put_header(out, p_);
    idle().save(out);
    exitflow::write_atomic(path.string(), out.bytes());
  }

  // A World's checkpoint file, or the folder of an interrupted `exitflow run` (DIR/checkpoint.bin with
  // DIR/scene.yaml: the engine's part is read, the run loop's and writers' parts are not needed).
  static std::unique_ptr<PyWorld> resume(const fs::path& path, py::object set) {
    const bool run_dir = fs::is_directory(path);
    exitflow::CheckpointIn in = run_dir ? exitflow::read_checkpoint(path.string()) : read_file(path);
    Params p;
    if (run_dir) {
      p = load(path / "scene.yaml", set, py::none());
    } else {
      std::string magic, yaml;
      in.get(magic);
      if (magic != kWorldMagic)
        in.fail("it is not a World's checkpoint (the checkpoint of `exitflow run --out DIR` is resumed from its folder: World.resume(DIR))");
      in.get(yaml);
      p = exitflow::parse_scene(yaml, path.string(), overrides(set, py::none()));
    }
    exitflow::check_header(in, p);
    py::gil_scoped_release nogil;
    auto w = std::make_unique<PyWorld>(p);
    w->w_.load(in);
    if (!run_dir && !in.at_end()) in.fail("bytes left after the last part");
    return w;
  }

 private:
  struct Busy {
    explicit Busy(PyWorld& w) : w(w) {
      w.idle();
      w.busy_ = true;
    }
    ~Busy() { w.busy_ = false; }
    PyWorld& w;
  };
  const exitflow::World& idle() const {
    if (busy_) throw std::runtime_error("exitflow.World: it is stepping in another thread; wait for step() to return");
    return w_;
  }
  static exitflow::CheckpointIn read_file(const fs::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw exitflow::CheckpointError(path.string() + ": cannot be read");
    std::ostringstream bytes;
    bytes << f.rdbuf();
    return exitflow::CheckpointIn(bytes.str(), path.string());
  }

  Params p_;
  exitflow::World w_;
  bool busy_ = false;
};

}  // namespace

PYBIND11_MODULE(exitflow, m) {
  m.doc() = "exitflow: 2D DEM of granular and pedestrian flow through a bunker exit (docs/python.md)";
  m.attr("__version__") = exitflow::version();
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    throw py::import_error("exitflow needs numpy in this Python (" +
                           py::module_::import("sys").attr("executable").cast<std::string>() +
                           "; Debian: python3-numpy, for /usr/bin/python3): " + e.what());
  }
  PYBIND11_NUMPY_DTYPE(exitflow::ExitEvent, t, id, x);
  PYBIND11_NUMPY_DTYPE(ContactRow, t, i, j, cx, cy, nx, ny, fn, ft, f);
  PYBIND11_NUMPY_DTYPE(ShapeRow, r, half_length, sides);

  g_unstable = PyErr_NewExceptionWithDoc(
      "exitflow.UnstableError",
      "The run went unstable (a non-finite state, or an overlap beyond measure.max_overlap), with the CLI's "
      "message. Attributes: particle (its id; -1 from run(), whose message names it), step, time (s), and result "
      "(from run() only, else None: the RunResult, whose summary was written with status 'unstable').",
      PyExc_RuntimeError, nullptr);
  if (!g_unstable) throw py::error_already_set();
  m.add_object("UnstableError", g_unstable);
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const exitflow::SceneError& x) {
      PyErr_SetString(PyExc_ValueError, x.what());
    } catch (const exitflow::CheckpointError& x) {
      PyErr_SetString(PyExc_ValueError, x.what());
    } catch (const exitflow::InstabilityError& x) {
      set_unstable(x.what(), py::none(), x.particle, x.step, x.time);
    }
  });

  m.def("show", &show, py::arg("scene"), py::kw_only(), py::arg("set") = py::none(), py::arg("seed") = py::none(),
        R"(The resolved scene, as `exitflow show SCENE --json` prints it (the same function).

Returns a dict: "scene", "version", "parameters" (a list, one dict per key: key, value, default,
unit, allowed, doc = what it means; an infinite value is the string ".inf", as in the JSON) and
"derived" (particles, dt, dt_limit, t_c, omega_max, restitution, m_pair, contact_law, ...).
set: {key: value} or ["key=value", ...], as --set; seed: as --seed. A bad scene raises ValueError.)");

  py::class_<RunOutput>(m, "RunResult", "What run() returns.")
      .def_readonly("summary", &RunOutput::summary, "summary.json, as a dict (docs/outputs.md)")
      .def_readonly("exits", &RunOutput::exits,
                    "exits.csv as a numpy structured array: t (s, float64), id (int32), x (m, float64), in time order")
      .def_readonly("out", &RunOutput::out, "the folder with the run's files, or None (run wrote to a temporary folder)")
      .def_readonly("status", &RunOutput::status, "'ok', 'clogged' or 'unstable' (summary['status'])")
      .def("__repr__", [](const RunOutput& o) {
        return "<exitflow.RunResult status=" + o.status + " exits=" + std::to_string(o.exits.size()) + ">";
      });

  m.def("run", &run, py::arg("scene"), py::kw_only(), py::arg("out") = py::none(), py::arg("set") = py::none(),
        py::arg("seed") = py::none(), py::arg("threads") = py::none(),
        R"(Runs a scene as `exitflow run SCENE --out DIR [--set ...] [--seed N]` does: the same run loop and
writers, so the same files, bit for bit. Returns a RunResult (summary, exits, out, status).

out: the folder for the files (made if missing), or None: a temporary folder, removed before
run() returns (summary and exits are kept in the result). set: {key: value} or ["key=value", ...];
a value is written as the YAML text --set would get (True -> true, 0.1 -> 0.1, inf -> .inf,
[1, 2] -> [1, 2]; a str goes as it is). seed: as --seed. threads: contact.threads (None: the
scene's; the bits do not depend on it). Runs without the GIL. A clogged run returns (status
'clogged'); an unstable one raises exitflow.UnstableError (its .result is the RunResult); a bad
scene raises ValueError with the CLI's message.)");

  py::class_<PyWorld>(m, "World", R"(A scene's world, stepped from Python (the engine's World: the same steps as run()).

Only the engine's steps: no files, no clog breaker, no stop at a clog or at the end of an evacuation
(run() does those). Body arrays are copies, in id order (row k is the body of id k), taken when
read; units SI (m, rad, m/s, rad/s). A body that left through the exit and waits for re-injection
is not active (active[k] is False); its position means nothing then.)")
      .def(py::init([](const fs::path& scene, py::object set, py::object seed, py::object threads) {
             const Params p = load(scene, set, seed, threads);
             py::gil_scoped_release nogil;
             return std::make_unique<PyWorld>(p);
           }),
           py::arg("scene"), py::kw_only(), py::arg("set") = py::none(), py::arg("seed") = py::none(),
           py::arg("threads") = py::none(), "World(scene, set=None, seed=None, threads=None): as run()'s arguments.")
      .def("step", &PyWorld::step, py::arg("n") = 1,
           "Takes n time steps, without the GIL (other Python threads run meanwhile; Ctrl-C is seen every 0.1 s). "
           "Raises exitflow.UnstableError.")
      .def("advance", &PyWorld::advance, py::arg("t"),
           "Steps to time t (s): to the first step at or after t, as run() reaches integration.t_end = t.")
      .def_property_readonly("time", &PyWorld::time, "s, the time reached (steps * dt)")
      .def_property_readonly("steps", &PyWorld::steps, "steps taken")
      .def_property_readonly("dt", &PyWorld::dt, "s, the time step")
      .def("__len__", &PyWorld::size, "the number of bodies")
      .def_property_readonly("id", [](const PyWorld& w) { return w.column(w.bodies().id); },
                             "int32: ids (0 .. N-1: the arrays are in id order)")
      .def_property_readonly("x", [](const PyWorld& w) { return w.column(w.bodies().x); }, "float64, m: centre x")
      .def_property_readonly("y", [](const PyWorld& w) { return w.column(w.bodies().y); },
                             "float64, m: centre y (the exit line is y = 0)")
      .def_property_readonly("theta", [](const PyWorld& w) { return w.column(w.bodies().th); },
                             "float64, rad: orientation")
      .def_property_readonly("vx", [](const PyWorld& w) { return w.column(w.bodies().vx); }, "float64, m/s")
      .def_property_readonly("vy", [](const PyWorld& w) { return w.column(w.bodies().vy); }, "float64, m/s")
      .def_property_readonly("omega", [](const PyWorld& w) { return w.column(w.bodies().w); }, "float64, rad/s")
      .def_property_readonly("shape", &PyWorld::shape,
                             "structured: r (m, sweeping radius), half_length (m: of the segment, or the polygon's "
                             "circumradius), sides (int32: 0 a disk or stadium, >= 3 a polygon), as snapshot_K.csv")
      .def_property_readonly("active", &PyWorld::active, "bool: False while a body waits for re-injection")
      .def_property_readonly("exits", &PyWorld::exits, "every exit so far, as run()'s exits: t (s), id, x (m)")
      .def("contacts", &PyWorld::contacts,
           R"(The contacts of the current state, a numpy structured array with the columns of forces_K.csv:
t (s), i, j (ids; j < 0 is the wall -1-j), cx, cy (m), nx, ny (normal from j to i), fn, ft (N), f
(N, hypot(fn, ft)). Evaluated now, without disturbing the run (as energy.csv is): the geometry is the
forces file's at the same time, the forces differ from it by the dashpots' velocity terms (the file
records them during the step, from the scheme's mid-step velocities).)")
      .def("checkpoint", &PyWorld::checkpoint, py::arg("path"),
           "Writes the complete state, with the resolved scene, to one file (a temporary name, then a rename).")
      .def_static("resume", &PyWorld::resume, py::arg("path"), py::kw_only(), py::arg("set") = py::none(),
                  R"(A World from a checkpoint: the file World.checkpoint wrote, or the folder of an interrupted
`exitflow run` (DIR/checkpoint.bin with DIR/scene.yaml). It goes on bit-identically. set: only
contact.threads, contact.simd and measure.checkpoint_interval may differ (ValueError otherwise, as
for `exitflow run --resume`).)");
}
