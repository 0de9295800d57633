// rebdyn._rebdyn: the C++ side of the Python module (python/README.md). Thin calls into the
// library that the CLI's commands make, on a case given as a file or as YAML text, returning
// Python objects: the quasi-static report's JSON (QuasiStaticJson) as dicts, a run's time series
// as NumPy arrays, a calibration's results as a dict. The Python package (rebdyn/__init__.py)
// builds the user-facing API on these.
//
// Errors: InputError → rebdyn.InputError (a ValueError; .problems the CLI's messages, str() the
// messages joined by newlines); SolverError and CalibrationFitError → rebdyn.SolverError (a
// RuntimeError). The GIL is released while the C++ computes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "python/json_convert.h"
#include "python/yaml_json.h"
#include "src/app/calibrate_command.h"
#include "src/app/run_command.h"
#include "src/app/stiffness_command.h"
#include "src/base/errors.h"
#include "src/calibration/fit_report.h"
#include "src/calibration/traction_fit.h"
#include "src/io/case_reader.h"
#include "src/io/checkpoint.h"
#include "src/io/quasistatic_report.h"
#include "src/io/time_series.h"
#include "src/quasistatic/analysis.h"

namespace py = pybind11;

namespace rebdyn::python {
namespace {

// The case file at `path`, or (text given) the case in `text`, named `path` in messages and
// looking for its lubricant in path's folder (ReadCaseText).
BearingCase LoadCase(const std::string& path, const std::optional<std::string>& text) {
  return text ? ReadCaseText(*text, path) : ReadCaseFile(path);
}

// A case file's YAML tree as Python objects. A file that YAML cannot parse is the case reader's
// InputError, with its message (the CLI's).
py::object ReadYamlFile(const std::string& path) {
  try {
    return ToPython(YamlToJson(YAML::LoadFile(path)));
  } catch (const YAML::Exception&) {
    ReadCaseFile(path);  // throws InputError with the CLI's message for the same file
    throw;
  }
}

SpeedHypothesis ParseSpeeds(const std::string& speeds) {
  if (speeds == "traction") return SpeedHypothesis::kTraction;
  if (speeds == "outer") return SpeedHypothesis::kOuterRaceControl;
  if (speeds == "inner") return SpeedHypothesis::kInnerRaceControl;
  throw InputError({"speeds = '" + speeds + "': must be one of traction|outer|inner"});
}

py::object QuasiStatic(const std::string& path, const std::optional<std::string>& text,
                       const std::string& speeds) {
  QuasiStaticOptions options;
  options.speed_hypothesis = ParseSpeeds(speeds);
  nlohmann::json report;
  {
    py::gil_scoped_release release;
    const BearingCase c = LoadCase(path, text);
    report = QuasiStaticJson(c, AnalyzeQuasiStatic(c, options));
  }
  return ToPython(report);
}

// The JSON of `rebdyn stiffness --json` (StiffnessJson) at the inner-ring speeds [rpm] (empty:
// the case's).
py::object Stiffness(const std::string& path, const std::optional<std::string>& text,
                     const std::vector<double>& speeds_rpm, const std::string& hypothesis) {
  const SpeedHypothesis h = ParseSpeeds(hypothesis);
  nlohmann::json report;
  {
    py::gil_scoped_release release;
    const BearingCase c = LoadCase(path, text);
    report = StiffnessJson(c, StiffnessAtSpeedsRpm(c, speeds_rpm, h, "speeds"));
  }
  return ToPython(report);
}

// RunDynamics into options.output_dir; returns its exit code (0 ok, 2 solver failure or a file
// not written, 130/143 interrupted). The case's defaults fill an empty formulation/integrator.
int Run(const std::string& path, const std::optional<std::string>& text, RunOptions options) {
  py::gil_scoped_release release;
  const BearingCase c = LoadCase(path, text);
  options.progress = false;
  if (options.command_line.empty()) {  // provenance: what started the run
    options.command_line = "python: rebdyn.run(" + path + (text ? ", edited" : "") + ", formulation " +
                           options.formulation + ")";
  }
  return RunDynamics(c, WithCaseDefaults(c, std::move(options)));
}

py::array_t<double> Array(const std::vector<double>& values, std::int64_t rows, int width,
                          bool matrix) {
  std::vector<py::ssize_t> shape{rows};
  if (matrix) shape.push_back(width);
  py::array_t<double> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// {"time": [rows], "channels": [{name, unit, description, columns, values}], "attributes"}:
// values [rows] for a scalar channel, [rows × columns] otherwise.
py::dict ReadRunTimeSeries(const std::string& path) {
  TimeSeriesData data;
  {
    py::gil_scoped_release release;
    data = ReadTimeSeries(path);
  }
  py::list channels;
  for (const TimeSeriesChannelData& ch : data.channels) {
    py::dict d;
    d["name"] = ch.channel.name;
    d["unit"] = ch.channel.unit;
    d["description"] = ch.channel.description;
    d["columns"] = ch.channel.columns;
    d["values"] = Array(ch.values, data.rows(), ch.channel.width(), !ch.channel.columns.empty());
    channels.append(d);
  }
  py::dict out;
  out["time"] = Array(data.time, data.rows(), 1, false);
  out["channels"] = channels;
  out["attributes"] = data.file_attributes;
  return out;
}

py::dict Statistics(const FitStatistics& s) {
  py::dict d;
  d["points"] = s.points;
  d["parameters"] = s.parameters;
  d["rms"] = s.rms;
  d["r_squared"] = s.r_squared;
  d["aic"] = s.aic;
  d["bic"] = s.bic;
  d["noise_scale"] = s.noise_scale;
  d["loss_scale"] = s.loss_scale;
  d["flagged"] = s.flagged;
  return d;
}

// name → value, standard error, unit, at_bound, determined; the fit's statistics.
py::dict Fit(const ParameterFit& fit) {
  py::dict values, errors, units, at_bound, determined;
  for (const FittedParameter& p : fit.parameters) {
    values[py::str(p.name)] = p.value;
    errors[py::str(p.name)] = p.standard_error;
    units[py::str(p.name)] = p.unit;
    at_bound[py::str(p.name)] = p.at_bound;
    determined[py::str(p.name)] = p.determined;
  }
  py::dict d;
  d["parameters"] = values;
  d["standard_errors"] = errors;
  d["units"] = units;
  d["at_bound"] = at_bound;
  d["determined"] = determined;
  d["statistics"] = Statistics(fit.statistics);
  d["covariance_available"] = fit.covariance_available;
  const auto matrix = [](const Eigen::MatrixXd& m) {
    py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) a.mutable_at(i, j) = m(i, j);
    }
    return a;
  };
  d["correlation"] = matrix(fit.correlation);
  d["iterations"] = fit.iterations;
  d["termination"] = fit.termination;
  return d;
}

// The fit of `rebdyn calibrate` (ReadCalibrationInputs, Calibrate, and with options.out_path
// WriteAndCheckLubricant) as a dict; see python/README.md for the keys.
py::dict CalibrateData(const CalibrateCommandOptions& options) {
  std::optional<CalibrationInputs> inputs;
  CalibrationResult result;
  std::string report;
  {
    py::gil_scoped_release release;
    try {
      inputs = ReadCalibrationInputs(options);
    } catch (const std::invalid_argument& e) {
      // The options' problems, one per line, as one InputError (the CLI prints the same lines).
      std::vector<std::string> problems;
      std::string line;
      for (std::istringstream s(e.what()); std::getline(s, line);) problems.push_back(line);
      throw InputError(problems);
    }
    const CalibrationOutcome outcome = FitCalibrationModel(options.model, *inputs);
    result = outcome.result;
    report = CalibrationReport(inputs->data, inputs->setup, inputs->fit, result);
    if (outcome.selection) report += ModelComparisonReport(inputs->data, *outcome.selection);
    if (!options.out_path.empty()) WriteAndCheckLubricant(options.out_path, *inputs, result);
  }
  py::dict d = Fit(result.fit);
  d["model"] = std::string(CalibrationModelName(result.model));
  d["overall"] = Statistics(result.overall);
  const auto n = static_cast<py::ssize_t>(result.predictions.size());
  d["predictions"] = Array(result.predictions, n, 1, false);
  d["films"] = Array(result.films, n, 1, false);
  py::array_t<bool> flagged(n);
  for (py::ssize_t i = 0; i < n; ++i) flagged.mutable_at(i) = result.flagged[i];
  d["flagged"] = flagged;
  py::list conditions;
  for (const GuptaConditionResult& g : result.conditions) {
    py::dict c = Fit(g.fit);
    c["condition"] = g.condition;
    c["label"] = inputs->data.conditions.at(g.condition).label;
    c["zero_slip_coefficient"] = g.features.zero_slip_coefficient;
    c["infinite_slip_coefficient"] = g.features.infinite_slip_coefficient;
    c["initial_slope_s_m"] = g.features.initial_slope;
    c["max_coefficient"] = g.features.max_coefficient;
    c["slip_at_max_m_s"] = g.features.slip_at_max;
    conditions.append(c);
  }
  d["conditions"] = conditions;
  d["validation_method"] = result.validation_method;
  py::list validation;
  for (const ValidationRow& v : result.validation) {
    py::dict r;
    r["condition"] = v.condition;
    r["points"] = v.points;
    r["fit_rms"] = v.fit_rms;
    r["heldout_rms"] = v.heldout_rms;
    validation.append(r);
  }
  d["validation"] = validation;
  d["validation_rms"] = result.validation_rms;
  d["reference_speed_m_s"] = result.reference_speed;
  d["notes"] = result.notes;
  d["report"] = report;
  d["lubricant_file"] =
      options.out_path.empty() ? py::object(py::none()) : py::object(py::str(options.out_path));
  return d;
}

}  // namespace
}  // namespace rebdyn::python

PYBIND11_MODULE(_rebdyn, m) {
  using namespace rebdyn;
  using namespace rebdyn::python;
  m.doc() = "rebdyn's C++ library (use the package rebdyn, python/README.md)";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<SolverError> solver_error(m, "SolverError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      std::string message;
      for (const auto& problem : e.problems()) message += (message.empty() ? "" : "\n") + problem;
      py::object error = py::reinterpret_borrow<py::object>(input_error.ptr())(message);
      error.attr("problems") = py::cast(e.problems());
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const SolverError& e) {
      solver_error(e.what());
    } catch (const CalibrationFitError& e) {
      solver_error((std::string("fit failed: ") + e.what()).c_str());
    }
  });

  m.def("version", [] { return std::string(RebdynVersion()); });
  m.def("read_yaml_file", &ReadYamlFile, py::arg("path"),
        "A YAML file's tree as dicts, lists and scalars (typed by the YAML 1.2 core schema).");
  m.def(
      "to_yaml", [](py::handle tree) { return JsonToYaml(FromPython(tree)); }, py::arg("tree"),
      "Block-style YAML text of a tree of dicts, lists and scalars.");
  m.def(
      "check_case",
      [](const std::string& path, const std::optional<std::string>& text) {
        py::gil_scoped_release release;
        LoadCase(path, text);
      },
      py::arg("path"), py::arg("text") = py::none(),
      "Reads and validates a case (the file at path, or text named path); raises InputError.");
  m.def("quasistatic", &QuasiStatic, py::arg("path"), py::arg("text") = py::none(),
        py::arg("speeds") = "traction", "The JSON of `rebdyn quasistatic --json` as a dict.");
  m.def("stiffness", &Stiffness, py::arg("path"), py::arg("text") = py::none(),
        py::arg("speeds") = std::vector<double>{}, py::arg("hypothesis") = "traction",
        "The JSON of `rebdyn stiffness --json` as a dict (speeds in rpm; empty: the case's).");
  m.def(
      "run",
      [](const std::string& path, const std::optional<std::string>& text,
         const std::string& formulation, const std::string& integrator, double revolutions,
         double end_time, double rtol, int threads, double output_interval,
         const std::string& output_dir, bool overwrite, bool resume, bool csv,
         int checkpoint_every, int output_digits) {
        RunOptions o;
        o.formulation = formulation;
        o.integrator = integrator;
        o.revolutions = revolutions;
        o.end_time = end_time;
        o.rtol = rtol;
        o.threads = threads;
        o.output_interval = output_interval;
        o.output_dir = output_dir;
        o.overwrite = overwrite;
        o.resume = resume;
        o.csv = csv;
        o.checkpoint_every = checkpoint_every;
        o.output_digits = output_digits;
        return Run(path, text, o);
      },
      py::arg("path"), py::arg("text"), py::arg("formulation"), py::arg("integrator"),
      py::arg("revolutions"), py::arg("end_time"), py::arg("rtol"), py::arg("threads"),
      py::arg("output_interval"), py::arg("output_dir"), py::arg("overwrite"), py::arg("resume"),
      py::arg("csv"), py::arg("checkpoint_every"), py::arg("output_digits"),
      "RunDynamics (`rebdyn run`) into output_dir; returns the exit code.");
  m.def("read_time_series", &ReadRunTimeSeries, py::arg("path"),
        "A run's timeseries.h5: time, channels (name, unit, description, columns, values).");
  m.def(
      "calibrate",
      [](const std::string& data, const std::string& model, const std::string& out,
         const std::string& loss, double loss_scale, bool skip_bad, const std::string& lubricant,
         double rx, double ry, double reduced_modulus, const std::string& film,
         const std::string& contact_average, int averaging_nodes, double reference_speed,
         int condition, int starts, bool validation, int folds) {
        CalibrateCommandOptions o;
        o.data_path = data;
        o.model = model;
        o.out_path = out;
        o.loss = loss;
        o.loss_scale = loss_scale;
        o.skip_bad = skip_bad;
        o.lubricant = lubricant;
        o.rx = rx;
        o.ry = ry;
        o.reduced_modulus = reduced_modulus;
        o.film = film;
        o.contact_average = contact_average;
        o.averaging_nodes = averaging_nodes;
        o.reference_speed = reference_speed;
        o.condition = condition;
        o.starts = starts;
        o.no_validation = !validation;
        o.folds = folds;
        return CalibrateData(o);
      },
      py::arg("data"), py::arg("model"), py::arg("out"), py::arg("loss"), py::arg("loss_scale"),
      py::arg("skip_bad"), py::arg("lubricant"), py::arg("rx"), py::arg("ry"),
      py::arg("reduced_modulus"), py::arg("film"), py::arg("contact_average"),
      py::arg("averaging_nodes"), py::arg("reference_speed"), py::arg("condition"),
      py::arg("starts"), py::arg("validation"), py::arg("folds"),
      "The fit of `rebdyn calibrate` as a dict.");
  // The CLI's defaults of calibrate's rig and options, for the Python signature.
  const CalibrateCommandOptions defaults;
  m.attr("calibrate_defaults") = py::dict(
      py::arg("loss") = defaults.loss, py::arg("loss_scale") = defaults.loss_scale,
      py::arg("lubricant") = defaults.lubricant, py::arg("rx") = defaults.rx,
      py::arg("ry") = defaults.ry, py::arg("reduced_modulus") = defaults.reduced_modulus,
      py::arg("film") = defaults.film, py::arg("contact_average") = defaults.contact_average,
      py::arg("averaging_nodes") = defaults.averaging_nodes,
      py::arg("reference_speed") = defaults.reference_speed,
      py::arg("condition") = defaults.condition, py::arg("starts") = defaults.starts,
      py::arg("folds") = defaults.folds);
}
