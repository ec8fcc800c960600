// track(plan, controller, ...): one controller flies a plan's trajectory on the simulator, as
// `morphplan track`, with the logged steps as NumPy arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fstream>

#include "core/errors.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"
#include "pipeline/track_csv.h"
#include "python/bindings/bindings.h"
#include "sim/disturbances.h"

namespace py = pybind11;

namespace morphplan::python {
namespace {

struct PyTrackResult {
  ClosedLoopResult run;
  std::string controller;
};

using Cols3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// One column of the logged rows: `get` returns the row's value (a scalar or a vector).
template <int N, class Get>
Eigen::Matrix<double, Eigen::Dynamic, N, N == 1 ? Eigen::ColMajor : Eigen::RowMajor> column(
    const ClosedLoopResult& r, Get get) {
  Eigen::Matrix<double, Eigen::Dynamic, N, N == 1 ? Eigen::ColMajor : Eigen::RowMajor> out(
      static_cast<Eigen::Index>(r.rows.size()), N);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    if constexpr (N == 1) {
      out(static_cast<Eigen::Index>(i)) = get(r.rows[i]);
    } else {
      out.row(static_cast<Eigen::Index>(i)) = get(r.rows[i]).transpose();
    }
  }
  return out;
}

PyTrackResult track(const py::object& planOrPath, const std::string& controllerName,
                    const std::string& disturbances, const std::string& params, std::uint64_t seed,
                    double divergenceBound) {
  if (!(divergenceBound > 0.0)) throw InputError("--divergence-bound", "must be > 0");
  PlanRecord fromFile;
  const PlanRecord* plan = planRecordOf(planOrPath);
  std::string source = "plan";
  if (!plan) {
    source = planOrPath.cast<std::string>();
    fromFile = readPlanFile(source);
    plan = &fromFile;
  }
  py::gil_scoped_release release;
  if (plan->trajectory.empty())
    throw InputError(source, "plan has no trajectory (status or --frontend-only)");
  DisturbanceSettings dist;
  bool payloadFromFile = false;
  if (!disturbances.empty()) {
    dist = loadDisturbances(disturbances);
    payloadFromFile = dist.payloadEnabled;
  }
  if (plan->payload && !payloadFromFile) {
    // A post-grasp plan: the payload is carried from the start and the controller knows it
    // (the same rule as `morphplan track`).
    dist.payloadEnabled = true;
    dist.graspTime = 0.0;
    dist.payloadKnownToController = true;
    dist.payload = *plan->payload;
  }
  const PluginRegistry registry = makeBuiltinRegistry();
  ControllerPtr controller =
      params.empty() ? registry.makeController(controllerName, Params("--controller " + controllerName))
                     : registry.makeController(controllerName, Params(loadYamlFile(params), params));
  ClosedLoopOptions options;
  options.seed = seed;
  options.yaw = plan->yaw;
  options.divergenceBound = divergenceBound;
  PyTrackResult out;
  out.controller = controllerName;
  out.run = runClosedLoop(defaultRobot(), *controller, plan->trajectory, dist, options);
  return out;
}

}  // namespace

void bindTrack(py::module_& m) {
  py::class_<PyTrackResult>(m, "TrackResult", "Outcome of track(): errors and the logged control steps")
      .def_property_readonly("controller", [](const PyTrackResult& r) { return r.controller; })
      .def_property_readonly("rmse_m", [](const PyTrackResult& r) { return r.run.rmse; })
      .def_property_readonly("max_error_m", [](const PyTrackResult& r) { return r.run.maxError; })
      .def_property_readonly("diverged", [](const PyTrackResult& r) { return r.run.diverged; })
      .def_property_readonly("divergence", [](const PyTrackResult& r) { return r.run.divergence; })
      .def_property_readonly("simulated_s", [](const PyTrackResult& r) { return r.run.simulatedSeconds; })
      .def_property_readonly(
          "t", [](const PyTrackResult& r) { return column<1>(r.run, [](auto& w) { return w.t; }); })
      .def_property_readonly(
          "position_ref",
          [](const PyTrackResult& r) { return column<3>(r.run, [](auto& w) { return w.pRef; }); })
      .def_property_readonly(
          "position", [](const PyTrackResult& r) { return column<3>(r.run, [](auto& w) { return w.p; }); })
      .def_property_readonly(
          "velocity", [](const PyTrackResult& r) { return column<3>(r.run, [](auto& w) { return w.v; }); })
      .def_property_readonly(
          "radius_ref",
          [](const PyTrackResult& r) { return column<1>(r.run, [](auto& w) { return w.rRef; }); })
      .def_property_readonly(
          "radius", [](const PyTrackResult& r) { return column<1>(r.run, [](auto& w) { return w.r; }); })
      .def_property_readonly(
          "thrusts",
          [](const PyTrackResult& r) { return column<4>(r.run, [](auto& w) { return w.thrusts; }); })
      .def_property_readonly(
          "position_error",
          [](const PyTrackResult& r) {
            return column<1>(r.run, [](auto& w) { return (w.p - w.pRef).norm(); });
          },
          "|p - p_ref| per control step, m")
      .def(
          "csv", [](const PyTrackResult& r) { return trackCsv(r.run, r.controller); },
          "The track CSV text `morphplan track --out` writes")
      .def("__repr__", [](const PyTrackResult& r) {
        return "<morphplan.TrackResult " + r.controller + " rmse_m=" + std::to_string(r.run.rmse) + ">";
      });

  m.def("track", &track, py::arg("plan"), py::arg("controller"), py::arg("disturbances") = "",
        py::arg("params") = "", py::arg("seed") = 1, py::arg("divergence_bound") = 1.0,
        "Flies a plan (a PlanResult or a plan JSON path) with a controller on the simulator, as "
        "`morphplan track`; a diverged run is a TrackResult with diverged True");
}

}  // namespace morphplan::python
