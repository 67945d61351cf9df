// `opspace model`: the controller model's quantities at one state.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "commands.hpp"
#include "data_dir.hpp"
#include "opspace/config/json_writer.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/singular_values.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace::cli {

std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& opt) {
  std::string s = text;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
      throw ConfigError("option " + opt + ": expected a finite number, got '" + tok + "'");
    v.push_back(x);
  }
  if (v.size() != n)
    throw ConfigError("option " + opt + ": expected " + std::to_string(n) + " numbers, got " +
                      std::to_string(v.size()));
  return v;
}

namespace {

struct ModelOptions {
  std::string robot = dataPath("robots/puma560/puma560.yaml");
  std::string q, qd;
  double length_m = 1.0;  // as trace.csv's sigma_min (closed_loop.cpp)
  bool json = false;
  bool degrees = false;
};

Vec6 toVec6(const std::vector<double>& v, double scale) {
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)] * scale;
  return out;
}

void printMatrix(const char* name, const Eigen::MatrixXd& m) {
  std::printf("%s =\n", name);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) std::printf(" %12.6f", m(r, c));
    std::printf("\n");
  }
}

/// What `opspace model` prints at one state.
struct ModelReport {
  const RobotDescription& desc;
  const Model& model;
  const Data& data;
  bool have_qd;
  double length_m;
  Vec6 sigma;        ///< Singular values of diag(I/L, I) J, largest first.
  std::string puma;  ///< pumaGeometryMismatch: "" on a PUMA-structured arm.
};

void printJson(const ModelReport& r) {
  const Data& data = r.data;
  JsonWriter w(12);
  w.beginObject();
  w.key("robot").value(r.desc.name);
  w.key("q").value(Eigen::VectorXd(data.q));
  if (r.have_qd) w.key("qd").value(Eigen::VectorXd(data.qd));
  w.key("T").matrix(data.T_0c.matrix());
  w.key("frames").beginArray();  // ^0T_i, i = 1..6
  for (int i = 1; i <= kDof; ++i) w.matrix(data.T_0[static_cast<std::size_t>(i)].matrix());
  w.endArray();
  w.key("J").matrix(data.J_0);
  w.key("M").matrix(data.A);
  w.key("g").value(Eigen::VectorXd(data.g));
  if (r.have_qd) {
    w.key("b").value(Eigen::VectorXd(data.b));
    w.key("Jdot_qdot").value(Eigen::VectorXd(data.Jdot_qdot_0));
  }
  w.key("singularity").beginObject();
  if (r.puma.empty()) {  // the eq. 6 measures mean something only on a PUMA-structured arm
    const SingularityMeasures s = computeSingularityMeasures(r.model, data.q);
    w.key("head").value(s.head_m);
    w.key("elbow").value(s.elbow_m);
    w.key("wrist").value(s.wrist);
  } else {
    w.key("puma_geometry").value(r.puma);
  }
  w.key("sigma_min").value(r.sigma[5]);
  w.key("sigma_min_length_m").value(r.length_m);
  w.key("singular_values").value(Eigen::VectorXd(r.sigma));
  w.endObject();
  w.key("units").value(
      r.puma.empty() ? "SI: m, rad, kg m^2, N m; T: pose of the wrist centre (R_06, p_04) in {0}"
                     : "SI: m, rad, kg m^2, N m; T: pose of the control point, frame {6}, in {0}");
  w.endObject();
  std::fputs(w.str().c_str(), stdout);
}

void printText(const ModelReport& r) {
  const Data& data = r.data;
  if (r.puma.empty())
    std::printf("robot %s, control point: wrist centre (frame {4} origin), orientation of {6}\n",
                r.desc.name.c_str());
  else
    std::printf("robot %s, control point: frame {6}\n", r.desc.name.c_str());
  printMatrix("T (pose in {0})", data.T_0c.matrix());
  printMatrix("J (6x6, rows vx vy vz wx wy wz, in {0})", data.J_0);
  printMatrix("M = A(q) (kg m^2)", data.A);
  printMatrix("g (N m)", data.g.transpose());
  if (r.have_qd) printMatrix("b (N m)", data.b.transpose());
  if (r.puma.empty()) {
    const SingularityMeasures s = computeSingularityMeasures(r.model, data.q);
    std::printf("singularity measures (eq. 6): head %.6f m, elbow %.6f m, wrist (S5) %.6f\n",
                s.head_m, s.elbow_m, s.wrist);
  } else {
    std::printf("no eq. 6 measures: not PUMA-structured (%s)\n", r.puma.c_str());
  }
  printMatrix("singular values of diag(I/L, I) J", r.sigma.transpose());
  std::printf("sigma_min of diag(I/L, I) J, L = %g m: %.6g\n", r.length_m, r.sigma[5]);
}

void runModel(const ModelOptions& o) {
  const RobotDescription desc = loadRobotDescription(o.robot);
  const double scale = o.degrees ? M_PI / 180.0 : 1.0;
  const Vec6 q = toVec6(parseNumbers(o.q, 6, "--q"), scale);
  const bool have_qd = !o.qd.empty();
  const Vec6 qd = have_qd ? toVec6(parseNumbers(o.qd, 6, "--qd"), scale) : Vec6::Zero();
  const Model model(desc);
  Data data(model);
  computeAll(model, data, q, qd);
  const ModelReport r{desc,
                      model,
                      data,
                      have_qd,
                      o.length_m,
                      computeJacobianSingularValues(data, o.length_m),
                      pumaGeometryMismatch(model)};
  if (o.json)
    printJson(r);
  else
    printText(r);
}

}  // namespace

void registerModelCommand(CLI::App& app) {
  auto opts = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand(
      "model", "Print the controller model's T, frames, J, A(q), g, b, singular values");
  cmd->add_option("--robot", opts->robot, "Robot description (YAML or URDF)")
      ->capture_default_str();
  cmd->add_option("--q", opts->q, "Six joint angles, \"q1 ... q6\" (rad)")->required();
  cmd->add_option("--qd", opts->qd, "Six joint speeds (rad/s); adds b and J'q'");
  cmd->add_option("--length-m", opts->length_m,
                  "L of sigma_min: the linear rows of J divided by L (m), as trace.csv's")
      ->check(CLI::Range(1e-3, 1e3))
      ->capture_default_str();
  cmd->add_flag("--deg", opts->degrees, "--q and --qd are in degrees (and deg/s)");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts] { runModel(*opts); });
}

}  // namespace opspace::cli
