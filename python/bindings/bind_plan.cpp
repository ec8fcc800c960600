// plan(scene, pipeline, start, goal): the whole plan pipeline (front-end -> optimizer -> exact
// verification -> metrics), as `morphplan plan`, with the samples as NumPy arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <fstream>

#include "core/errors.h"
#include "core/plan_record.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/plan_pipeline.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace morphplan::python {
namespace {

/** A run's outcome, kept whole so `track` can fly it and `save` can write the plan JSON. */
struct PyPlanResult {
  PlanRunResult run;
  bool frontendOnly = false;

  /** The plan JSON text `morphplan plan --out` writes. */
  std::string json() const {
    nlohmann::json j = toJson(run.record);
    if (frontendOnly) j["frontend_only"] = true;
    j["attempts"] = run.record.attempts;
    j["wall_time_s"] = run.record.wallTimeS;
    return j.dump(1) + "\n";
  }
};

// The trajectory at 100 Hz (the plan JSON's sample rate) as columns.
py::dict samples(const PlanRecord& rec) {
  const std::vector<FlatSample> s =
      rec.trajectory.empty() ? std::vector<FlatSample>{} : sampleTrajectory(rec.trajectory, 0.01, rec.yaw);
  const Eigen::Index n = static_cast<Eigen::Index>(s.size());
  Eigen::VectorXd t(n), r(n), rDot(n);
  using Cols3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  using Cols4 = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;
  Cols3 p(n, 3), v(n, 3), a(n, 3), omega(n, 3);
  Cols4 q(n, 4);
  for (Eigen::Index i = 0; i < n; ++i) {
    t(i) = s[i].t;
    p.row(i) = s[i].p;
    v.row(i) = s[i].v;
    a.row(i) = s[i].a;
    r(i) = s[i].r;
    rDot(i) = s[i].rDot;
    q.row(i) = s[i].q;
    omega.row(i) = s[i].omega;
  }
  py::dict d;
  d["t"] = t;
  d["position"] = p;
  d["velocity"] = v;
  d["acceleration"] = a;
  d["radius"] = r;
  d["radius_rate"] = rDot;
  d["quaternion"] = q;
  d["body_rates"] = omega;
  return d;
}

Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor> waypoints(const FrontEndResult& f) {
  Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor> w(static_cast<Eigen::Index>(f.waypoints.size()),
                                                              5);
  for (std::size_t i = 0; i < f.waypoints.size(); ++i) {
    const Waypoint& p = f.waypoints[i];
    w.row(static_cast<Eigen::Index>(i)) << p.t, p.p.x(), p.p.y(), p.p.z(), p.r;
  }
  return w;
}

PyPlanResult plan(const PyScene& scene, const std::string& pipelinePath,
                  const std::optional<Eigen::Vector3d>& start, const std::optional<Eigen::Vector3d>& goal,
                  const std::optional<std::uint64_t>& seed, const std::string& frontend, bool frontendOnly) {
  QueryOverrides overrides;
  overrides.start = start;
  overrides.goal = goal;
  overrides.seed = seed;
  const PipelineConfig pipeline = loadPipeline(pipelinePath);
  PluginRegistry registry = makeBuiltinRegistry();
  loadPipelinePlugins(pipeline, registry);
  PlanRunOptions options;
  options.frontendOnly = frontendOnly;
  if (!frontend.empty()) {
    const auto names = registry.frontEndNames();
    if (std::find(names.begin(), names.end(), frontend) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError("--frontend", "unknown front-end '" + frontend + "' (known: " + list + ")");
    }
    options.frontendType = frontend;
  }
  PyPlanResult out;
  out.frontendOnly = frontendOnly;
  out.run = runPlanPipeline(scene.scene(), defaultRobot(), pipeline, registry, overrides, options);
  return out;
}

}  // namespace

/** The plan record of a PlanResult (for track), or nullptr when `o` is not one. */
const PlanRecord* planRecordOf(const py::object& o) {
  if (!py::isinstance<PyPlanResult>(o)) return nullptr;
  return &o.cast<const PyPlanResult&>().run.record;
}

void bindPlan(py::module_& m) {
  py::class_<PyPlanResult>(m, "PlanResult", "Outcome of plan(): status, metrics and the trajectory")
      .def_property_readonly(
          "status", [](const PyPlanResult& r) { return toString(r.run.record.status); },
          "'success' or the failure status (no_path, verification_failed, ...)")
      .def_property_readonly("success", [](const PyPlanResult& r) { return r.run.success(); })
      .def_property_readonly(
          "exit_code", [](const PyPlanResult& r) { return exitCodeOf(r.run.record.status); },
          "The exit code `morphplan plan` would return")
      .def_property_readonly("message", [](const PyPlanResult& r) { return r.run.record.message; })
      .def_property_readonly(
          "metrics", [](const PyPlanResult& r) { return r.run.record.metrics; },
          "Metrics by contract name (pce, rce, sorr, total_cost, duration_s, ...)")
      .def_property_readonly("attempts", [](const PyPlanResult& r) { return r.run.record.attempts; })
      .def_property_readonly("wall_time_s", [](const PyPlanResult& r) { return r.run.record.wallTimeS; })
      .def_property_readonly("radius_mode", [](const PyPlanResult& r) { return r.run.record.radiusMode; })
      .def_property_readonly(
          "samples", [](const PyPlanResult& r) { return samples(r.run.record); },
          "100 Hz samples: t (N,), position/velocity/acceleration/body_rates (N, 3), "
          "radius/radius_rate (N,), quaternion (N, 4) w-x-y-z; empty without a trajectory")
      .def_property_readonly(
          "waypoints", [](const PyPlanResult& r) { return waypoints(r.run.record.frontend); },
          "Front-end waypoints (N, 5): t, x, y, z, r")
      .def("to_json", &PyPlanResult::json, "The plan JSON text (docs/CONTRACT.md)")
      .def(
          "save",
          [](const PyPlanResult& r, const std::string& path) {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << r.json();
            if (!out) throw InputError(path, "cannot write file");
          },
          py::arg("path"), "Writes the plan JSON (what `morphplan plan --out` writes)")
      .def("__repr__", [](const PyPlanResult& r) {
        return std::string("<morphplan.PlanResult status=") + toString(r.run.record.status) + ">";
      });

  m.def("plan", &plan, py::arg("scene"), py::arg("pipeline"), py::arg("start") = py::none(),
        py::arg("goal") = py::none(), py::arg("seed") = py::none(), py::arg("frontend") = "",
        py::arg("frontend_only") = false, py::call_guard<py::gil_scoped_release>(),
        "Plans on a Scene with a pipeline YAML (start/goal default to the scene's), as `morphplan plan`; "
        "no verified solution is a PlanResult with success False, not an exception");
}

}  // namespace morphplan::python
