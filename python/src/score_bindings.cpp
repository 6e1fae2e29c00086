// The exact rho-boundary, scores against it (Recall, FPR, MC) and compare(), the paper's Table 2.
#include <pybind11/stl.h>

#include <optional>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/error.hpp"
#include "brink/exact.hpp"
#include "brink/method.hpp"
#include "brink/metrics.hpp"
#include "guards.hpp"
#include "interrupts.hpp"
#include "method_options.hpp"

namespace brink::python {
namespace {

// The four counts and the three rates, read-only, on a class holding ClassificationCounts `counts`.
template <typename Class>
void def_counts(Class& cls) {
  using T = typename Class::type;
  cls.def_property_readonly(
         "tp", [](const T& s) { return s.counts.tp; }, "Boundary, labelled boundary.")
      .def_property_readonly(
          "tn", [](const T& s) { return s.counts.tn; }, "Interior, labelled interior.")
      .def_property_readonly(
          "fp", [](const T& s) { return s.counts.fp; }, "Interior, labelled boundary.")
      .def_property_readonly(
          "fn", [](const T& s) { return s.counts.fn; }, "Boundary, labelled interior.")
      .def_property_readonly(
          "recall", [](const T& s) { return s.counts.recall(); },
          "TP / (TP + FN); 1 when the truth has no boundary.")
      .def_property_readonly(
          "fpr", [](const T& s) { return s.counts.fpr(); },
          "FP / (FP + TN); 0 when the truth has no interior.")
      .def_property_readonly(
          "mc", [](const T& s) { return s.counts.mc(); }, "Recall * (1 - FPR); 1 is perfect.");
}

py::dict counts_dict(const ClassificationCounts& c) {
  py::dict d;
  d["tp"] = c.tp;
  d["tn"] = c.tn;
  d["fp"] = c.fp;
  d["fn"] = c.fn;
  d["recall"] = c.recall();
  d["fpr"] = c.fpr();
  d["mc"] = c.mc();
  return d;
}

std::string counts_text(const ClassificationCounts& c) {
  return "tp=" + std::to_string(c.tp) + " tn=" + std::to_string(c.tn) + " fp=" + std::to_string(c.fp) +
         " fn=" + std::to_string(c.fn) + " recall=" + std::to_string(c.recall()) +
         " fpr=" + std::to_string(c.fpr()) + " mc=" + std::to_string(c.mc());
}

struct Evaluation {
  ClassificationCounts counts;
};

struct Score {
  std::string method;
  ClassificationCounts counts;
  std::size_t boundary_count = 0;
  double seconds = 0.0;
};

std::vector<Score> run_compare(py::handle points, double rho,
                               const std::optional<std::vector<std::string>>& names, int threads,
                               const py::dict& parameters) {
  std::vector<MethodOptions> methods;
  if (names) {
    for (const std::string& name : *names)
      methods.push_back(default_options(parse_method(name), rho, threads));
  } else {
    for (const Method method : all_methods()) methods.push_back(default_options(method, rho, threads));
  }
  // Per-method parameters, {"hpr": {"gamma": 1.2}, ...}; a method not compared is an error.
  for (const auto& [key, value] : parameters) {
    const Method method = parse_method(py::str(key).cast<std::string>());
    if (!py::isinstance<py::dict>(value))
      throw py::type_error("compare: the parameters of " + std::string(method_name(method)) +
                           " must be a dict of name -> value");
    bool found = false;
    for (MethodOptions& options : methods)
      if (method_of(options) == method) {
        set_parameters(options, value.cast<py::dict>());
        found = true;
      }
    if (!found)
      throw InputError("compare: parameters given for " + std::string(method_name(method)) +
                       ", which is not among the methods compared");
  }
  ExactOptions truth;
  truth.rho = rho;
  truth.threads = threads;
  const Points view = points_view(points);
  refuse_planar(view);
  Comparison comparison;
  {
    const InterruptOnSignals interrupt;
    py::gil_scoped_release release;
    comparison = compare(view.coordinates, view.dim, truth, methods);
  }
  std::vector<Score> scores;
  for (const MethodScore& s : comparison.scores)
    scores.push_back({std::string(method_name(s.method)), s.counts, s.boundary_count, s.seconds});
  return scores;
}

}  // namespace

void register_scores(py::module_& m) {
  m.def(
      "exact_boundary",
      [](py::handle points, double rho, double tie_tolerance, int threads) {
        ExactOptions options;
        options.rho = rho;
        options.tie_tolerance = tie_tolerance;
        options.threads = threads;
        const Points view = points_view(points);
        refuse_planar(view);
        std::vector<std::uint8_t> flags;
        {
          const InterruptOnSignals interrupt;
          py::gil_scoped_release release;
          flags = exact_boundary(view.coordinates, view.dim, options);
        }
        return bool_array(std::move(flags));
      },
      py::arg("points"), py::arg("rho"), py::arg("tie_tolerance"), py::arg("threads"),
      "The exact rho-boundary; see brink.exact_boundary.");

  py::class_<Evaluation> evaluation(m, "Evaluation", R"doc(
Confusion counts of a classification against a reference ("positive" = boundary) and their rates
(Sandim et al. 2016, Sec. 4): tp, tn, fp, fn, recall, fpr, mc. as_dict() gives them as a dict.
)doc");
  def_counts(evaluation);
  evaluation.def("as_dict", [](const Evaluation& e) { return counts_dict(e.counts); })
      .def("__repr__",
           [](const Evaluation& e) { return "<brink.Evaluation " + counts_text(e.counts) + ">"; });

  py::class_<Score> score(m, "Score", R"doc(
One method's score against the exact rho-boundary, as brink.compare() lists them: method, boundary_count,
seconds (the method's own run, wall clock), the counts tp tn fp fn and recall, fpr, mc. as_dict() gives
them all as a dict.
)doc");
  score.def_readonly("method", &Score::method)
      .def_readonly("boundary_count", &Score::boundary_count)
      .def_readonly("seconds", &Score::seconds);
  def_counts(score);
  score
      .def("as_dict",
           [](const Score& s) {
             py::dict d;
             d["method"] = s.method;
             d["boundary_count"] = s.boundary_count;
             d["seconds"] = s.seconds;
             for (const auto& [key, value] : counts_dict(s.counts)) d[key] = value;
             return d;
           })
      .def("__repr__",
           [](const Score& s) { return "<brink.Score " + s.method + ": " + counts_text(s.counts) + ">"; });

  m.def(
      "evaluate",
      [](py::handle labels, py::handle truth) {
        const Flags predicted = flags_view(labels, "labels");
        const Flags reference = flags_view(truth, "truth");
        return Evaluation{classify(predicted.values, reference.values)};
      },
      py::arg("labels"), py::arg("truth"), "Scores labels against a reference; see brink.evaluate.");

  m.def("compare", &run_compare, py::arg("points"), py::arg("rho"), py::arg("methods"), py::arg("threads"),
        py::arg("parameters"), "Every method scored against the exact rho-boundary; see brink.compare.");
}

}  // namespace brink::python
