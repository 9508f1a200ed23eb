// The writers of a run's outputs. See output.hpp; docs/outputs.md lists the files and their columns.
#include "exitflow/output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "exitflow/fields.hpp"
#include "exitflow/registries.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/scene_error.hpp"

namespace exitflow {

void write_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

namespace {

std::string in(const std::string& dir, const std::string& name) { return (std::filesystem::path(dir) / name).string(); }

// Every output names bodies by id and writes its per-body rows in id order (bodies.hpp: the storage
// order may differ, contact.sort_every). Contact rows are in the list's order.
std::string contacts_csv(const Bodies& b, const std::vector<ContactRecord>& contacts, double t) {
  std::string s = "t,i,j,cx,cy,nx,ny,fn,ft,f\n";
  for (const auto& c : contacts)
    s += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", t, b.id[c.i], c.j < 0 ? c.j : b.id[c.j], c.cx, c.cy, c.nx,
                     c.ny, c.fn, c.ft, std::hypot(c.fn, c.ft));
  return s;
}

// Per body: the sum of its contact-force magnitudes and the vector sum of its contact forces.
struct ContactSums {
  std::vector<double> sum, fx, fy;
};
ContactSums contact_sums(const Bodies& b, const std::vector<ContactRecord>& contacts) {
  ContactSums s{std::vector<double>(b.size(), 0.0), std::vector<double>(b.size(), 0.0),
                std::vector<double>(b.size(), 0.0)};
  for (const auto& c : contacts) {
    const double f = std::hypot(c.fn, c.ft);
    const double Fx = c.fn * c.nx - c.ft * c.ny, Fy = c.fn * c.ny + c.ft * c.nx;
    s.sum[c.i] += f;
    s.fx[c.i] += Fx;
    s.fy[c.i] += Fy;
    if (c.j >= 0) {
      s.sum[c.j] += f;
      s.fx[c.j] -= Fx;
      s.fy[c.j] -= Fy;
    }
  }
  return s;
}

std::string particle_forces_csv(const Bodies& b, const std::vector<ContactRecord>& contacts, double t) {
  const ContactSums f = contact_sums(b, contacts);
  std::string s = "t,id,f_sum,f_net\n";
  for (int i : b.by_id())
    if (b.active[i]) s += fmt::format("{},{},{},{}\n", t, b.id[i], f.sum[i], std::hypot(f.fx[i], f.fy[i]));
  return s;
}

std::string snapshot_csv(const Bodies& b, double t) {
  std::string s = "t,id,x,y,theta,r,half_length,sides\n";
  for (int i : b.by_id())
    if (b.active[i])
      s += fmt::format("{},{},{},{},{},{},{},{}\n", t, b.id[i], b.x[i], b.y[i], b.th[i], b.r[i], b.h[i], b.sides[i]);
  return s;
}

// Times at which something is written: time k is served by the first step that reaches it.
struct Schedule {
  std::vector<double> times;
  size_t next = 0;
  explicit Schedule(std::vector<double> t) : times(std::move(t)) { std::sort(times.begin(), times.end()); }
  bool due(double t) const { return next < times.size() && t + 1e-12 >= times[next]; }
};

// forces_K.csv (every contact) and particle_forces_K.csv (per-particle sums) at measure.force_times.
class ForcesWriter final : public Writer {
 public:
  ForcesWriter(const std::vector<double>& times, std::string dir) : when_(times), dir_(std::move(dir)) {}
  bool wants_contacts(double t) const override { return when_.due(t); }
  void after_step(const Engine& e, const std::vector<ContactRecord>* rec) override {
    for (const double t = e.time(); rec && when_.due(t); ++when_.next) {
      write_atomic(in(dir_, fmt::format("forces_{}.csv", when_.next)), contacts_csv(e.bodies(), *rec, t));
      write_atomic(in(dir_, fmt::format("particle_forces_{}.csv", when_.next)), particle_forces_csv(e.bodies(), *rec, t));
    }
  }
  void save(CheckpointOut& out) const override { out.put(when_.next); }
  void load(CheckpointIn& in) override { in.get(when_.next); }

 private:
  Schedule when_;
  std::string dir_;
};

// snapshot_K.csv (shapes) and, with contacts, snapshot_K_contacts.csv at measure.snapshot_times.
class SnapshotWriter final : public Writer {
 public:
  SnapshotWriter(const std::vector<double>& times, std::string dir, bool contacts)
      : when_(times), dir_(std::move(dir)), contacts_(contacts) {}
  bool wants_contacts(double t) const override { return contacts_ && when_.due(t); }
  void after_step(const Engine& e, const std::vector<ContactRecord>* rec) override {
    for (const double t = e.time(); when_.due(t) && (rec || !contacts_); ++when_.next) {
      write_atomic(in(dir_, fmt::format("snapshot_{}.csv", when_.next)), snapshot_csv(e.bodies(), t));
      if (contacts_) write_atomic(in(dir_, fmt::format("snapshot_{}_contacts.csv", when_.next)), contacts_csv(e.bodies(), *rec, t));
    }
  }
  void save(CheckpointOut& out) const override { out.put(when_.next); }
  void load(CheckpointIn& in) override { in.get(when_.next); }

 private:
  Schedule when_;
  std::string dir_;
  bool contacts_;
};

// energy.csv: kinetic and elastic energy every measure.energy_interval.
class EnergyWriter final : public Writer {
 public:
  EnergyWriter(Engine& e, double interval, std::string dir)
      : engine_(e), stride_(std::max(1L, std::lround(interval / e.dt()))), dir_(std::move(dir)) {
    row(0.0, e.energy());
  }
  void after_step(const Engine& e, const std::vector<ContactRecord>*) override {
    if (e.steps() % stride_ == 0) row(e.time(), engine_.energy());
  }
  void finish(const Engine&, const RunResult&) override { write_atomic(in(dir_, "energy.csv"), csv_); }
  void save(CheckpointOut& out) const override { out.put(csv_); }
  void load(CheckpointIn& in) override { in.get(csv_); }

 private:
  void row(double t, const Energy& en) { csv_ += fmt::format("{},{},{},{}\n", t, en.kinetic, en.elastic, en.total()); }
  Engine& engine_;  // energy() evaluates the contacts (without disturbing the run)
  long stride_;
  std::string dir_, csv_ = "t,kinetic,elastic,total\n";
};

// exits.csv: every exit (time, particle, x), over the whole run.
class ExitsWriter final : public Writer {
 public:
  explicit ExitsWriter(std::string dir) : dir_(std::move(dir)) {}
  void finish(const Engine& e, const RunResult&) override {
    std::string s = "t,id,x\n";
    for (const auto& x : e.exits()) s += fmt::format("{},{},{}\n", x.t, x.id, x.x);
    write_atomic(in(dir_, "exits.csv"), s);
  }

 private:
  std::string dir_;
};

// clogs.csv (measure.clog_break > 0): every clog the breaker broke: start (the last exit, the previous
// break or the exit's opening; s), break (s), the bodies it removed, and restart (s), the first exit after
// the break (empty if none came).
class ClogsWriter final : public Writer {
 public:
  explicit ClogsWriter(std::string dir) : dir_(std::move(dir)) {}
  void finish(const Engine& e, const RunResult&) override {
    std::string s = "start,break,removed,restart\n";
    const auto& x = e.exits();
    for (const auto& c : e.clogs()) {
      const auto next = std::upper_bound(x.begin(), x.end(), c.end, [](double t, const ExitEvent& ev) { return t < ev.t; });
      s += fmt::format("{},{},{},{}\n", c.start, c.end, c.removed, next == x.end() ? std::string() : fmt::format("{}", next->t));
    }
    write_atomic(in(dir_, "clogs.csv"), s);
  }

 private:
  std::string dir_;
};

// walls.csv: the scene's walls at the end (the lid gone once open; Box2D's skin shift not included).
class WallsWriter final : public Writer {
 public:
  explicit WallsWriter(std::string dir) : dir_(std::move(dir)) {}
  void finish(const Engine& e, const RunResult&) override {
    std::string s = "x1,y1,x2,y2,r\n";
    for (const auto& w : e.scene().walls)
      if (w.enabled) s += fmt::format("{},{},{},{},{}\n", w.a.x, w.a.y, w.b.x, w.b.y, w.r);
    write_atomic(in(dir_, "walls.csv"), s);
  }

 private:
  std::string dir_;
};

// summary.json, last: the run's result (run.cpp builds it).
class SummaryWriter final : public Writer {
 public:
  explicit SummaryWriter(std::string dir) : dir_(std::move(dir)) {}
  void finish(const Engine&, const RunResult& r) override { write_atomic(in(dir_, "summary.json"), r.summary.dump(2) + "\n"); }

 private:
  std::string dir_;
};

// Frames every `interval` s: frame k is written by the first step that reaches k * interval.
struct Every {
  double interval;
  long next = 0;
  bool due(double t) const { return t + 1e-12 >= next * interval; }
};

std::string frame_name(long k, const char* stem, const char* ext) { return fmt::format("{}_{:06d}.{}", stem, k, ext); }

// frames/frame_K.csv (every body: shape, velocity, omega, summed contact force) and
// frames/frame_K_contacts.csv (every contact, the columns of forces_K.csv).
class CsvFrames final : public Writer {
 public:
  CsvFrames(double interval, std::string dir) : when_{interval}, dir_(std::move(dir)) {
    std::filesystem::create_directories(in(dir_, "frames"));
  }
  bool wants_contacts(double t) const override { return when_.due(t); }
  void after_step(const Engine& e, const std::vector<ContactRecord>* rec) override {
    if (!rec || !when_.due(e.time())) return;
    const Bodies& b = e.bodies();
    const double t = e.time();
    const ContactSums f = contact_sums(b, *rec);
    std::string s = "t,id,x,y,theta,r,half_length,sides,vx,vy,omega,fx,fy\n";
    for (int i : b.by_id())
      if (b.active[i])
        s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", t, b.id[i], b.x[i], b.y[i], b.th[i], b.r[i], b.h[i],
                         b.sides[i], b.vx[i], b.vy[i], b.w[i], f.fx[i], f.fy[i]);
    write_atomic(in(dir_, "frames/" + frame_name(when_.next, "frame", "csv")), s);
    write_atomic(in(dir_, "frames/" + fmt::format("frame_{:06d}_contacts.csv", when_.next)), contacts_csv(b, *rec, t));
    ++when_.next;
  }
  void save(CheckpointOut& out) const override { out.put(when_.next); }
  void load(CheckpointIn& in) override { in.get(when_.next); }

 private:
  Every when_;
  std::string dir_;
};

// VTK XML PolyData, ASCII (the format of docs/outputs.md): one <DataArray>.
template <class T>
void data_array(std::string& s, const char* type, const char* name, int components, const std::vector<T>& v) {
  s += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n", type, name,
                   components);
  for (size_t k = 0; k < v.size(); ++k) s += fmt::format("{}{}", v[k], (k + 1) % 12 == 0 ? "\n" : " ");
  s += "\n</DataArray>\n";
}

// A PolyData file of points (x, y, 0) and cells of one kind (Lines or Polys), with cell data.
struct PolyData {
  std::vector<double> points;     // x, y, z per point
  std::vector<int> connectivity;  // point indices of the cells, one after the other
  std::vector<int> offsets;       // end of each cell in connectivity
  std::string cell_data;          // <DataArray>s, one value (or tuple) per cell
  std::string text(const char* cells) const {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
    const bool lines = std::string(cells) == "Lines";
    s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
                     "NumberOfPolys=\"{}\">\n",
                     points.size() / 3, lines ? offsets.size() : 0, lines ? 0 : offsets.size());
    s += "<Points>\n<DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (size_t k = 0; k < points.size(); ++k) s += fmt::format("{:.7g}{}", points[k], (k + 1) % 12 == 0 ? "\n" : " ");
    s += "\n</DataArray>\n";
    s += "</Points>\n<CellData>\n" + cell_data + "</CellData>\n";
    s += fmt::format("<{}>\n", cells);
    data_array(s, "Int32", "connectivity", 1, connectivity);
    data_array(s, "Int32", "offsets", 1, offsets);
    s += fmt::format("</{}>\n</Piece>\n</PolyData>\n</VTKFile>\n", cells);
    return s;
  }
  void add_point(Vec2 p) {
    points.push_back(p.x);
    points.push_back(p.y);
    points.push_back(0.0);
  }
  // Points to 7 significant digits (0.01 mm on a 10 m scene): a quarter of the shortest round-trip text.
};

// ParaView: frames/particles_K.vtp (every body as its outline polygon; cell data id, velocity, omega,
// force = summed contact force, force_sum = sum of contact-force magnitudes), frames/contacts_K.vtp
// (a line from body i's centre to body j's, or to the contact point on a wall; cell data fn, ft, f,
// normal), frames/walls_K.vtp (the enabled walls, written again only when they change: the lid opens),
// and frames.pvd (written last) listing them by time: parts 0, 1, 2.
class VtkFrames final : public Writer {
 public:
  VtkFrames(double interval, std::string dir) : when_{interval}, dir_(std::move(dir)) {
    std::filesystem::create_directories(in(dir_, "frames"));
  }
  bool wants_contacts(double t) const override { return when_.due(t); }
  void after_step(const Engine& e, const std::vector<ContactRecord>* rec) override {
    if (!rec || !when_.due(e.time())) return;
    const long enabled = std::count_if(e.scene().walls.begin(), e.scene().walls.end(), [](const Wall& w) { return w.enabled; });
    if (enabled != walls_enabled_) {  // the first frame, and after the lid has opened
      walls_file_ = frame_name(when_.next, "walls", "vtp");
      write_atomic(in(dir_, "frames/" + walls_file_), walls(e));
      walls_enabled_ = enabled;
    }
    const std::string pf = frame_name(when_.next, "particles", "vtp"), cf = frame_name(when_.next, "contacts", "vtp");
    write_atomic(in(dir_, "frames/" + pf), particles(e.bodies(), *rec));
    write_atomic(in(dir_, "frames/" + cf), contacts(e.bodies(), *rec));
    pvd_ += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"frames/{}\"/>\n", e.time(), pf);
    pvd_ += fmt::format("<DataSet timestep=\"{}\" part=\"1\" file=\"frames/{}\"/>\n", e.time(), cf);
    pvd_ += fmt::format("<DataSet timestep=\"{}\" part=\"2\" file=\"frames/{}\"/>\n", e.time(), walls_file_);
    ++when_.next;
  }
  void save(CheckpointOut& out) const override {
    out.put(when_.next);
    out.put(pvd_);
    out.put(walls_file_);
    out.put(walls_enabled_);
  }
  void load(CheckpointIn& in) override {
    in.get(when_.next);
    in.get(pvd_);
    in.get(walls_file_);
    in.get(walls_enabled_);
  }
  void finish(const Engine&, const RunResult&) override {
    write_atomic(in(dir_, "frames.pvd"), "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                                         "<Collection>\n" + pvd_ + "</Collection>\n</VTKFile>\n");
  }

 private:
  static std::string particles(const Bodies& b, const std::vector<ContactRecord>& rec) {
    const ContactSums f = contact_sums(b, rec);
    PolyData d;
    std::vector<int> id;
    std::vector<double> vel, omega, force, fsum;
    for (int i : b.by_id()) {
      if (!b.active[i]) continue;
      for (Vec2 p : outline(b, i, 8)) {
        d.connectivity.push_back(static_cast<int>(d.points.size() / 3));
        d.add_point(p);
      }
      d.offsets.push_back(static_cast<int>(d.connectivity.size()));
      id.push_back(b.id[i]);
      vel.insert(vel.end(), {b.vx[i], b.vy[i], 0.0});
      omega.push_back(b.w[i]);
      force.insert(force.end(), {f.fx[i], f.fy[i], 0.0});
      fsum.push_back(f.sum[i]);
    }
    data_array(d.cell_data, "Int32", "id", 1, id);
    data_array(d.cell_data, "Float64", "velocity", 3, vel);
    data_array(d.cell_data, "Float64", "omega", 1, omega);
    data_array(d.cell_data, "Float64", "force", 3, force);
    data_array(d.cell_data, "Float64", "force_sum", 1, fsum);
    return d.text("Polys");
  }
  static std::string contacts(const Bodies& b, const std::vector<ContactRecord>& rec) {
    PolyData d;
    std::vector<double> fn, ft, f, normal;
    for (const auto& c : rec) {
      const int k = static_cast<int>(d.points.size() / 3);
      d.add_point({b.x[c.i], b.y[c.i]});
      d.add_point(c.j >= 0 ? Vec2{b.x[c.j], b.y[c.j]} : Vec2{c.cx, c.cy});
      d.connectivity.insert(d.connectivity.end(), {k, k + 1});
      d.offsets.push_back(k + 2);
      fn.push_back(c.fn);
      ft.push_back(c.ft);
      f.push_back(std::hypot(c.fn, c.ft));
      normal.insert(normal.end(), {c.nx, c.ny, 0.0});
    }
    data_array(d.cell_data, "Float64", "fn", 1, fn);
    data_array(d.cell_data, "Float64", "ft", 1, ft);
    data_array(d.cell_data, "Float64", "f", 1, f);
    data_array(d.cell_data, "Float64", "normal", 3, normal);
    return d.text("Lines");
  }
  static std::string walls(const Engine& e) {
    PolyData d;
    std::vector<double> radius;
    for (const auto& w : e.scene().walls) {
      if (!w.enabled) continue;
      const int k = static_cast<int>(d.points.size() / 3);
      d.add_point(w.a);
      d.add_point(w.b);
      d.connectivity.insert(d.connectivity.end(), {k, k + 1});
      d.offsets.push_back(k + 2);
      radius.push_back(w.r);
    }
    data_array(d.cell_data, "Float64", "radius", 1, radius);
    return d.text("Lines");
  }
  Every when_;
  std::string dir_, pvd_;
  std::string walls_file_;   // the walls file of the current frames (walls_K.vtp)
  long walls_enabled_ = -1;  // enabled walls when it was written
};

// trajectories.txt in the PeTrack text format PedPy's load_trajectory_from_txt reads: `#` header with
// the frame rate and the unit, then `id frame x y` (ids from 1, frames from 0, metres) for every body in
// the scene at every frame; geometry.wkt: the walls as a WKT MULTILINESTRING, the exit line, and the
// obstacles (obstacles.hpp) as a MULTIPOLYGON of their outlines (their walls left out of the lines).
class Trajectories final : public Writer {
 public:
  Trajectories(double rate, std::string dir) : rate_(rate), when_{1.0 / rate}, dir_(std::move(dir)) {}
  void after_step(const Engine& e, const std::vector<ContactRecord>*) override {
    if (!when_.due(e.time())) return;
    const Bodies& b = e.bodies();
    for (int i : b.by_id())
      if (b.active[i]) rows_ += fmt::format("{} {} {:.6f} {:.6f}\n", b.id[i] + 1, when_.next, b.x[i], b.y[i]);
    ++when_.next;
  }
  void save(CheckpointOut& out) const override {
    out.put(when_.next);
    out.put(rows_);
  }
  void load(CheckpointIn& in) override {
    in.get(when_.next);
    in.get(rows_);
  }
  void finish(const Engine& e, const RunResult&) override {
    write_atomic(in(dir_, "trajectories.txt"),
                 fmt::format("# exitflow {}: trajectories, PeTrack text format\n# framerate: {} fps\n# x/m y/m\n"
                             "# id frame x/m y/m\n",
                             version(), rate_) +
                     rows_);
    // The obstacles with an area as polygons (their outlines), the others (a segment of radius 0) as walls.
    const Scene& sc = e.scene();
    std::vector<bool> as_polygon(sc.walls.size(), false);
    std::string polygons;
    for (size_t k = 0, w = sc.first_obstacle; k < sc.obstacles.size(); w += wall_count(sc.obstacles[k++])) {
      const std::vector<Vec2> ring = outline(sc.obstacles[k]);
      if (ring.size() < 3) continue;
      std::fill(as_polygon.begin() + w, as_polygon.begin() + w + wall_count(sc.obstacles[k]), true);
      polygons += polygons.empty() ? "MULTIPOLYGON (" : ", ";
      polygons += "((";
      for (const Vec2& q : ring) polygons += fmt::format("{} {}, ", q.x, q.y);
      polygons += fmt::format("{} {}))", ring[0].x, ring[0].y);
    }
    std::string wkt = "MULTILINESTRING (";
    bool first = true;
    for (size_t k = 0; k < sc.walls.size(); ++k) {
      const Wall& w = sc.walls[k];
      if (!w.enabled || as_polygon[k]) continue;
      wkt += fmt::format("{}({} {}, {} {})", first ? "" : ", ", w.a.x, w.a.y, w.b.x, w.b.y);
      first = false;
    }
    wkt += ")\n";
    if (sc.has_exit) wkt += fmt::format("LINESTRING ({} 0, {} 0)\n", -sc.half_exit, sc.half_exit);
    if (!polygons.empty()) wkt += polygons + ")\n";
    write_atomic(in(dir_, "geometry.wkt"),
                 "# walls (MULTILINESTRING), the exit line (LINESTRING) and the obstacles (MULTIPOLYGON, if any: their "
                 "outlines), metres\n" + wkt);
  }

 private:
  double rate_;
  Every when_;
  std::string dir_, rows_;
};


// fields.csv, and for a grid fields.vti, with measure.fields (fields.hpp): the coarse-grained fields at
// the region's points, averaged over the samples, one every fields_interval s (whole steps, counted from
// step 0) in fields_window; summary.json's `fields` says which files, how many samples, and for the exit
// line the flux through it. A sample step records the contacts (wants_contacts), as a force output's,
// unless fields_stress is false: then no contact enters, and the contact stress is written as nan.
class FieldsWriter final : public Writer {
 public:
  FieldsWriter(const Params& p, const Engine& e, std::string dir)
      : cg_(Kernel(p.measure.fields.kernel, p.measure.fields.width), field_points(p, e.scene().half_exit)),
        region_(p.measure.fields.region),
        dt_(e.dt()),
        stride_(std::max(1L, std::lround(p.measure.fields.interval / e.dt()))),
        stress_(p.measure.fields.stress),
        dir_(std::move(dir)) {
    const std::vector<double>& w = p.measure.fields.window;
    t0_ = w.empty() ? e.exit_open_time() + p.measure.transient : w[0];
    t1_ = w.empty() ? t0_ + p.measure.window : w[1];
  }
  bool wants_contacts(double t) const override { return stress_ && due(std::lround(t / dt_), t); }
  void after_step(const Engine& e, const std::vector<ContactRecord>* rec) override {
    static const std::vector<ContactRecord> none;
    if (!due(e.steps(), e.time())) return;
    if (stress_ && rec) cg_.sample(e.bodies(), *rec);
    if (!stress_) cg_.sample(e.bodies(), none);
  }
  void describe(nlohmann::json& summary) const override {
    const std::vector<std::string> files = cg_.points().grid ? std::vector<std::string>{"fields.csv", "fields.vti"}
                                                             : std::vector<std::string>{"fields.csv"};
    nlohmann::json f = {{"region", region_},          {"files", files},        {"points", cg_.points().size()},
                        {"samples", cg_.samples()}, {"window", {t0_, t1_}}, {"interval_steps", stride_}};
    if (region_ == "exit") {
      // -int j_y dx over the line (trapezoid): particles/s through it, downwards; flow_rate counts them.
      const std::vector<FieldValues> v = cg_.averages();
      double q = 0;
      for (size_t k = 0; k < v.size(); ++k) q -= (k == 0 || k + 1 == v.size() ? 0.5 : 1.0) * v[k].jy;
      f["exit_flux"] = q * norm(cg_.points().step);
      f["exit_line"] = {cg_.points().origin.x, cg_.points().at(cg_.points().size() - 1).x};
    }
    summary["fields"] = f;
  }
  void finish(const Engine&, const RunResult&) override {
    std::vector<FieldValues> v = cg_.averages();
    if (!stress_)
      for (FieldValues& a : v) a.sc_xx = a.sc_xy = a.sc_yx = a.sc_yy = std::numeric_limits<double>::quiet_NaN();
    std::string s = "x,y,phi,rho,n,vx,vy,jx,jy,sk_xx,sk_xy,sk_yy,sc_xx,sc_xy,sc_yx,sc_yy,samples\n";
    for (int k = 0; k < cg_.points().size(); ++k) {
      const Vec2 r = cg_.points().at(k);
      const FieldValues& a = v[k];
      s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.x, r.y, a.phi, a.rho, a.n, a.vx,
                       a.vy, a.jx, a.jy, a.sk_xx, a.sk_xy, a.sk_yy, a.sc_xx, a.sc_xy, a.sc_yx, a.sc_yy,
                       cg_.samples());
    }
    write_atomic(in(dir_, "fields.csv"), s);
    if (cg_.points().grid) write_atomic(in(dir_, "fields.vti"), vti(v));
  }
  void save(CheckpointOut& out) const override { cg_.save(out); }
  void load(CheckpointIn& in) override { cg_.load(in); }

 private:
  bool due(long step, double t) const { return step % stride_ == 0 && t + 1e-12 >= t0_ && t <= t1_ + 1e-12; }
  // VTK XML ImageData, ASCII: the points of the grid with the fields as point data; tensors as ParaView
  // takes them, 9 components (xx, xy, xz, yx, ...).
  std::string vti(const std::vector<FieldValues>& v) const {
    const FieldPoints& p = cg_.points();
    std::string s =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    s += fmt::format("<ImageData WholeExtent=\"0 {0} 0 {1} 0 0\" Origin=\"{2} {3} 0\" Spacing=\"{4} {5} 1\">\n"
                     "<Piece Extent=\"0 {0} 0 {1} 0 0\">\n"
                     "<PointData Scalars=\"phi\" Vectors=\"velocity\" Tensors=\"{6}\">\n",
                     p.nx - 1, p.ny - 1, p.origin.x, p.origin.y, p.step.x, p.step.y,
                     stress_ ? "stress" : "kinetic_stress");
    std::vector<double> phi, rho, n, vel, flux, sk, sc, st;
    for (const FieldValues& a : v) {
      phi.push_back(a.phi);
      rho.push_back(a.rho);
      n.push_back(a.n);
      vel.insert(vel.end(), {a.vx, a.vy, 0.0});
      flux.insert(flux.end(), {a.jx, a.jy, 0.0});
      sk.insert(sk.end(), {a.sk_xx, a.sk_xy, 0.0, a.sk_xy, a.sk_yy, 0.0, 0.0, 0.0, 0.0});
      sc.insert(sc.end(), {a.sc_xx, a.sc_xy, 0.0, a.sc_yx, a.sc_yy, 0.0, 0.0, 0.0, 0.0});
      st.insert(st.end(), {a.sk_xx + a.sc_xx, a.sk_xy + a.sc_xy, 0.0, a.sk_xy + a.sc_yx, a.sk_yy + a.sc_yy, 0.0,
                           0.0, 0.0, 0.0});
    }
    data_array(s, "Float64", "phi", 1, phi);
    data_array(s, "Float64", "rho", 1, rho);
    data_array(s, "Float64", "n", 1, n);
    data_array(s, "Float64", "velocity", 3, vel);
    data_array(s, "Float64", "number_flux", 3, flux);
    data_array(s, "Float64", "kinetic_stress", 9, sk);
    if (stress_) {
      data_array(s, "Float64", "contact_stress", 9, sc);
      data_array(s, "Float64", "stress", 9, st);
    }
    s += "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
    return s;
  }
  CoarseGraining cg_;
  std::string region_;
  double dt_, t0_ = 0, t1_ = 0;
  long stride_;
  bool stress_;
  std::string dir_;
};
}  // namespace

std::vector<Vec2> outline(const Bodies& b, int i, int per_arc) {
  std::vector<Vec2> pts;
  const Vec2 c{b.x[i], b.y[i]};
  const double r = b.r[i], h = b.h[i], th = b.th[i];
  const auto arc = [&](Vec2 centre, double a0, double a1, int n) {
    for (int k = 0; k < n; ++k) {
      const double a = a0 + (a1 - a0) * k / n;
      pts.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
  };
  if (b.sides[i] >= 3) {
    const int n = b.sides[i], m = std::max(2, 2 * per_arc / n);
    for (int k = 0; k < n; ++k) {
      const double a = th + 2 * M_PI * k / n;
      arc({c.x + h * std::cos(a), c.y + h * std::sin(a)}, a - M_PI / n, a + M_PI / n, m);
    }
  } else if (h > 0) {
    const Vec2 e{std::cos(th), std::sin(th)};
    arc(c + h * e, th - M_PI / 2, th + M_PI / 2, per_arc);
    arc(c - h * e, th + M_PI / 2, th + 3 * M_PI / 2, per_arc);
  } else {
    arc(c, 0, 2 * M_PI, 2 * per_arc);
  }
  return pts;
}

const Registry<FrameFormat>& frame_formats() {
  static const Registry<FrameFormat> r{
      {"vtk",
       {[](const Params& p, const Engine&, const std::string& dir) -> std::unique_ptr<Writer> {
         return std::make_unique<VtkFrames>(p.measure.frame_interval, dir);
       }},
       "ParaView: frames.pvd and frames/*.vtp (outlines, contacts as lines, walls)"},
      {"csv",
       {[](const Params& p, const Engine&, const std::string& dir) -> std::unique_ptr<Writer> {
         return std::make_unique<CsvFrames>(p.measure.frame_interval, dir);
       }},
       "frames/frame_K.csv (bodies) and frames/frame_K_contacts.csv (contacts)"},
  };
  return r;
}
const Names& frame_format_names() { return frame_formats(); }

void begin_output(const Params& p, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::filesystem::remove(in(dir, "summary.json"));  // a stale summary must never stand for this run
  write_atomic(in(dir, "scene.yaml"), to_yaml(p));
}

std::vector<std::unique_ptr<Writer>> make_writers(const Params& p, Engine& e, const std::string& dir) {
  std::vector<std::unique_ptr<Writer>> w;
  const auto& m = p.measure;
  if (e.records_contacts() && !m.force_times.empty()) w.push_back(std::make_unique<ForcesWriter>(m.force_times, dir));
  if (!m.snapshot_times.empty())
    w.push_back(std::make_unique<SnapshotWriter>(m.snapshot_times, dir, e.records_contacts()));
  if (e.has_energy() && m.energy_interval > 0)
    w.push_back(std::make_unique<EnergyWriter>(e, m.energy_interval, dir));
  if (e.records_contacts() && m.frame_interval > 0)
    for (const std::string& f : m.frame_formats) w.push_back(frame_formats().at(f, "frame format").make(p, e, dir));
  if (m.trajectory_rate > 0) w.push_back(std::make_unique<Trajectories>(m.trajectory_rate, dir));
  if (m.fields.region != "none") {
    if (!e.records_contacts())
      throw SceneError(p.source, "measure.fields", m.fields.region,
                       "must be none for this engine (it records no contacts)");
    w.push_back(std::make_unique<FieldsWriter>(p, e, dir));
  }
  w.push_back(std::make_unique<ExitsWriter>(dir));
  if (m.clog_break > 0) w.push_back(std::make_unique<ClogsWriter>(dir));
  w.push_back(std::make_unique<WallsWriter>(dir));
  w.push_back(std::make_unique<SummaryWriter>(dir));  // last
  return w;
}

}  // namespace exitflow
