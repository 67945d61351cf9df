// svd_collapse: the paper's row removal without the PUMA analytic directions. The task is
// expressed in homogeneous coordinates x_h = H x, H = diag(I/L, I) (all rows in rad/s), and
// rotated by the left singular vectors of J_h = H J_0 = U S V^T: the task rows become
// U^T H J_0 = S V^T, with F* and J'q' transformed by the same T = U^T H. Rows whose singular
// value is below sigma_enter (hysteresis sigma_exit) are removed and OSC runs on the rest.
// U mixes translation and rotation; that is fine for OSC because Lambda = (T J A^-1 J^T T^T)^-1
// is then expressed in the same mixed coordinates as the rows of T F*, and with nothing removed
// Gamma = (TJ)^T (T M T^T)^-1 T f = J^T M^-1 f for any invertible T: exactly osc_plain.
// decomposition = inertia uses the eigenvectors of J_h A^-1 J_h^T instead (the directions of
// small task-space mobility), with "singular values" sqrt(lambda_i trace(A) / 6).
// out.singular: detector = measures reports the PUMA's eq. 6 detector (reporting only; the
// potentials read it); on an arm without the PUMA geometry those measures mean nothing, so
// detector = sigma_min (auto's choice there; measures is refused by name) reports no PUMA flag:
// the singular state is then rows_removed, sigma_min and mode, from the singular values alone.
// Section 8: decide() asks the host to re-anchor the reference on every change of the count of
// removed directions (rise: entry, fall: exit) and, blended, when the count of weight-1
// directions first falls after a rise of the removed count.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "opspace/math/collapse.hpp"
#include "opspace/plugin/detector_params.hpp"
#include "opspace/plugin/strategy_util.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace::strategies {

class SvdCollapse final : public Strategy {
 public:
  struct Config {
    double length_m = 0.5;
    bool inertia = false;                  ///< decomposition: inertia (true) or svd.
    SingularityThresholds th{0.04, 0.06};  ///< sigma_enter, sigma_exit.
    bool blend = false;
    double blend_damping = 1.0;
    bool restart_on_exit = true, restart_on_entry = true;
    OscFallback fallback;
    SingularityDetectorConfig detector;  ///< reporting only: out.singular for the potentials.
    enum class Report { kAuto, kMeasures, kSigma } report = Report::kAuto;  ///< key detector.
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }
  void configure(const Params& params, const Model& model) override;
  void reset() override;
  void decide(const DecisionInput& in, StrategyDecision& decision) override;
  void compute(const StrategyInput& in, StrategyOutput& out) override;

  /// Singular values (descending) and left singular vectors of the last decide().
  const Vec6& sigma() const { return sigma_; }
  const Mat6& U() const { return U_; }

 private:
  void decompose(const Data& data);

  SingularityDetector detector_;  // reporting only: out.singular for the potentials
  bool measures_ = true;          // report the eq. 6 detector's flags (else none)
  SingularitySet singular_;       // decide's detector state, used by compute
  Eigen::JacobiSVD<Mat6> svd_;
  Eigen::SelfAdjointEigenSolver<Mat6> eig_;
  CollapseSpec spec_;
  CollapseWorkspace ws_;
  Mat6 H_ = Mat6::Identity(), U_ = Mat6::Identity();
  Vec6 sigma_ = Vec6::Zero();
  int removed_ = 0;            // switched: directions removed (hysteresis on the count)
  int full_ = 0;               // blended: directions of weight 1 (sigma <= sigma_enter)
  bool weight_armed_ = false;  // blended: a weight-1 fall may still re-anchor (see decide)
  Config c_;
};

}  // namespace opspace::strategies
