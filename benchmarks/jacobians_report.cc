// Turns the JSON output of jacobians_benchmark into the Fig. 2 table, plot and summary:
//   jacobians_report BENCHMARK.json OUT_DIR  ->  OUT_DIR/fig2.csv, fig2.png, summary.json
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "motid/viz/plot.h"

namespace {

// times[method][N] in ns (CPU time per call)
using Table = std::map<std::string, std::map<int, double>>;

Table ReadBenchmarks(const std::string& path) {
  const YAML::Node root = YAML::LoadFile(path);
  Table t;
  for (const YAML::Node& b : root["benchmarks"]) {
    if (b["run_type"] && b["run_type"].as<std::string>() != "iteration") continue;
    const std::string name = b["name"].as<std::string>();  // BM_Method/N
    const size_t slash = name.find('/');
    if (slash == std::string::npos) continue;
    const std::string method = name.substr(3, slash - 3);
    const int n = std::stoi(name.substr(slash + 1));
    double ns = b["cpu_time"].as<double>();
    const std::string unit = b["time_unit"].as<std::string>();
    if (unit == "us") ns *= 1e3;
    if (unit == "ms") ns *= 1e6;
    if (unit == "s") ns *= 1e9;
    t[method][n] = ns;
  }
  return t;
}

// Least-squares slope of log(time) against log(N) for N >= 20.
double Slope(const std::map<int, double>& series) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const auto& [n, ns] : series) {
    if (n < 20) continue;
    const double x = std::log(n), y = std::log(ns);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++m;
  }
  if (m < 2) return NAN;
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

// The time of method at N [ns], NaN when it was not run.
double Time(const Table& t, const std::string& method, int n) {
  const auto m = t.find(method);
  if (m == t.end()) return NAN;
  const auto x = m->second.find(n);
  return x == m->second.end() ? NAN : x->second;
}

double Ratio(const Table& t, const std::string& a, const std::string& b, int n) {
  const auto ia = t.find(a), ib = t.find(b);
  if (ia == t.end() || ib == t.end()) return NAN;
  const auto xa = ia->second.find(n), xb = ib->second.find(n);
  if (xa == ia->second.end() || xb == ib->second.end()) return NAN;
  return xa->second / xb->second;
}

std::string Number(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

void WriteAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: jacobians_report BENCHMARK.json OUT_DIR\n";
    return 2;
  }
  try {
    const Table t = ReadBenchmarks(argv[1]);
    const std::filesystem::path out = argv[2];
    std::filesystem::create_directories(out);
    const std::vector<std::pair<std::string, std::string>> methods = {
        {"cmtm", "TorqueRowCmtm"},
        {"classical", "TorqueRowClassical"},
        {"finite_difference", "TorqueRowFiniteDifference"},
        {"autodiff", "TorqueRowAutoDiff"}};
    // fig2.csv
    std::ostringstream csv;
    csv << "N,cmtm_ns,classical_ns,finite_difference_ns,autodiff_ns,inverse_dynamics_ns,kdl_"
           "inverse_dynamics_ns\n";
    for (const auto& [n, ns] : t.at("TorqueRowCmtm")) {
      csv << n;
      for (const auto& m : methods)
        csv << "," << Number(t.at(m.second).count(n) ? t.at(m.second).at(n) : NAN);
      for (const char* m : {"InverseDynamics", "InverseDynamicsKdl"})
        csv << "," << Number(t.count(m) && t.at(m).count(n) ? t.at(m).at(n) : NAN);
      csv << "\n";
    }
    WriteAtomically(out / "fig2.csv", csv.str());
    // fig2.png
    std::vector<motid::PlotSeries> series;
    for (const auto& [label, name] : methods) {
      motid::PlotSeries s;
      s.label = label;
      for (const auto& [n, ns] : t.at(name)) {
        s.x.push_back(n);
        s.y.push_back(ns * 1e-3);
      }
      series.push_back(s);
    }
    motid::PlotOptions po;
    po.title = "Torque Jacobian of joint 1, serial revolute chain";
    po.x_label = "number of joints N";
    po.y_label = "time per call [us]";
    po.log_x = po.log_y = true;
    motid::WritePlot((out / "fig2.png").string(), series, po);
    // summary.json
    std::ostringstream js;
    js << "{\n  \"cpu\": \"" << CpuModel() << "\",\n  \"slope\": {";
    for (size_t i = 0; i < methods.size(); ++i)
      js << (i ? ", " : "") << "\"" << methods[i].first
         << "\": " << Number(Slope(t.at(methods[i].second)));
    js << "},\n";
    js << "  \"speedup_vs_classical_at_200\": "
       << Number(Ratio(t, "TorqueRowClassical", "TorqueRowCmtm", 200)) << ",\n";
    js << "  \"row_over_id_at_200\": " << Number(Ratio(t, "TorqueRowCmtm", "InverseDynamics", 200))
       << ",\n";
    js << "  \"row_ns_at_200\": "
       << Number(t.at("TorqueRowCmtm").count(200) ? t.at("TorqueRowCmtm").at(200) : NAN) << ",\n";
    js << "  \"full_jacobian_over_id\": {";
    bool first = true;
    for (const auto& [n, ns] : t.at("TorqueJacobianFull")) {
      js << (first ? "" : ", ") << "\""
         << (n == 0 ? std::string("humanoid") : "serial" + std::to_string(n))
         << "\": " << Number(Ratio(t, "TorqueJacobianFull", "InverseDynamics", n));
      first = false;
    }
    js << "},\n  \"full_jacobian_ns\": {";
    first = true;
    for (const auto& [n, ns] : t.at("TorqueJacobianFull")) {
      js << (first ? "" : ", ") << "\""
         << (n == 0 ? std::string("humanoid") : "serial" + std::to_string(n))
         << "\": " << Number(ns);
      first = false;
    }
    js << "},\n  \"id_over_kdl\": {";
    first = true;
    for (const auto& [n, ns] : t.at("InverseDynamicsKdl")) {
      js << (first ? "" : ", ") << "\"serial" << n
         << "\": " << Number(Ratio(t, "InverseDynamics", "InverseDynamicsKdl", n));
      first = false;
    }
    js << "},\n  \"id_ns\": {";
    first = true;
    for (const auto& [n, ns] : t.at("InverseDynamics")) {
      js << (first ? "" : ", ") << "\""
         << (n == 0 ? std::string("humanoid") : "serial" + std::to_string(n))
         << "\": " << Number(ns);
      first = false;
    }
    js << "},\n";
    // The spherical arm against the revolute chain of the same nv, and the regressor against
    // inverse dynamics, each from the same run.
    const auto across = [&](const std::string& method, int a, int b) {
      return Time(t, method, a) / Time(t, method, b);
    };
    const std::pair<const char*, double> comparisons[] = {
        {"spherical5_id_over_serial15_id", across("CompareInverseDynamics", 5, 15)},
        {"spherical5_fk_over_serial15_fk", across("CompareForwardKinematics", 5, 15)},
        {"spherical5_full_jacobian_over_serial15", across("CompareTorqueJacobianFull", 5, 15)},
        {"spherical5_full_jacobian_tangent_over_serial15",
         across("CompareTorqueJacobianFullTangent", 5, 15)},
        {"regressor_over_id", Ratio(t, "Regressor", "CompareInverseDynamics", 0)},
        {"spherical5_regressor_over_id", Ratio(t, "Regressor", "CompareInverseDynamics", 5)}};
    for (size_t i = 0; i < std::size(comparisons); ++i)
      js << "  \"" << comparisons[i].first << "\": " << Number(comparisons[i].second)
         << (i + 1 < std::size(comparisons) ? ",\n" : "\n");
    js << "}\n";
    WriteAtomically(out / "summary.json", js.str());
    std::cout << js.str();
  } catch (const std::exception& e) {
    std::cerr << "jacobians_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
