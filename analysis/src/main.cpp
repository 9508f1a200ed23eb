// exitflow-fit: power-law fits of Q vs D/d from the per-run CSV that the pipeline writes
// (data/<experiment>_runs.csv, one row per simulation run).
//
//   exitflow-fit --in RUNS.csv --json OUT.json [--csv OUT.csv] [--group COL] [--x COL] [--y COL]
//                [--yerr COL] [--status-col COL --keep VALUE] [--bootstrap N] [--seed N]
//                [--fixed-beta B]
//
// Rows are grouped by --group (one fit per series, e.g. per mu), then by --x (one point per exit
// width, the seeds of that width pooled); rows whose --status-col is not --keep are left out.
// The four models of fit.hpp are fitted to every group (beverloo_fixed and janda with beta = --fixed-beta,
// default 3/2); a model with as many parameters as widths is refused (converged false, message).
// Exit status: 0 ok, 2 bad usage or input.
#include "exitflow_fit/fit.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using exitflow_fit::FitResult;
using exitflow_fit::Interval;
using exitflow_fit::Model;
using exitflow_fit::Point;

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur), cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

struct Options {
  std::string in, json, csv;
  std::string group = "value", x = "D_over_d", y = "flow_rate", yerr = "flow_rate_stderr";
  std::string status_col = "status", keep = "ok";
  int bootstrap = 2000;
  std::uint64_t seed = 1;
  double fixed_beta = exitflow_fit::kBeverlooBeta2D;  // beta0 of the beverloo_fixed and janda models
};

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string json_interval(const std::optional<Interval>& i) {
  if (!i) return "null";
  return "[" + json_number(i->lo) + ", " + json_number(i->hi) + "]";
}

std::string csv_number(double v) { return std::isfinite(v) ? json_number(v) : ""; }
std::string csv_lo(const std::optional<Interval>& i) { return i ? csv_number(i->lo) : ""; }
std::string csv_hi(const std::optional<Interval>& i) { return i ? csv_number(i->hi) : ""; }

int usage(const std::string& why) {
  std::cerr << "exitflow-fit: " << why << "\n"
            << "usage: exitflow-fit --in RUNS.csv --json OUT.json [--csv OUT.csv] [--group COL]\n"
               "       [--x COL] [--y COL] [--yerr COL] [--status-col COL --keep VALUE]\n"
               "       [--bootstrap N] [--seed N] [--fixed-beta B]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
        return argv[++i];
      };
      if (a == "--in") o.in = next();
      else if (a == "--json") o.json = next();
      else if (a == "--csv") o.csv = next();
      else if (a == "--group") o.group = next();
      else if (a == "--x") o.x = next();
      else if (a == "--y") o.y = next();
      else if (a == "--yerr") o.yerr = next();
      else if (a == "--status-col") o.status_col = next();
      else if (a == "--keep") o.keep = next();
      else if (a == "--bootstrap") o.bootstrap = std::stoi(next());
      else if (a == "--seed") o.seed = std::stoull(next());
      else if (a == "--fixed-beta") o.fixed_beta = std::stod(next());
      else if (a == "-h" || a == "--help") return usage("help"), 0;
      else throw std::invalid_argument("unknown argument " + a);
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  if (o.in.empty() || o.json.empty()) return usage("--in and --json are required");
  if (!(std::isfinite(o.fixed_beta) && o.fixed_beta > 0))
    return usage("--fixed-beta must be a finite number > 0, got " + std::to_string(o.fixed_beta));

  std::ifstream f(o.in);
  if (!f) return usage("cannot read " + o.in);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(f, line))
    if (!line.empty() && line[0] != '#') {
      header = split_csv_line(line);
      break;
    }
  auto col = [&](const std::string& name, bool required) -> int {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    if (required) throw std::invalid_argument(o.in + ": no column '" + name + "'");
    return -1;
  };
  int cg, cx, cy, ce, cs;
  try {
    cg = col(o.group, true), cx = col(o.x, true), cy = col(o.y, true);
    ce = col(o.yerr, false), cs = col(o.status_col, false);
  } catch (const std::exception& e) {
    return usage(e.what());
  }

  // group -> x -> point; std::map keeps groups and widths sorted.
  std::map<std::string, std::map<double, Point>> data;
  std::vector<std::string> group_order;
  int lineno = 1, skipped = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const auto c = split_csv_line(line);
    auto field = [&](int i) { return i >= 0 && i < static_cast<int>(c.size()) ? c[i] : std::string(); };
    if (cs >= 0 && field(cs) != o.keep) {
      ++skipped;
      continue;
    }
    try {
      const double x = std::stod(field(cx)), y = std::stod(field(cy));
      const std::string g = field(cg);
      if (!data.count(g)) group_order.push_back(g);
      Point& p = data[g][x];
      p.x = x;
      p.y.push_back(y);
      if (ce >= 0 && !field(ce).empty()) p.y_stderr.push_back(std::stod(field(ce)));
    } catch (const std::exception&) {
      std::cerr << "exitflow-fit: " << o.in << ":" << lineno << ": not a number, row skipped\n";
      ++skipped;
    }
  }

  std::ostringstream js, cs_out;
  js << "{\n  \"input\": " << json_string(o.in) << ",\n  \"x\": " << json_string(o.x)
     << ",\n  \"y\": " << json_string(o.y) << ",\n  \"rows_skipped\": " << skipped
     << ",\n  \"bootstrap\": " << o.bootstrap << ",\n  \"fixed_beta\": " << json_number(o.fixed_beta)
     << ",\n  \"ci_level\": 0.95,\n  \"fits\": [";
  cs_out << "group,model,converged,C,beta,k,C_se,beta_se,k_se,beta_lo_cov,beta_hi_cov,"
            "beta_lo_boot,beta_hi_boot,k_lo_cov,k_hi_cov,chi2,dof,n_points,x_min,x_max,boot_ok,"
            "a1,a2,a1_se,a2_se\n";
  bool first = true;
  for (const auto& g : group_order) {
    std::vector<Point> pts;
    for (const auto& [x, p] : data[g]) pts.push_back(p);
    for (Model m : {Model::power, Model::beverloo, Model::beverloo_fixed, Model::janda}) {
      const FitResult r = exitflow_fit::fit_with_bootstrap(m, pts, o.bootstrap, o.seed, o.fixed_beta);
      js << (first ? "\n" : ",\n") << "    {\"group\": " << json_string(g)
         << ", \"model\": " << json_string(exitflow_fit::model_name(m))
         << ", \"converged\": " << (r.converged ? "true" : "false")
         << ", \"beta_fixed\": " << (m == Model::beverloo_fixed || m == Model::janda ? "true" : "false")
         << ", \"message\": " << json_string(r.message) << ",\n     \"C\": " << json_number(r.C)
         << ", \"beta\": " << json_number(r.beta) << ", \"k\": " << json_number(r.k)
         << ", \"C_se\": " << json_number(r.C_se) << ", \"beta_se\": " << json_number(r.beta_se)
         << ", \"k_se\": " << json_number(r.k_se) << ",\n     \"C_ci_cov\": " << json_interval(r.C_ci)
         << ", \"beta_ci_cov\": " << json_interval(r.beta_ci)
         << ", \"k_ci_cov\": " << json_interval(r.k_ci)
         << ",\n     \"C_ci_boot\": " << json_interval(r.C_boot)
         << ", \"beta_ci_boot\": " << json_interval(r.beta_boot)
         << ", \"k_ci_boot\": " << json_interval(r.k_boot) << ", \"boot_ok\": " << r.boot_ok
         << ",\n     \"a1\": " << json_number(r.a1) << ", \"a2\": " << json_number(r.a2)
         << ", \"a1_se\": " << json_number(r.a1_se) << ", \"a2_se\": " << json_number(r.a2_se)
         << ", \"a1_ci_cov\": " << json_interval(r.a1_ci) << ", \"a2_ci_cov\": " << json_interval(r.a2_ci)
         << ",\n     \"chi2\": " << json_number(r.chi2) << ", \"dof\": " << r.dof
         << ", \"n_points\": " << r.n_points << ", \"x_min\": " << json_number(r.x_min)
         << ", \"x_max\": " << json_number(r.x_max) << "}";
      first = false;
      cs_out << g << ',' << exitflow_fit::model_name(m) << ',' << (r.converged ? 1 : 0) << ','
             << csv_number(r.C) << ',' << csv_number(r.beta) << ',' << csv_number(r.k) << ','
             << csv_number(r.C_se) << ',' << csv_number(r.beta_se) << ',' << csv_number(r.k_se) << ','
             << csv_lo(r.beta_ci) << ',' << csv_hi(r.beta_ci) << ',' << csv_lo(r.beta_boot) << ','
             << csv_hi(r.beta_boot) << ',' << csv_lo(r.k_ci) << ',' << csv_hi(r.k_ci) << ','
             << csv_number(r.chi2) << ',' << r.dof << ',' << r.n_points << ',' << csv_number(r.x_min)
             << ',' << csv_number(r.x_max) << ',' << r.boot_ok << ',' << csv_number(r.a1) << ','
             << csv_number(r.a2) << ',' << csv_number(r.a1_se) << ',' << csv_number(r.a2_se) << '\n';
    }
  }
  js << "\n  ]\n}\n";

  auto write = [](const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << text;
      if (!out) return false;
    }
    return std::rename(tmp.c_str(), path.c_str()) == 0;
  };
  if (!write(o.json, js.str())) return usage("cannot write " + o.json);
  if (!o.csv.empty() && !write(o.csv, cs_out.str())) return usage("cannot write " + o.csv);
  return 0;
}
