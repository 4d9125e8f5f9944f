// The C++ side of the Python module (dropgrid._dropgrid): a thin layer over the library, no
// second implementation of anything. A model is read by io/model_reader (a dict arrives as JSON
// text, which is YAML), run by simulate() with the GIL released, and its results are the
// writers' own: summary.json's text, history.csv's rows (handed to numpy without a copy),
// events. The Pythonic API is python/dropgrid/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/design/cushion_design.hpp"
#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "core/signal/filtered_peaks.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/structural_system.hpp"
#include "io/input_error.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"
#include "io/output_error.hpp"
#include "io/results_writer.hpp"
#include "io/run_metadata.hpp"
#include "io/yaml_document.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace dropgrid::python {
namespace {

// A plain scalar as YAML 1.2's core schema reads it (integers, floats, null), else text.
py::object scalar_value(const YamlDocument& doc, YamlDocument::Index n) {
  const std::string s(doc.text(n));
  if (doc.quoted(n)) return py::str(s);
  if (doc.is_null(n)) return py::none();
  if (!s.empty()) {
    char* end = nullptr;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (*end == '\0' && s.find_first_of(".eE") == std::string::npos) return py::int_(i);
    const double d = std::strtod(s.c_str(), &end);
    if (*end == '\0') return py::float_(d);
  }
  return py::str(s);
}

py::object document_value(const YamlDocument& doc, YamlDocument::Index n) {
  switch (doc.kind(n)) {
    case YamlDocument::Kind::scalar:
      return scalar_value(doc, n);
    case YamlDocument::Kind::sequence: {
      py::list l;
      for (std::size_t i = 0; i < doc.size(n); ++i) l.append(document_value(doc, doc.item(n, i)));
      return l;
    }
    case YamlDocument::Kind::map: {
      py::dict d;
      for (std::size_t i = 0; i < doc.size(n); ++i) d[document_value(doc, doc.key(n, i))] = document_value(doc, doc.value(n, i));
      return d;
    }
  }
  return py::none();
}

// A model as read, with where its keys are (for errors found while building or running it).
struct NativeModel {
  LoadedModel loaded;
};

// Builds the structure and drop problem; errors of the model become InputErrors at its lines.
struct Built {
  std::unique_ptr<StructuralSystem> system;
  std::unique_ptr<DropProblem> problem;
};

Built build(const LoadedModel& loaded, const Model& model) {
  Built b;
  try {
    b.system = std::make_unique<StructuralSystem>(model);
    b.problem = std::make_unique<DropProblem>(*b.system);
  } catch (const ModelError& e) {
    throw loaded.sources.error(e);
  } catch (const MechanismError& e) {
    throw loaded.sources.error(e);
  }
  return b;
}

Integrator integrator_of(const std::string& name) {
  if (const auto i = integrator_named(name)) return *i;
  throw InputError("integrator '" + name + "' is not one of: " + kIntegratorNames);
}

// What a run hands to Python: the rows stay in this heap block, which numpy then owns.
struct RunData {
  std::vector<std::string> columns;
  std::vector<double> rows;  // t and the columns, row after row
  std::vector<double> energy;  // t and energy_columns(), row after row
  std::vector<PadEvent> events;
  std::string summary;
  bool interrupted = false;
};

// The drop, the GIL released; every 50 ms the GIL is taken to look for a signal (Ctrl-C) and,
// with progress, to print where the run is.
std::unique_ptr<RunData> run_model(const NativeModel& m, const std::optional<std::string>& integrator, bool progress) {
  Model model = m.loaded.model;
  if (!model.analysis.given) throw m.loaded.sources.error("analysis", "a run needs analysis with t_end and output_interval");
  if (integrator) model.analysis.integrator = integrator_of(*integrator);
  auto data = std::make_unique<RunData>();
  RunMetadata meta = run_metadata(m.loaded);
  if (integrator) meta.settings.push_back("analysis.integrator=" + *integrator);
  {
    py::gil_scoped_release release;
    Built b = build(m.loaded, model);
    data->columns = history_columns(model);
    const std::size_t width = data->columns.size() + 1;
    data->rows.reserve(width * (static_cast<std::size_t>(model.analysis.t_end / model.analysis.output_interval) + 2));
    DropObserver obs;
    FilteredPeaks filtered(data->columns, model.analysis.output_interval, 180);  // as dropgrid run's default
    obs.row = [&](double t, const std::vector<double>& row) {
      data->rows.push_back(t);
      data->rows.insert(data->rows.end(), row.begin(), row.end());
      filtered.row(row);
    };
    obs.energy = [&](double t, const EnergySummary& e) {
      data->energy.push_back(t);
      for (double v : energy_row(e)) data->energy.push_back(v);
    };
    obs.event = [&](const PadEvent& e) { data->events.push_back(e); };
    double t_now = 0;
    obs.step = [&](double t, long) { t_now = t; };
    auto last = std::chrono::steady_clock::now();
    obs.stop = [&] {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(50)) return false;
      last = now;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        data->interrupted = true;
        return true;
      }
      if (progress) py::print(py::str("\rdropgrid: t = {:.4g} s of {:.4g}").format(t_now, model.analysis.t_end), "end"_a = "",
                              "file"_a = py::module_::import("sys").attr("stderr"), "flush"_a = true);
      return false;
    };
    DropResult result;
    try {
      result = simulate(*b.problem, obs);
    } catch (const ModelError& e) {
      throw m.loaded.sources.error(e);
    }
    filtered.finish(result, model.gravity);
    data->summary = summary_json(*b.system, result, meta);
  }
  if (progress) py::print("", "file"_a = py::module_::import("sys").attr("stderr"));
  if (data->interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
  return data;
}

py::dict run_result(std::unique_ptr<RunData> data) {
  const std::size_t width = data->columns.size() + 1;
  const std::size_t n_rows = data->rows.size() / width;
  auto* rows = new std::vector<double>(std::move(data->rows));
  py::capsule owner(rows, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::array_t<double> table({n_rows, width}, {width * sizeof(double), sizeof(double)}, rows->data(), owner);
  py::list events;
  for (const PadEvent& e : data->events)
    events.append(py::dict("t"_a = e.t, "node"_a = e.node_id, "from"_a = pad_state_name(e.from), "to"_a = pad_state_name(e.to)));
  py::list columns;
  for (const std::string& c : data->columns) columns.append(c);
  const std::size_t energy_width = energy_columns().size() + 1;
  auto* energy_rows = new std::vector<double>(std::move(data->energy));
  py::capsule energy_owner(energy_rows, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::array_t<double> energy({energy_rows->size() / energy_width, energy_width}, {energy_width * sizeof(double), sizeof(double)},
                             energy_rows->data(), energy_owner);
  py::list energy_names;
  for (const std::string& c : energy_columns()) energy_names.append(c);
  return py::dict("columns"_a = columns, "table"_a = table, "events"_a = events, "summary"_a = data->summary,
                  "energy_columns"_a = energy_names, "energy"_a = energy);
}

// Writes a Result's folder: the same files as `dropgrid run`, through the same writers.
void write_result(const std::string& dir, const std::vector<std::string>& columns, const py::array_t<double, py::array::c_style>& table,
                  const py::array_t<double, py::array::c_style>& energy, const std::vector<py::dict>& events, const std::string& summary) {
  if (table.ndim() != 2 || static_cast<std::size_t>(table.shape(1)) != columns.size() + 1)
    throw std::invalid_argument("the history table does not match its columns");
  if (energy.ndim() != 2 || energy.shape(0) != table.shape(0) || static_cast<std::size_t>(energy.shape(1)) != energy_columns().size() + 1)
    throw std::invalid_argument("the energy table does not match the history");
  std::vector<PadEvent> ev;
  auto state = [](const std::string& name) {
    for (PadState s : {PadState::free, PadState::elastic, PadState::crushing, PadState::unloaded, PadState::bottomed, PadState::off})
      if (name == pad_state_name(s)) return s;
    throw std::invalid_argument("unknown pad state '" + name + "'");
  };
  for (const py::dict& e : events)
    ev.push_back({e["t"].cast<double>(), e["node"].cast<int>(), state(e["from"].cast<std::string>()), state(e["to"].cast<std::string>())});
  py::gil_scoped_release release;
  write_run_folder(dir, columns, table.data(), static_cast<std::size_t>(table.shape(0)), energy.data(), ev, summary);
}

py::dict modes_of(const NativeModel& m, int count, const std::string& method) {
  ModalOptions options;
  options.count = count;
  options.method = method == "dense" ? ModalMethod::dense : method == "lanczos" ? ModalMethod::lanczos : ModalMethod::automatic;
  if (method != "auto" && method != "dense" && method != "lanczos") throw std::invalid_argument("method must be auto, dense or lanczos");
  ModalResult r;
  std::vector<std::pair<int, std::string>> dofs;
  {
    py::gil_scoped_release release;
    std::unique_ptr<StructuralSystem> system;
    try {
      system = std::make_unique<StructuralSystem>(m.loaded.model);
    } catch (const ModelError& e) {
      throw m.loaded.sources.error(e);
    } catch (const MechanismError& e) {
      throw m.loaded.sources.error(e);
    }
    r = compute_modes(*system, options);
    for (int i = 0; i < system->dofs().n_active(); ++i) {
      const NodeDof d = system->dofs().dof(i);
      dofs.emplace_back(m.loaded.model.nodes[static_cast<std::size_t>(d.node)].id, std::string(dof_name(d.dof)));
    }
  }
  const auto n = static_cast<py::ssize_t>(r.omega2.size());
  py::array_t<double> omega2(n), hz(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    omega2.mutable_at(i) = r.omega2(i);
    hz.mutable_at(i) = r.frequency_hz(static_cast<int>(i));
  }
  py::array_t<double> shapes({static_cast<py::ssize_t>(r.shapes.rows()), static_cast<py::ssize_t>(r.shapes.cols())});
  for (py::ssize_t i = 0; i < r.shapes.rows(); ++i)
    for (py::ssize_t j = 0; j < r.shapes.cols(); ++j) shapes.mutable_at(i, j) = r.shapes(i, j);
  return py::dict("omega2"_a = omega2, "frequencies_hz"_a = hz, "shapes"_a = shapes, "dofs"_a = dofs, "rigid_modes"_a = r.rigid_modes,
                  "method"_a = r.method);
}

// The median wall time of `repeats` runs of the work run_model() does, measured in C++ (the
// structure built, the drop simulated, the rows kept, the summary made): the baseline of the
// binding's overhead (benchmarks/bench_python.py).
double native_run_seconds(const NativeModel& m, int repeats) {
  py::gil_scoped_release release;
  std::vector<double> times;
  for (int k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    Built b = build(m.loaded, m.loaded.model);
    std::vector<double> rows;
    DropObserver obs;
    obs.row = [&](double t, const std::vector<double>& row) {
      rows.push_back(t);
      rows.insert(rows.end(), row.begin(), row.end());
    };
    std::vector<PadEvent> events;
    obs.event = [&](const PadEvent& e) { events.push_back(e); };
    const DropResult result = simulate(*b.problem, obs);
    const std::string summary = summary_json(*b.system, result, run_metadata(m.loaded));
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// `dropgrid design` on a model in memory (core/design): its stacks, runs and the designed model's
// text; the GIL released while it runs.
py::dict design_of(const NativeModel& n, double g, const std::optional<std::string>& material, const py::object& stacks, double band,
                   std::optional<double> max_thickness, const std::string& rule) {
  const Model& model = n.loaded.model;
  if (rule != "tributary" && rule != "stiffness") throw std::invalid_argument("rule must be tributary or stiffness");
  DesignTarget t;
  t.g = g;
  t.band = band;
  t.max_thickness = max_thickness;
  t.rule = rule == "stiffness" ? DistributionRule::stiffness : DistributionRule::tributary;
  for (std::size_t i = 0; i < model.cushion_materials.size(); ++i)
    if (!material || model.cushion_materials[i].name == *material) t.material = static_cast<int>(i);
  if (t.material < 0 || (!material && model.cushion_materials.size() != 1))
    throw std::invalid_argument(material ? "material '" + *material + "' is not one of the model's cushion_materials"
                                         : std::string("name the honeycomb: the model has ") + std::to_string(model.cushion_materials.size()) +
                                               " cushion materials");
  if (stacks.is_none() || (py::isinstance<py::str>(stacks) && stacks.cast<std::string>() == "given")) {
    if (stacks.is_none() && model.cushions.empty()) {
      t.pad_nodes = weight_carrying_nodes(model, kMainShare);
    } else {
      if (model.cushions.empty()) throw std::invalid_argument("stacks='given': the model has no cushions");
      for (const Cushion& c : model.cushions) t.pad_nodes.push_back(c.node);
    }
  } else if (py::isinstance<py::str>(stacks)) {
    if (stacks.cast<std::string>() != "auto") throw std::invalid_argument("stacks must be 'auto', 'given' or a list of node ids");
    t.pad_nodes = weight_carrying_nodes(model, kMainShare);
  } else {
    for (const py::handle id : stacks) {
      const int node = model.node_index(id.cast<int>());
      if (node < 0) throw std::invalid_argument("stacks: node " + std::to_string(id.cast<int>()) + " is not in the model");
      t.pad_nodes.push_back(node);
    }
  }
  CushionDesign d;
  {
    py::gil_scoped_release release;
    try {
      d = design_cushions(model, t);
    } catch (const ModelError& e) {
      throw n.loaded.sources.error(e);
    } catch (const MechanismError& e) {
      throw n.loaded.sources.error(e);
    }
  }
  auto id = [&](int node) { return model.nodes[static_cast<std::size_t>(node)].id; };
  py::list pads, runs;
  for (const DesignedPad& p : d.pads)
    pads.append(py::dict("node"_a = id(p.node), "area"_a = p.area, "thickness"_a = p.thickness,
                         "layers"_a = p.layers > 0 ? py::object(py::int_(p.layers)) : py::object(py::none()), "force"_a = p.force,
                         "tributary_weight"_a = p.tributary_weight, "stroke"_a = p.stroke, "stroke_used"_a = p.stroke_used,
                         "bottomed"_a = p.bottomed));
  for (const DesignRun& r : d.runs)
    runs.append(py::dict("scale"_a = r.scale, "mean_g"_a = r.mean_g, "peak_g"_a = r.peak_g, "peak_node"_a = id(r.peak_node),
                         "bottomed"_a = r.bottomed, "min_margin"_a = r.min_margin ? py::object(py::float_(*r.min_margin)) : py::object(py::none()),
                         "steps"_a = r.steps, "wall_time_s"_a = r.wall_time_s));
  return py::dict("met"_a = d.met, "unmet"_a = d.unmet, "pads"_a = pads, "runs"_a = runs, "model_yaml"_a = model_yaml(d.model),
                  "rule"_a = std::string(distribution_rule_name(d.distribution.rule)));
}

}  // namespace
}  // namespace dropgrid::python

PYBIND11_MODULE(_dropgrid, m) {
  using namespace dropgrid;
  using namespace dropgrid::python;
  m.doc() = "dropgrid's C++ library (internal: use the dropgrid package)";
  // pybind11 looks numpy's C API up on first use, in a function-local static: first used by two
  // runs finishing at once on two threads, one waited for that static holding the GIL and the
  // other for the GIL inside it (a deadlock, seen with 9 drops in a thread pool). Done here,
  // at import, under the import lock.
  py::module_::import("numpy");
  { const py::array_t<double> first_use(std::vector<py::ssize_t>{1}); }

  static py::exception<InputError> model_error(m, "ModelError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(model_error.ptr())(py::str(e.what()));
      err.attr("file") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
      err.attr("line") = e.line() > 0 ? py::object(py::int_(e.line())) : py::object(py::none());
      err.attr("column") = e.column() > 0 ? py::object(py::int_(e.column())) : py::object(py::none());
      err.attr("key") = e.key().empty() ? py::object(py::none()) : py::object(py::str(e.key()));
      err.attr("problem") = py::str(e.message());
      PyErr_SetObject(model_error.ptr(), err.ptr());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const SolverError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<NativeModel>(m, "NativeModel", "A model read and checked by io/model_reader (internal)")
      .def_property_readonly("name", [](const NativeModel& n) { return n.loaded.model.name; })
      .def_property_readonly("units", [](const NativeModel& n) { return std::string(unit_system_name(n.loaded.model.units)); })
      .def_property_readonly("gravity", [](const NativeModel& n) { return n.loaded.model.gravity; })
      .def("yaml", [](const NativeModel& n) { return model_yaml(n.loaded.model); }, "The model file's text (io/model_writer)")
      .def("write", [](const NativeModel& n, const std::string& path) { write_model_file(path, n.loaded.model); },
           "Writes the model file atomically")
      .def("run", [](const NativeModel& n, const std::optional<std::string>& integrator, bool progress) {
        return run_result(run_model(n, integrator, progress));
      }, "Simulates the drop, the GIL released: columns, table (numpy), events, summary (summary.json's text)")
      .def("modes", &modes_of, "Natural frequencies and shapes of the free structure")
      .def("design", &design_of, "Honeycomb stacks for a deceleration, proved by runs (core/design)")
      .def("native_run_seconds", &native_run_seconds, "Median wall time of the run's work in C++ (the binding's baseline)");

  m.def("read_file", [](const std::string& path) {
    NativeModel n{read_model_file(path)};
    py::object data = document_value(*n.loaded.sources.document(), n.loaded.sources.document()->root());
    return py::make_tuple(std::move(n), data);
  }, "A model file read and checked: (NativeModel, its data as Python objects)");
  m.def("read_text", [](const std::string& text, const std::string& name) { return NativeModel{read_model_text(text, name)}; },
        "Model text (YAML or JSON) read and checked; name stands for the file in errors");
  m.def("read_text_with_data", [](const std::string& text, const std::string& name) {
    NativeModel n{read_model_text(text, name)};
    py::object data = document_value(*n.loaded.sources.document(), n.loaded.sources.document()->root());
    return py::make_tuple(std::move(n), data);
  }, "Model text read and checked: (NativeModel, its data as Python objects)");
  m.def("write_result", &write_result, "A result folder from results in memory (io/results_writer)");
}
