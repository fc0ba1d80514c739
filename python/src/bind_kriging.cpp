// Kriging and Latin hypercubes from Python, in scikit-learn's manner:
// KrigingModel(...) holds the options, fit(X, Y) returns the model, fitted
// attributes end in '_', predict takes (n_samples, n_features) arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "fieldguide/surrogate/latin_hypercube.hpp"
#include "interruption.hpp"

namespace fieldguide::python {
namespace {

// An enum given as itself or by name (the names of to_string / the CLI).
template <typename Enum>
Enum enum_from(const py::object& value, const char* what, Enum (*from_name)(const std::string&)) {
  if (py::isinstance<py::str>(value)) return from_name(value.cast<std::string>());
  try {
    return value.cast<Enum>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(what) + " must be a name or a fieldguide enum value");
  }
}

std::string read_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open model file '" + path + "'", "check the path");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ThetaSearch search_from_name(const std::string& s) {
  if (s == "fixed") return ThetaSearch::Fixed;
  if (s == "boxmin") return ThetaSearch::BoxMin;
  if (s == "multistart") return ThetaSearch::MultiStart;
  throw Error("search '" + s + "' is not one of fixed, boxmin, multistart");
}
DuplicatePolicy duplicates_from_name(const std::string& s) {
  if (s == "reject") return DuplicatePolicy::Reject;
  if (s == "merge") return DuplicatePolicy::Merge;
  throw Error("duplicates '" + s + "' is not one of reject, merge");
}
StratumPosition position_from_name(const std::string& s) {
  if (s == "random") return StratumPosition::Random;
  if (s == "centre" || s == "center") return StratumPosition::Centre;
  throw Error("position '" + s + "' is not one of random, centre");
}

// θ0 or a bound: one number (every dimension) or one per dimension.
std::vector<double> per_dimension(const py::object& value, const char* what) {
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))
    return {value.cast<double>()};
  return as_vector(value, what);
}

/// The Python-facing model: options until fitted, then a C++ KrigingModel.
struct PyKriging {
  KrigingOptions options;
  std::optional<KrigingModel> model;
  KrigingFitSummary summary;
  bool single_response = false;               // fitted with a 1-D Y: predictions are 1-D too
  mutable KrigingModel::Workspace workspace;  // single-point calls hold the GIL

  const KrigingModel& fitted() const {
    if (!model)
      throw Error("this KrigingModel is not fitted yet",
                  "call fit(X, Y) or KrigingModel.load(path)");
    return *model;
  }
  void adopt(KrigingModel m) {
    model = std::move(m);
    workspace = model->workspace();
  }
};

PyKriging make_kriging(int regression, const py::object& correlation, const py::object& theta0,
                       const py::object& bounds, const py::object& search, const py::object& nugget,
                       const py::object& duplicates, int multistart_points, int threads) {
  PyKriging k;
  k.options.regression = regression;
  k.options.correlation =
      enum_from<Correlation>(correlation, "correlation", &correlation_from_string);
  k.options.theta0 = per_dimension(theta0, "theta0");
  const auto pair = bounds.cast<py::sequence>();
  if (pair.size() != 2) throw py::value_error("bounds must be (lower, upper)");
  k.options.lower = per_dimension(pair[0], "bounds[0]");
  k.options.upper = per_dimension(pair[1], "bounds[1]");
  k.options.search = enum_from<ThetaSearch>(search, "search", &search_from_name);
  if (!nugget.is_none()) k.options.nugget = nugget.cast<double>();
  k.options.duplicates =
      enum_from<DuplicatePolicy>(duplicates, "duplicates", &duplicates_from_name);
  k.options.multistart_points = multistart_points;
  k.options.threads = threads;
  return k;
}

py::object fit(py::object self, const py::object& X, const py::object& Y) {
  PyKriging& k = self.cast<PyKriging&>();
  const auto y = as_float_array(Y, "Y");
  const Eigen::MatrixXd sites = as_matrix(X, "X", false), responses = as_matrix(y, "Y", false);
  KrigingFitSummary summary;
  const Interruption stop("KrigingModel.fit");
  KrigingOptions options = k.options;
  options.stop_requested = stop.nlp_hook();
  KrigingModel fitted = run_interruptibly(
      stop, [&] { return KrigingModel::fit(sites, responses, options, &summary); });
  k.adopt(std::move(fitted));
  k.summary = std::move(summary);
  k.single_response = y.ndim() == 1;
  return self;
}

// One point (1-D input of n values) → 1-D outputs; a batch (m × n) → m rows.
py::object predict(const PyKriging& k, const py::object& X, bool return_mse, bool return_gradient) {
  const KrigingModel& model = k.fitted();
  const auto a = as_float_array(X, "X");
  const int n = model.dims(), nu = model.responses();
  const bool one = a.ndim() == 1;
  if (a.ndim() > 2 || (one ? a.shape(0) : (a.ndim() == 2 ? a.shape(1) : -1)) != n)
    throw py::value_error("X must have " + std::to_string(n) + " features per point (shape (" +
                          std::to_string(n) + ",) or (m, " + std::to_string(n) + "))");
  const py::ssize_t m = one ? 1 : a.shape(0);
  const bool flat_batch = !one && k.single_response;  // (m,) rather than (m, 1)
  py::array_t<double> y =
      one ? py::array_t<double>(nu) : py::array_t<double>({m, static_cast<py::ssize_t>(nu)});
  const double* x = a.data();
  double* out = y.mutable_data();
  if (m == 1) {
    model.predict({x, static_cast<std::size_t>(n)}, {out, static_cast<std::size_t>(nu)},
                  k.workspace);
  } else {
    py::gil_scoped_release released;
    KrigingModel::Workspace ws = model.workspace();
    for (py::ssize_t i = 0; i < m; ++i)
      model.predict({x + i * n, static_cast<std::size_t>(n)},
                    {out + i * nu, static_cast<std::size_t>(nu)}, ws);
  }
  py::object result = flat_batch ? py::object(y.attr("reshape")(m)) : py::object(y);
  if (!return_mse && !return_gradient) return result;
  py::list parts;
  parts.append(result);
  if (return_mse) {
    py::array_t<double> mse(y.request().shape);
    double* pm = mse.mutable_data();
    for (py::ssize_t i = 0; i < m; ++i) {
      const std::vector<double> e = model.mse({x + i * n, static_cast<std::size_t>(n)});
      std::copy(e.begin(), e.end(), pm + i * nu);
    }
    parts.append(flat_batch ? py::object(mse.attr("reshape")(m)) : py::object(mse));
  }
  if (return_gradient) {
    py::array_t<double> g =
        one ? py::array_t<double>({nu, n}) : py::array_t<double>({static_cast<int>(m), nu, n});
    double* pg = g.mutable_data();
    for (py::ssize_t i = 0; i < m; ++i) {
      const std::vector<double> d = model.gradient({x + i * n, static_cast<std::size_t>(n)});
      std::copy(d.begin(), d.end(), pg + i * nu * n);
    }
    parts.append(g);
  }
  return py::tuple(parts);
}

void bind_enums(py::module_& m) {
  py::enum_<Correlation>(m, "Correlation", "DACE's product correlation models.")
      .value("EXPONENTIAL", Correlation::Exponential)
      .value("GENERAL_EXPONENTIAL", Correlation::GeneralExponential)
      .value("GAUSSIAN", Correlation::Gaussian)
      .value("LINEAR", Correlation::Linear)
      .value("SPLINE", Correlation::Spline)
      .value("CUBIC", Correlation::Cubic);
  py::enum_<ThetaSearch>(m, "ThetaSearch")
      .value("FIXED", ThetaSearch::Fixed)
      .value("BOXMIN", ThetaSearch::BoxMin)
      .value("MULTISTART", ThetaSearch::MultiStart);
  py::enum_<DuplicatePolicy>(m, "DuplicatePolicy")
      .value("REJECT", DuplicatePolicy::Reject)
      .value("MERGE", DuplicatePolicy::Merge);
}

py::dict summary_dict(const KrigingFitSummary& s) {
  py::dict d;
  d["theta"] = s.theta;
  d["psi"] = s.psi;
  d["evaluations"] = s.evaluations;
  d["merged_sites"] = s.merged_sites;
  d["condition"] = s.condition;
  d["warnings"] = s.warnings;
  d["seconds"] = s.seconds;
  return d;
}

void bind_model(py::module_& m) {
  py::class_<PyKriging>(m, "KrigingModel",
                        "Universal kriging as in the DACE toolbox: fit(X, Y) with X (m, n) and "
                        "Y (m,) or (m, k); predict(X) with X (n,) for one point or (p, n).")
      .def(py::init(&make_kriging), py::kw_only(), py::arg("regression") = 1,
           py::arg("correlation") = "gaussian", py::arg("theta0") = 0.5,
           py::arg("bounds") = py::make_tuple(1e-3, 10.0), py::arg("search") = "boxmin",
           py::arg("nugget") = py::none(), py::arg("duplicates") = "reject",
           py::arg("multistart_points") = 8, py::arg("threads") = 1)
      .def("fit", &fit, py::arg("X"), py::arg("Y"),
           "Fits θ by maximum likelihood (DACE's boxmin) and returns self. Raises ValueError "
           "for bad shapes, non-finite data, duplicate sites or a singular correlation matrix.")
      .def("predict", &predict, py::arg("X"), py::arg("return_mse") = false,
           py::arg("return_gradient") = false,
           "Predictions at X; with return_mse / return_gradient a tuple (y, mse, dy/dx).")
      .def_property_readonly("theta_", [](const PyKriging& k) { return k.fitted().theta(); })
      .def_property_readonly("beta_",
                             [](const PyKriging& k) { return Eigen::MatrixXd(k.fitted().beta()); })
      .def_property_readonly(
          "sigma2_", [](const PyKriging& k) { return Eigen::VectorXd(k.fitted().sigma2()); })
      .def_property_readonly("n_features_in_", [](const PyKriging& k) { return k.fitted().dims(); })
      .def_property_readonly("n_sites_", [](const PyKriging& k) { return k.fitted().sites(); })
      .def_property_readonly("fit_summary_",
                             [](const PyKriging& k) { return summary_dict(k.summary); })
      .def_property_readonly("is_fitted", [](const PyKriging& k) { return k.model.has_value(); })
      .def("to_json", [](const PyKriging& k) { return k.fitted().to_json(); })
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            PyKriging k;
            k.adopt(KrigingModel::from_json(text, source));
            k.single_response = k.model->responses() == 1;
            return k;
          },
          py::arg("text"), py::arg("source") = "<string>")
      .def(
          "save",
          [](const PyKriging& k, const std::string& path) {
            write_file_atomic(path, k.fitted().to_json());
          },
          py::arg("path"), "Writes the model file the CLI writes (fieldguide fit --out).")
      .def_static(
          "load",
          [](const std::string& path) {
            PyKriging k;
            k.adopt(KrigingModel::from_json(read_model_file(path), path));
            k.single_response = k.model->responses() == 1;
            return k;
          },
          py::arg("path"), "Reads a model file written by save() or by the CLI.")
      .def("__repr__", [](const PyKriging& k) {
        std::ostringstream s;
        s << "KrigingModel(regression=" << k.options.regression << ", correlation='"
          << to_string(k.options.correlation) << "')";
        if (k.model)
          s << "  # fitted: " << k.model->sites() << " sites, " << k.model->dims() << " inputs, "
            << k.model->responses() << " responses";
        return s.str();
      });
}

py::array_t<double> lhs(int points, int dims, std::uint64_t seed, int candidates,
                        int exchange_sweeps, const py::object& position, const py::object& box) {
  LhsOptions o;
  o.points = points;
  o.dims = dims;
  o.seed = seed;
  o.candidates = candidates;
  o.exchange_sweeps = exchange_sweeps;
  o.position = enum_from<StratumPosition>(position, "position", &position_from_name);
  o.validate();
  Design d;
  {
    py::gil_scoped_release released;
    d = maximin_latin_hypercube(o);
  }
  std::vector<double> x = d.x;
  if (!box.is_none()) {
    std::vector<Interval> b;
    for (const auto& row : as_rows(box, "box")) {
      if (row.size() != 2)
        throw py::value_error("box must be (dims, 2): one (lower, upper) per dimension");
      b.push_back({row[0], row[1]});
    }
    if (static_cast<int>(b.size()) != dims)
      throw py::value_error("box has " + std::to_string(b.size()) + " rows for " +
                            std::to_string(dims) + " dimensions");
    x = scale_to_box(d, b);
  }
  py::array_t<double> out({points, dims});
  std::copy(x.begin(), x.end(), out.mutable_data());
  return out;
}

}  // namespace

void bind_kriging_options(py::module_& m) {
  py::class_<KrigingOptions>(m, "KrigingOptions",
                             "How a feedback law's kriging models are fitted (DACE's defaults); "
                             "KrigingModel takes the same settings as keywords.")
      .def(py::init<>())
      .def_readwrite("regression", &KrigingOptions::regression)
      .def_readwrite("correlation", &KrigingOptions::correlation)
      .def_readwrite("theta0", &KrigingOptions::theta0)
      .def_readwrite("lower", &KrigingOptions::lower)
      .def_readwrite("upper", &KrigingOptions::upper)
      .def_readwrite("search", &KrigingOptions::search)
      .def_readwrite("multistart_points", &KrigingOptions::multistart_points)
      .def_readwrite("nugget", &KrigingOptions::nugget)
      .def_readwrite("duplicates", &KrigingOptions::duplicates)
      .def_readwrite("merge_tolerance", &KrigingOptions::merge_tolerance)
      .def_readwrite("threads", &KrigingOptions::threads);
}

void bind_kriging(py::module_& m) {
  bind_enums(m);
  bind_kriging_options(m);
  py::enum_<StratumPosition>(m, "StratumPosition")
      .value("RANDOM", StratumPosition::Random)
      .value("CENTRE", StratumPosition::Centre);
  bind_model(m);
  m.def("latin_hypercube", &lhs, py::arg("points"), py::arg("dims"), py::kw_only(),
        py::arg("seed") = 1, py::arg("candidates") = 100, py::arg("exchange_sweeps") = 0,
        py::arg("position") = "random", py::arg("box") = py::none(),
        "A maximin Latin hypercube (points, dims) in the unit cube, or in `box` (dims × 2): the "
        "best of `candidates` random designs, then `exchange_sweeps` sweeps of swaps.");
  m.def(
      "min_distance",
      [](const py::object& X) {
        const Eigen::MatrixXd a = as_matrix(X, "X", false);
        Design d{static_cast<int>(a.rows()), static_cast<int>(a.cols()), {}};
        for (Eigen::Index i = 0; i < a.rows(); ++i)
          for (Eigen::Index k = 0; k < a.cols(); ++k) d.x.push_back(a(i, k));
        return min_distance(d);
      },
      py::arg("X"), "Smallest Euclidean distance between two rows of X.");
}

}  // namespace fieldguide::python
