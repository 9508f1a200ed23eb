// exitflow-render: a movie of one run from its CSV frames (docs/outputs.md): an MP4 (H.264), a poster
// PNG (one frame) and a small animated GIF.
//
//   exitflow-render RUN_DIR --mp4 M.mp4 --poster P.png --gif G.gif [--color speed|force] [--size 480]
//                   [--fps 25] [--start exit] [--duration 6] [--stats S.json]     (--help: every option)
//
// Why Cairo: it rasterises in-process (true shapes are a few arcs per particle, a frame takes
// milliseconds), and the pixels go straight down one pipe into one ffmpeg; a plotting program such as
// gnuplot would be a process and a file per frame. ffmpeg (libx264) only encodes.
//
// What a frame shows: every particle with its true shape (stadium = segment swept by a disk,
// polygon = rounded regular polygon, disk), coloured by speed or by the sum of its contact-force
// magnitudes; the contact forces as black lines between the centres (to the contact point on a wall),
// width proportional to the force as in Fig. 1; the walls; the exit (red); a clock and the running
// count of exits (rows of exits.csv up to the frame's time).
//
// Every output is written to NAME.tmp and renamed when complete: a killed render leaves no file that
// looks finished.
#include <cairo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fs = std::filesystem;

namespace {

// ---- reading the CSV files -------------------------------------------------------------------

// A CSV file with a header row, read as numbers; errors name the file, the line and the column.
struct Table {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return static_cast<int>(k);
    throw std::runtime_error(fmt::format("{}: no column '{}' (header: {})", file, name, fmt::join(header, ",")));
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t a = 0;
  for (;;) {
    const size_t b = line.find(',', a);
    out.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}

Table read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  Table t{file, {}, {}};
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file + ": empty (no header row)");
  t.header = split(line);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != t.header.size())
      throw std::runtime_error(
          fmt::format("{}: line {}: {} values, the header has {} columns", file, n, cells.size(), t.header.size()));
    std::vector<double> row(cells.size());
    for (size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      row[k] = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0' || !std::isfinite(row[k]))
        throw std::runtime_error(
            fmt::format("{}: line {}: column '{}': '{}' is not a finite number", file, n, t.header[k], cells[k]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

struct Particle {
  double x, y, theta, r, h;  // m, rad, m (radius of the disk), m (half-length or circumradius)
  int sides;                 // 0: stadium (or disk, h = 0), >= 3: rounded polygon
  double speed, force;       // m/s; N, sum of its contact-force magnitudes
};
struct Contact {
  double x1, y1, x2, y2, f;  // from body i's centre to body j's (or the contact point on a wall); N
};
struct Frame {
  double t = 0;
  std::vector<Particle> particles;
  std::vector<Contact> contacts;
};
struct Wall {
  double x1, y1, x2, y2, r;
};

Frame read_frame(const std::string& bodies_file, const std::string& contacts_file) {
  const Table b = read_csv(bodies_file);
  const int ct = b.column("t"), cid = b.column("id"), cx = b.column("x"), cy = b.column("y"), cth = b.column("theta"),
            cr = b.column("r"), ch = b.column("half_length"), cs = b.column("sides"), cvx = b.column("vx"),
            cvy = b.column("vy");
  Frame f;
  f.t = b.rows.empty() ? NAN : b.rows[0][ct];
  std::map<long, size_t> index;  // body id -> particle
  for (const auto& row : b.rows) {
    const int sides = static_cast<int>(row[cs]);
    if (row[cr] < 0 || row[ch] < 0 || (sides != 0 && sides < 3))
      throw std::runtime_error(fmt::format("{}: body {}: bad shape (r {}, half_length {}, sides {})", bodies_file,
                                           row[cid], row[cr], row[ch], row[cs]));
    index[static_cast<long>(row[cid])] = f.particles.size();
    f.particles.push_back({row[cx], row[cy], row[cth], row[cr], row[ch], sides, std::hypot(row[cvx], row[cvy]), 0.0});
  }
  const Table c = read_csv(contacts_file);
  const int ci = c.column("i"), cj = c.column("j"), ccx = c.column("cx"), ccy = c.column("cy"), cf = c.column("f");
  for (const auto& row : c.rows) {
    const auto body = [&](double id) -> Particle& {
      const auto it = index.find(static_cast<long>(id));
      if (it == index.end())
        throw std::runtime_error(fmt::format("{}: contact with body {}, which is not in {}", contacts_file, id, bodies_file));
      return f.particles[it->second];
    };
    Particle& p = body(row[ci]);
    p.force += row[cf];
    if (row[cj] >= 0) {  // j < 0: wall -1-j, the line ends at the contact point
      Particle& q = body(row[cj]);
      q.force += row[cf];
      f.contacts.push_back({p.x, p.y, q.x, q.y, row[cf]});
    } else {
      f.contacts.push_back({p.x, p.y, row[ccx], row[ccy], row[cf]});
    }
  }
  return f;
}

// DIR/frames/frame_K.csv with its contacts (frame_K_contacts.csv, docs/outputs.md), by K.
std::vector<std::pair<std::string, std::string>> frame_files(const std::string& dir) {
  const fs::path frames = fs::path(dir) / "frames";
  if (!fs::is_directory(frames))
    throw std::runtime_error(frames.string() + ": no such folder (run with measure.frame_interval > 0 and csv in "
                                               "measure.frame_formats)");
  std::map<long, std::pair<std::string, std::string>> byk;
  for (const auto& e : fs::directory_iterator(frames)) {
    const std::string n = e.path().filename().string();  // frame_K.csv, K digits
    const std::string k = n.size() > 10 ? n.substr(6, n.size() - 10) : "";
    if (n.rfind("frame_", 0) != 0 || n.substr(n.size() - 4) != ".csv" || k.empty() ||
        k.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const fs::path contacts = frames / ("frame_" + k + "_contacts.csv");
    if (!fs::exists(contacts)) throw std::runtime_error(e.path().string() + ": its contacts file is missing");
    byk[std::stol(k)] = {e.path().string(), contacts.string()};
  }
  if (byk.empty()) throw std::runtime_error(frames.string() + ": no frame_K.csv files");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& [k, files] : byk) out.push_back(files);
  return out;
}

// ---- drawing ---------------------------------------------------------------------------------

struct Style {
  bool by_force = false;  // colour by force instead of speed
  double cmax = 1;        // m/s or N at the top of the colour scale
  double fref = 1;        // N: a contact line of this force is `wmax` wide (stronger ones are capped)
  double wmax = 0.1;      // m
};

// The view: the walls' extent and every particle of the movie, in metres; pixels per metre.
struct View {
  double x0, y0, x1, y1;
  int width, height;  // px, even (yuv420p needs even sizes)
  double scale(int w) const { return w / (x1 - x0); }
};

// The colour scale: pale yellow (slow, or no force) through orange to dark red, light enough at the
// bottom that the black force lines stay visible over a resting crowd (a dark scale such as viridis hid them).
void colour(double u, double& r, double& g, double& b) {
  static const double stops[5][3] = {{1.0, 0.97, 0.84}, {0.99, 0.82, 0.46}, {0.97, 0.55, 0.24},
                                     {0.84, 0.24, 0.15}, {0.55, 0.04, 0.10}};
  u = std::clamp(u, 0.0, 1.0) * 4;
  const int k = std::min(3, static_cast<int>(u));
  const double a = u - k;
  r = stops[k][0] * (1 - a) + stops[k + 1][0] * a;
  g = stops[k][1] * (1 - a) + stops[k + 1][1] * a;
  b = stops[k][2] * (1 - a) + stops[k + 1][2] * a;
}

// The outline of a particle as a closed path (the same outline as the .vtp files), its disk radius
// r reduced by `inset` (m).
void shape_path(cairo_t* cr, const Particle& p, double inset) {
  const double r = std::max(0.0, p.r - inset);
  cairo_new_sub_path(cr);
  if (p.sides >= 3) {  // rounded regular polygon: an arc of radius r around each vertex
    for (int k = 0; k < p.sides; ++k) {
      const double a = p.theta + 2 * M_PI * k / p.sides;
      cairo_arc(cr, p.x + p.h * std::cos(a), p.y + p.h * std::sin(a), r, a - M_PI / p.sides, a + M_PI / p.sides);
    }
  } else if (p.h > 0) {  // stadium: two half-disks at the ends of the segment
    const double ex = std::cos(p.theta), ey = std::sin(p.theta);
    cairo_arc(cr, p.x + p.h * ex, p.y + p.h * ey, r, p.theta - M_PI / 2, p.theta + M_PI / 2);
    cairo_arc(cr, p.x - p.h * ex, p.y - p.h * ey, r, p.theta + M_PI / 2, p.theta + 3 * M_PI / 2);
  } else {
    cairo_arc(cr, p.x, p.y, r, 0, 2 * M_PI);
  }
  cairo_close_path(cr);
}

// Text at (x, y) px, its right end there if `right`.
void text(cairo_t* cr, double x, double y, double size, const std::string& s, bool right = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, right ? x - e.x_advance : x, y);
  cairo_show_text(cr, s.c_str());
}

// One frame onto a surface `w` px wide (the view's height follows).
void draw(cairo_surface_t* surface, const View& v, const Style& st, const std::vector<Wall>& walls,
          const std::pair<double, double>& exit_gap, const Frame& f, long exits, const std::string& title) {
  cairo_t* cr = cairo_create(surface);
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  const double s = v.scale(w), px = 1 / s;  // px per m; one pixel in metres
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  // metres, y up
  cairo_translate(cr, 0, h);
  cairo_scale(cr, s, -s);
  cairo_translate(cr, -v.x0, -v.y0);

  // Each particle: a dark fill of its outline, then its colour inset by 0.7 px: a border that costs
  // two fills (a stroked border took twice as long as both).
  for (const Particle& p : f.particles) {
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    shape_path(cr, p, 0);
    cairo_fill(cr);
    double r, g, b;
    colour((st.by_force ? p.force : p.speed) / st.cmax, r, g, b);
    shape_path(cr, p, 0.7 * px);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_fill(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const Contact& c : f.contacts) {  // width proportional to the force (Fig. 1)
    const double lw = st.wmax * std::min(c.f / st.fref, 1.0);
    if (lw < 0.05 * px) continue;  // invisible anyway
    cairo_set_line_width(cr, lw);
    cairo_move_to(cr, c.x1, c.y1);
    cairo_line_to(cr, c.x2, c.y2);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.33, 0.33, 0.33);
  for (const Wall& wl : walls) {
    cairo_set_line_width(cr, std::max(2 * wl.r, 3 * px));
    cairo_move_to(cr, wl.x1, wl.y1);
    cairo_line_to(cr, wl.x2, wl.y2);
    cairo_stroke(cr);
  }
  if (exit_gap.first < exit_gap.second) {
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
    cairo_set_line_width(cr, 3 * px);
    cairo_move_to(cr, exit_gap.first, 0);
    cairo_line_to(cr, exit_gap.second, 0);
    cairo_stroke(cr);
  }

  // pixels: the clock, the exit count, the colour bar
  cairo_identity_matrix(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double fs = std::max(8.0, h / 32.0), m = fs * 0.6;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, m, m + fs, fs, fmt::format("t = {:.2f} s   exits: {}", f.t, exits));
  if (!title.empty()) text(cr, m, m + 2.2 * fs, 0.8 * fs, title);
  const double bw = w * 0.25, bh = fs * 0.5, bx = w - bw - m, by = m;
  cairo_pattern_t* grad = cairo_pattern_create_linear(bx, 0, bx + bw, 0);
  for (int k = 0; k <= 8; ++k) {
    double r, g, b;
    colour(k / 8.0, r, g, b);
    cairo_pattern_add_color_stop_rgb(grad, k / 8.0, r, g, b);
  }
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_set_source(cr, grad);
  cairo_fill(cr);
  cairo_pattern_destroy(grad);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_stroke(cr);
  text(cr, bx + bw, by + bh + 0.8 * fs, 0.7 * fs,
       st.by_force ? fmt::format("contact forces 0 - {:.3g} N", st.cmax) : fmt::format("speed 0 - {:.3g} m/s", st.cmax),
       true);
  cairo_destroy(cr);
}

// ---- output ----------------------------------------------------------------------------------

std::string quote(const std::string& s) {  // for the shell of popen
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// An ffmpeg that reads raw frames (Cairo's RGB24 is 32-bit xRGB in native order: bgr0 on little-endian
// machines) from a pipe and writes `out`.tmp in `format`; finish() renames it to `out` if ffmpeg succeeded.
class Encoder {
 public:
  Encoder(const std::string& out, int w, int h, double fps, const std::string& args, const std::string& format)
      : out_(out), tmp_(out + ".tmp") {
    const std::string cmd = fmt::format(
        "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt bgr0 -s {}x{} -r {} -i - {} -f {} {}", w, h, fps,
        args, format, quote(tmp_));
    pipe_ = popen(cmd.c_str(), "w");
    if (!pipe_) throw std::runtime_error("cannot start ffmpeg: " + cmd);
  }
  ~Encoder() {
    if (pipe_) {  // not finished: an error elsewhere
      pclose(pipe_);
      fs::remove(tmp_);
    }
  }
  void write(cairo_surface_t* s) {
    cairo_surface_flush(s);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < h; ++y)
      if (std::fwrite(data + y * stride, 4, w, pipe_) != static_cast<size_t>(w))
        throw std::runtime_error("ffmpeg stopped reading (writing " + out_ + "); its message is above");
  }
  void finish() {
    const int rc = pclose(pipe_);
    pipe_ = nullptr;
    if (rc != 0) {
      fs::remove(tmp_);
      throw std::runtime_error(fmt::format("ffmpeg failed writing {} (status {})", out_, rc));
    }
    fs::rename(tmp_, out_);
  }

 private:
  std::string out_, tmp_;
  FILE* pipe_ = nullptr;
};

cairo_surface_t* surface(int w, int h) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot create a Cairo surface");
  return s;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

int even(double x) { return std::max(2, 2 * static_cast<int>(std::lround(x / 2))); }

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); }

const char* const usage = R"(usage: exitflow-render RUN_DIR [--option value ...]
  RUN_DIR          the run's folder (exitflow run --out DIR, with csv frames)
  --mp4 FILE       MP4 (H.264, yuv420p) of every frame
  --poster FILE    PNG of one frame (--poster-at)
  --gif FILE       small animated GIF (--gif-frames spread over the movie)
  --stats FILE     JSON: frames, pixels, render time per frame, output sizes
  --color C        speed (default) or force (the sum of a particle's contact-force magnitudes)
  --size PX        the longer side of the MP4 and the poster (480)
  --fps F          frames per second of the MP4 (25): real time if the run's frame_interval is 1/F
  --start T        s, the first frame's time (0); 'exit': 0.5 s before the first exit (exits.csv)
  --duration S     s of simulated time from --start; 0 (default) = to the last frame
  --poster-at U    the poster frame as a fraction of the movie (0.5)
  --gif-size PX    the longer side of the GIF (240)
  --gif-frames N   frames in the GIF (30)
  --gif-fps F      frames per second of the GIF (10)
  --title TEXT     a line under the clock
)";

// The command line: RUN_DIR and `--name value` pairs, each name one of `usage`, with its default.
struct Options {
  std::string dir;
  std::map<std::string, std::string> v{{"mp4", ""},       {"poster", ""},        {"gif", ""},        {"stats", ""},
                                       {"color", "speed"}, {"size", "480"},      {"fps", "25"},      {"start", "0"},
                                       {"duration", "0"},  {"poster-at", "0.5"}, {"gif-size", "240"},
                                       {"gif-frames", "30"}, {"gif-fps", "10"},  {"title", ""}};
  void parse(int argc, char** argv) {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "-h" || a == "--help") throw std::invalid_argument("");
      if (a.rfind("--", 0) != 0) {
        if (!dir.empty()) throw std::invalid_argument("two run folders: " + dir + " and " + a);
        dir = a;
        continue;
      }
      if (!v.count(a.substr(2))) throw std::invalid_argument("unknown option " + a);
      if (k + 1 == argc) throw std::invalid_argument(a + " needs a value");
      v[a.substr(2)] = argv[++k];
    }
    if (dir.empty()) throw std::invalid_argument("no run folder");
    if (v["color"] != "speed" && v["color"] != "force")
      throw std::invalid_argument("--color: '" + v["color"] + "' is neither speed nor force");
  }
  const std::string& text(const std::string& key) const { return v.at(key); }
  double number(const std::string& key, double lo, double hi) const {
    const std::string& s = v.at(key);
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || *end || !(x >= lo && x <= hi))
      throw std::invalid_argument(fmt::format("--{}: '{}' is not a number in [{}, {}]", key, s, lo, hi));
    return x;
  }
};

// A flat JSON object of numbers and strings, in the order given (the --stats file).
struct Stats {
  std::vector<std::pair<std::string, std::string>> items;
  void add(const std::string& k, double x) { items.emplace_back(k, fmt::format("{}", x)); }
  void add(const std::string& k, const std::string& s) {
    std::string q;
    for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    items.emplace_back(k, "\"" + q + "\"");
  }
  double get(const std::string& k) const {
    for (const auto& [key, val] : items)
      if (key == k) return std::stod(val);
    return NAN;
  }
  std::string json() const {
    std::string s = "{\n";
    for (size_t i = 0; i < items.size(); ++i)
      s += fmt::format("  \"{}\": {}{}\n", items[i].first, items[i].second, i + 1 < items.size() ? "," : "");
    return s + "}\n";
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // an ffmpeg that dies makes fwrite fail with a message, not kill us
  Options o;
  try {
    o.parse(argc, argv);
  } catch (const std::invalid_argument& e) {  // empty: --help
    fmt::print(e.what()[0] ? stderr : stdout, "{}{}", e.what()[0] ? fmt::format("exitflow-render: {}\n", e.what()) : "",
               usage);
    return e.what()[0] ? 2 : 0;
  }
  try {
    const std::string &dir = o.dir, &mp4 = o.text("mp4"), &poster = o.text("poster"), &gif = o.text("gif"),
                      &stats = o.text("stats"), &color = o.text("color"), &start = o.text("start"),
                      &title = o.text("title");
    const int size = static_cast<int>(o.number("size", 16, 8192)), gif_size = static_cast<int>(o.number("gif-size", 16, 2048)),
              gif_frames = static_cast<int>(o.number("gif-frames", 1, 1000));
    const double fps = o.number("fps", 1e-3, 1000), gif_fps = o.number("gif-fps", 1e-3, 100),
                 duration = o.number("duration", 0, 1e9), poster_at = o.number("poster-at", 0, 1);
    const auto t_read = Clock::now();
    // walls.csv and exits.csv
    std::vector<Wall> walls;
    {
      const Table t = read_csv((fs::path(dir) / "walls.csv").string());
      const int a = t.column("x1"), b = t.column("y1"), c = t.column("x2"), d = t.column("y2"), r = t.column("r");
      for (const auto& row : t.rows) walls.push_back({row[a], row[b], row[c], row[d], row[r]});
    }
    if (walls.empty()) throw std::runtime_error(dir + "/walls.csv: no walls");
    std::vector<double> exit_times;
    {
      const Table t = read_csv((fs::path(dir) / "exits.csv").string());
      const int c = t.column("t");
      for (const auto& row : t.rows) exit_times.push_back(row[c]);
      std::sort(exit_times.begin(), exit_times.end());
    }
    // The exit: the gap around x = 0 between the walls that lie on y = 0 (exits.csv counts crossings of y = 0).
    std::pair<double, double> gap{-INFINITY, INFINITY};
    bool floor = false;
    for (const Wall& w : walls)
      if (std::abs(w.y1) < 1e-9 && std::abs(w.y2) < 1e-9) {
        floor = true;
        const double lo = std::min(w.x1, w.x2), hi = std::max(w.x1, w.x2);
        if (hi <= 0) gap.first = std::max(gap.first, hi);
        if (lo >= 0) gap.second = std::min(gap.second, lo);
      }
    if (!floor || !std::isfinite(gap.first) || !std::isfinite(gap.second)) gap = {0, 0};  // none drawn

    double t0 = 0;
    if (start == "exit") {
      t0 = exit_times.empty() ? 0 : std::max(0.0, exit_times.front() - 0.5);
    } else {
      char* end = nullptr;
      t0 = std::strtod(start.c_str(), &end);
      if (start.empty() || *end) throw std::runtime_error("--start: '" + start + "' is neither a time (s) nor 'exit'");
    }

    // The frames of the movie. A frame without particles (all have left) takes the time of the one before.
    std::vector<Frame> frames;
    double last_t = -INFINITY;
    for (const auto& [bodies, contacts] : frame_files(dir)) {
      Frame f = read_frame(bodies, contacts);
      if (std::isnan(f.t)) f.t = last_t;
      last_t = f.t;
      if (f.t + 1e-9 < t0) continue;
      if (duration > 0 && f.t > t0 + duration + 1e-9) break;
      frames.push_back(std::move(f));
    }
    if (frames.empty()) throw std::runtime_error(fmt::format("{}/frames: no frame in [{}, {}] s", dir, t0, t0 + duration));
    const double read_ms = ms_since(t_read);

    // One view and one colour scale for the whole movie, so that frames compare.
    View v{INFINITY, INFINITY, -INFINITY, -INFINITY, 0, 0};
    const auto grow = [&](double x, double y, double r) {
      v.x0 = std::min(v.x0, x - r), v.x1 = std::max(v.x1, x + r), v.y0 = std::min(v.y0, y - r), v.y1 = std::max(v.y1, y + r);
    };
    for (const Wall& w : walls) {
      if (std::abs(w.y1) < 1e-9 || std::abs(w.y2) < 1e-9) grow(w.x1, w.y1, w.r), grow(w.x2, w.y2, w.r);  // the floor
    }
    std::vector<double> colours, forces;
    double rmin = INFINITY;
    for (const Frame& f : frames) {
      for (const Particle& p : f.particles) {
        grow(p.x, p.y, p.r + p.h);
        colours.push_back(color == "force" ? p.force : p.speed);
        rmin = std::min(rmin, p.r);
      }
      for (const Contact& c : f.contacts) forces.push_back(c.f);
    }
    const double margin = 0.03 * std::max(v.x1 - v.x0, v.y1 - v.y0);
    v.x0 -= margin, v.x1 += margin, v.y0 -= margin, v.y1 += margin;
    v.y1 += 0.1 * (v.y1 - v.y0);  // room for the clock above the particles
    const double aspect = (v.y1 - v.y0) / (v.x1 - v.x0);
    v.width = aspect > 1 ? even(size / aspect) : even(size);
    v.height = aspect > 1 ? even(size) : even(size * aspect);
    v.y1 = v.y0 + (v.x1 - v.x0) * v.height / v.width;  // exact pixel aspect after rounding to even sizes
    Style st;
    st.by_force = color == "force";
    st.cmax = std::max(1e-12, quantile(colours, 0.98));  // the top 2 % saturate: one fast particle does not wash out the rest
    st.fref = std::max(1e-12, quantile(forces, 0.99));
    st.wmax = std::isfinite(rmin) ? rmin : 0.05;  // the strongest lines as wide as the smallest radius
    const auto exits_at = [&](double t) {
      return static_cast<long>(std::upper_bound(exit_times.begin(), exit_times.end(), t) - exit_times.begin());
    };
    const int n = static_cast<int>(frames.size());

    Stats j;
    j.add("run", dir), j.add("frames", n), j.add("t_start", frames.front().t), j.add("t_end", frames.back().t);
    j.add("fps", fps), j.add("width", v.width), j.add("height", v.height), j.add("color", color);
    j.add("color_max", st.cmax), j.add("force_ref", st.fref), j.add("read_ms_per_frame", read_ms / n);
    if (!mp4.empty()) {
      cairo_surface_t* s = surface(v.width, v.height);
      const auto t_all = Clock::now();
      double draw_ms = 0;
      Encoder enc(mp4, v.width, v.height, fps, "-c:v libx264 -preset medium -crf 23 -pix_fmt yuv420p -movflags +faststart",
                  "mp4");
      for (const Frame& f : frames) {
        const auto t_draw = Clock::now();
        draw(s, v, st, walls, gap, f, exits_at(f.t), title);
        draw_ms += ms_since(t_draw);
        enc.write(s);
      }
      enc.finish();
      cairo_surface_destroy(s);
      j.add("draw_ms_per_frame", draw_ms / n);
      j.add("mp4_ms_per_frame", ms_since(t_all) / n);  // drawing + encoding, until ffmpeg has finished
      j.add("mp4_bytes", fs::file_size(mp4));
      j.add("mp4_seconds", n / fps);
    }
    if (!poster.empty()) {
      cairo_surface_t* s = surface(v.width, v.height);
      const Frame& f = frames[std::min(n - 1, static_cast<int>(poster_at * n))];
      draw(s, v, st, walls, gap, f, exits_at(f.t), title);
      const std::string tmp = poster + ".tmp";
      if (cairo_surface_write_to_png(s, tmp.c_str()) != CAIRO_STATUS_SUCCESS) {
        fs::remove(tmp);
        throw std::runtime_error("cannot write " + tmp);
      }
      fs::rename(tmp, poster);
      cairo_surface_destroy(s);
      j.add("poster_time", f.t);
      j.add("poster_bytes", fs::file_size(poster));
    }
    if (!gif.empty()) {  // a few frames spread over the movie, one palette for all (palettegen)
      const double k = static_cast<double>(gif_size) / std::max(v.width, v.height);
      const int w = even(v.width * k), h = even(v.height * k), m = std::min(gif_frames, n);
      cairo_surface_t* s = surface(w, h);
      Encoder enc(gif, w, h, gif_fps, "-vf 'split[a][b];[a]palettegen=max_colors=64[p];[b][p]paletteuse' -loop 0", "gif");
      for (int i = 0; i < m; ++i) {
        const Frame& f = frames[m > 1 ? static_cast<size_t>(std::lround(i * (n - 1.0) / (m - 1))) : 0];
        draw(s, v, st, walls, gap, f, exits_at(f.t), "");
        enc.write(s);
      }
      enc.finish();
      cairo_surface_destroy(s);
      j.add("gif_frames", m);
      j.add("gif_bytes", fs::file_size(gif));
    }

    fmt::print("{}: {} frames, t = {:.2f} .. {:.2f} s, {}x{} px; read {:.2f} ms/frame", dir, n, frames.front().t,
               frames.back().t, v.width, v.height, read_ms / n);
    if (!mp4.empty())
      fmt::print(", draw {:.2f} ms/frame, draw + encode {:.2f} ms/frame\n  {}: {} bytes", j.get("draw_ms_per_frame"),
                 j.get("mp4_ms_per_frame"), mp4, j.get("mp4_bytes"));
    if (!poster.empty()) fmt::print("\n  {}: {} bytes", poster, j.get("poster_bytes"));
    if (!gif.empty()) fmt::print("\n  {}: {} bytes", gif, j.get("gif_bytes"));
    fmt::print("\n");
    if (!stats.empty()) {
      std::ofstream out(stats + ".tmp");
      out << j.json();
      out.close();
      if (!out) throw std::runtime_error("cannot write " + stats + ".tmp");
      fs::rename(stats + ".tmp", stats);
    }
  } catch (const std::invalid_argument& e) {  // an option's value
    fmt::print(stderr, "exitflow-render: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "exitflow-render: {}\n", e.what());
    return 1;
  }
  return 0;
}
