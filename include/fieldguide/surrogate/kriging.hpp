// Universal kriging in the formulation of the DACE toolbox (Lophaven,
// Nielsen, Søndergaard, IMM-TR-2002-12; docs/methods.md §6): sites and
// responses normalized by mean and standard deviation (divisor m − 1), a
// polynomial trend of degree 0, 1 or 2, a product correlation model, β by
// generalized least squares through the Cholesky factor of R and a QR of
// C⁻¹F, and θ by maximum likelihood, i.e. min ψ(θ) = σ̂²(θ)·det R(θ)^(1/m),
// with DACE's Hooke–Jeeves box search (or a multi-start refinement of it).
//
// Several responses share the sites, the correlation and θ; each has its own
// β and γ. Prediction needs only the stored sites, β and γ (and, for the MSE,
// the Cholesky factor), with no allocation when given a workspace.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

/// The product correlation models of DACE (correxp, correxpg, corrgauss,
/// corrlin, corrspline, corrcubic); docs/methods.md §6 gives each formula.
enum class Correlation { Exponential, GeneralExponential, Gaussian, Linear, Spline, Cubic };
/// "exponential", "general-exponential", "gaussian", "linear", "spline", "cubic".
std::string to_string(Correlation c);
/// Inverse of to_string; also accepts DACE's names (correxp, corrgauss, ...). Throws Error.
Correlation correlation_from_string(const std::string& name);

/// What to do with sites that coincide (after normalization) [A].
enum class DuplicatePolicy {
  Reject,  ///< DACE's behaviour: an error naming the two rows
  Merge    ///< average the responses of sites closer than merge_tolerance
};

/// θ search: DACE's box search, or that followed by box searches from
/// further starting points spread log-uniformly over [lower, upper].
enum class ThetaSearch { Fixed, BoxMin, MultiStart };

/// A fit ended by KrigingOptions::stop_requested: no model exists. An Error
/// of its own so that callers that treat a failed fit as a result (law
/// selection scores such a candidate as ∞) pass a stop on instead.
class KrigingFitStopped : public Error {
 public:
  KrigingFitStopped() : Error("kriging fit stopped by the caller") {}
};

/// How a model is fitted; the defaults are DACE's.
struct KrigingOptions {
  int regression = 1;  ///< polynomial degree 0, 1, 2 (DACE regpoly0/1/2)
  Correlation correlation = Correlation::Gaussian;
  /// θ0, and the box [lower, upper] for the ML search. One value is repeated
  /// for every dimension. General exponential has n + 1 parameters (the last is the power).
  std::vector<double> theta0 = {0.5}, lower = {1e-3}, upper = {10.0};
  ThetaSearch search = ThetaSearch::BoxMin;
  int multistart_points = 8;
  /// Added to R's diagonal. DACE's value (10 + m)·ε when negative.
  double nugget = -1.0;
  DuplicatePolicy duplicates = DuplicatePolicy::Reject;
  double merge_tolerance = 1e-12;  ///< in normalized coordinates
  /// Threads for building and factoring R (the fit is bit-identical for any count).
  int threads = 1;
  /// Polled before each ψ evaluation of the θ search; returning true ends
  /// the fit with KrigingFitStopped. How an interactive
  /// host honours Ctrl-C (the Python module); empty: never.
  std::function<bool()> stop_requested;
  void validate(int dims) const;  ///< throws Error naming the bad option
};

/// One evaluation of ψ during the θ search (DACE's perf rows).
struct ThetaTrial {
  std::vector<double> theta;
  double psi;
  int kind;                ///< 1 start, 2 explore, 3 move; negative = rejected
  double condition = 0.0;  ///< (max/min Cholesky pivot)², a lower bound on κ₂(R)
};

/// What the fit did: the θ found, ψ there, the search trace, warnings.
struct KrigingFitSummary {
  std::vector<double> theta;
  double psi = 0.0;
  int evaluations = 0;
  std::vector<ThetaTrial> trace;
  int merged_sites = 0;
  double condition = 0.0;             ///< lower bound on κ₂(R) at the fitted θ
  std::vector<std::string> warnings;  ///< e.g. a nearly singular R
  double seconds = 0.0;
};

/// A fitted universal kriging predictor of ν responses over n inputs. Cheap
/// to copy (the MSE factors are shared); predict() is const and thread-safe
/// given one Workspace per thread.
class KrigingModel {
 public:
  /// Fits to sites (m × n, one row per site) and responses (m × ν).
  /// Throws Error (with a hint) for bad shapes, non-finite data, duplicate
  /// sites under Reject, more trend terms than sites, or no θ with a
  /// positive-definite R (the message gives R's condition estimate).
  static KrigingModel fit(const Eigen::MatrixXd& sites, const Eigen::MatrixXd& responses,
                          const KrigingOptions& options, KrigingFitSummary* summary = nullptr);

  int dims() const { return static_cast<int>(site_mean_.size()); }           ///< n inputs
  int responses() const { return static_cast<int>(response_mean_.size()); }  ///< ν
  int sites() const { return static_cast<int>(sites_.rows()); }              ///< p (after merging)
  int trend_terms() const { return static_cast<int>(beta_.rows()); }         ///< k
  /// Fitted θ, one per input (general exponential: then the power).
  const std::vector<double>& theta() const { return theta_; }
  /// The correlation model fitted.
  Correlation correlation() const { return correlation_; }
  int regression() const { return regression_; }  ///< trend degree d
  /// β in normalized units (p × ν), σ² unscaled (ν).
  const Eigen::MatrixXd& beta() const { return beta_; }
  const Eigen::VectorXd& sigma2() const { return sigma2_; }
  /// What prediction evaluates, for code generators (see guidance/c_export.hpp):
  /// inputs are normalized as (x − site_mean) / site_std, responses
  /// de-normalized as response_mean + response_std · (βᵀf + γ r).
  const Eigen::VectorXd& site_mean() const { return site_mean_; }
  const Eigen::VectorXd& site_std() const { return site_std_; }
  const Eigen::VectorXd& response_mean() const { return response_mean_; }
  const Eigen::VectorXd& response_std() const { return response_std_; }
  /// Normalized sites, m × n.
  const Eigen::MatrixXd& normalized_sites() const { return sites_; }
  /// γ = R⁻¹(Y − Fβ) per response, ν × m (normalized units).
  Eigen::Transpose<const Eigen::MatrixXd> gamma() const { return gamma_.transpose(); }

  /// Scratch memory so predict() does not allocate; one per thread.
  struct Workspace {
    Eigen::ArrayXd acc, r;
    Eigen::VectorXd f, u;
  };
  Workspace workspace() const;  ///< sized for this model

  /// Prediction at one point (n values) into y (ν values).
  void predict(std::span<const double> x, std::span<double> y, Workspace& ws) const;
  /// The same, allocating (convenient; predict with a workspace in loops).
  /// A point with a non-finite coordinate predicts NaN.
  std::vector<double> predict(std::span<const double> x) const;
  /// Mean squared error of the predictor at x, per response (DACE's MSE).
  std::vector<double> mse(std::span<const double> x) const;
  /// ∂y/∂x at x: ν × n, row-major.
  std::vector<double> gradient(std::span<const double> x) const;

  /// Optional names of the inputs and responses (kept in the model file).
  std::vector<std::string> input_names, response_names;

  /// Bytes of what prediction keeps: sites, γ, β and the normalization.
  std::size_t prediction_memory_bytes() const;

  /// JSON text with a format name and version, validated on load.
  std::string to_json() const;
  /// Throws Error naming `source` and what is wrong (version, sizes, non-finite values).
  static KrigingModel from_json(const std::string& text, const std::string& source);

 private:
  int regression_ = 1;
  Correlation correlation_ = Correlation::Gaussian;
  std::vector<double> theta_;
  Eigen::VectorXd site_mean_, site_std_, response_mean_, response_std_;
  Eigen::MatrixXd sites_;   ///< normalized, m × n (a contiguous column per input)
  Eigen::MatrixXd beta_;    ///< p × ν
  Eigen::MatrixXd gamma_;   ///< γᵀ, m × ν: predict() reads each response's contiguously
  Eigen::VectorXd sigma2_;  ///< ν, unscaled
  double nugget_ = -1.0;
  // For the MSE: lower Cholesky factor of R, C⁻¹F and the QR factor G (p × p);
  // rebuilt from the sites on first use after loading a model file.
  struct MseFactors;
  std::shared_ptr<MseFactors> mse_;
  const MseFactors& mse_factors() const;
};

/// Regression row f(x) of a DACE polynomial (regpoly0/1/2 term order) for normalized x.
void regression_row(int degree, std::span<const double> x, std::span<double> f);
/// k: 1, 1 + n, or (n + 1)(n + 2)/2 terms for degree 0, 1, 2.
int regression_terms(int degree, int dims);

/// DACE's ψ(θ) = Σ σ̂²(θ) · det R(θ)^(1/m) for data already normalized (sites
/// m × n); +∞ when R is not positive definite or C⁻¹F is ill conditioned.
double kriging_psi(const Eigen::MatrixXd& normalized_sites, const Eigen::MatrixXd& normalized_y,
                   int regression, Correlation correlation, std::span<const double> theta,
                   double nugget = -1.0);

/// Column means and standard deviations (divisor m − 1; a zero std becomes 1), as DACE.
void normalization(const Eigen::MatrixXd& data, Eigen::VectorXd& mean, Eigen::VectorXd& stdev);

}  // namespace fieldguide
