// Collision queries: one pose (the `morphplan check` answer), a batch of poses as NumPy arrays,
// and the sampled-model-vs-FCL study of `morphplan bench collision`.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "bench/collision_bench.h"
#include "collision/shape_clearance.h"
#include "core/errors.h"
#include "pipeline/pose_check.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace morphplan::python {
namespace {

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The body for a batch query: False/None = no payload, True = the scene's (else the default
// box, as `check --payload`), or a Payload.
BodyShape bodyShape(const PyScene& scene, const py::object& payload) {
  BodyShape shape;
  shape.height = defaultRobot()->height();
  if (payload.is_none()) return shape;
  if (py::isinstance<py::bool_>(payload)) {
    if (payload.cast<bool>()) shape.payload = scene.scene()->payload ? *scene.scene()->payload : Payload{};
    return shape;
  }
  shape.payload = payload.cast<Payload>();
  return shape;
}

BodySampling sampling(int nTheta, int nL, int capRings) {
  BodySampling s;
  s.nTheta = nTheta;
  s.nL = nL;
  s.capRings = capRings;
  return s;
}

py::tuple clearanceBatch(const PyScene& scene, const Rows& positions, const Rows& radii,
                         const std::optional<Rows>& rotations, const py::object& payload, int nTheta, int nL,
                         int capRings) {
  if (positions.ndim() != 2 || positions.shape(1) != 3)
    throw InputError("positions", "expected an (N, 3) array");
  const py::ssize_t n = positions.shape(0);
  if (radii.ndim() != 1 || radii.shape(0) != n) throw InputError("radii", "expected an (N,) array");
  if (rotations && (rotations->ndim() != 3 || rotations->shape(0) != n || rotations->shape(1) != 3 ||
                    rotations->shape(2) != 3))
    throw InputError("rotations", "expected an (N, 3, 3) array");
  const BodyShape shape = bodyShape(scene, payload);
  const BodySampling s = sampling(nTheta, nL, capRings);
  shape.sample(s);  // a bad sampling is an InputError before any work
  const RobotModelPtr robot = defaultRobot();
  auto p = positions.unchecked<2>();
  auto r = radii.unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p(i, k)))
        throw InputError("positions", "row " + std::to_string(i) + " is not finite");
    if (!(r(i) >= robot->minRadius() - 1e-12 && r(i) <= robot->maxRadius() + 1e-12))
      throw InputError("radii", "row " + std::to_string(i) + " lies outside the robot's radius limits");
  }
  py::array_t<double> clearance(n);
  py::array_t<bool> collision(n);
  auto c = clearance.mutable_unchecked<1>();
  auto hit = collision.mutable_unchecked<1>();
  // The NumPy views are taken while the GIL is held; the loop below touches no Python object.
  const double* rot = rotations ? rotations->data() : nullptr;
  {
    py::gil_scoped_release release;
    ShapeClearance model(scene.field(), shape, s);
    model.setSkipMargin(std::numeric_limits<double>::infinity());  // exact values, as check()
    const auto checker = scene.checker(shape);
    for (py::ssize_t i = 0; i < n; ++i) {
      BodyPose pose;
      pose.position = Eigen::Vector3d(p(i, 0), p(i, 1), p(i, 2));
      pose.radius = r(i);
      if (rot)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) pose.rotation(a, b) = rot[9 * i + 3 * a + b];
      c(i) = model.evaluate(pose.position, pose.radius, pose.rotation).clearance;
      hit(i) = checker->inCollision(pose);
    }
  }
  return py::make_tuple(clearance, collision);
}

// The bench's rows as columns of NumPy arrays (one entry per (N_theta, N_l)).
py::dict benchColumns(const CollisionBenchResult& result) {
  const std::size_t n = result.rows.size();
  auto column = [n](auto get) {
    py::array_t<double> a(n);
    auto v = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) v(i) = get(i);
    return a;
  };
  const auto& rows = result.rows;
  py::dict d;
  d["n_theta"] = column([&](std::size_t i) { return rows[i].nTheta; });
  d["n_l"] = column([&](std::size_t i) { return rows[i].nL; });
  d["points"] = column([&](std::size_t i) { return double(rows[i].points); });
  d["states"] = column([&](std::size_t i) { return double(rows[i].states); });
  d["fcl_collisions"] = column([&](std::size_t i) { return double(rows[i].fclCollisions); });
  d["missed"] = column([&](std::size_t i) { return double(rows[i].missed); });
  d["false_alarms"] = column([&](std::size_t i) { return double(rows[i].falseAlarms); });
  d["missed_at_margin"] = column([&](std::size_t i) { return double(rows[i].missedAtMargin); });
  d["false_alarms_at_margin"] = column([&](std::size_t i) { return double(rows[i].falseAlarmsAtMargin); });
  d["worst_missed_clearance_m"] = column([&](std::size_t i) { return rows[i].worstMissedClearance; });
  d["clearance_cpu_ns"] = column([&](std::size_t i) { return rows[i].clearanceNs; });
  d["fcl_cpu_ns"] = column([&](std::size_t i) { return rows[i].fclNs; });
  return d;
}

}  // namespace

void bindCollision(py::module_& m) {
  py::class_<PoseCheckResult>(m, "CheckResult", "Clearance and exact verdict of one pose")
      .def_readonly("clearance_m", &PoseCheckResult::clearance, "Sampled-point clearance, m")
      .def_readonly("sample_points", &PoseCheckResult::samplePoints)
      .def_readonly("payload", &PoseCheckResult::payload)
      .def_readonly("inside_bounds", &PoseCheckResult::insideBounds)
      .def_readonly("fcl_collision", &PoseCheckResult::collision, "The exact FCL verdict")
      .def_property_readonly("verdict",
                             [](const PoseCheckResult& r) { return r.collision ? "collision" : "free"; })
      .def("__repr__", [](const PoseCheckResult& r) {
        return "<morphplan.CheckResult clearance_m=" + std::to_string(r.clearance) +
               " verdict=" + (r.collision ? "collision" : "free") + ">";
      });

  m.def(
      "check",
      [](const PyScene& scene, const Eigen::Vector3d& position, double radius, bool payload, double roll,
         double pitch, double yaw, int nTheta, int nL, int capRings) {
        PoseQuery q;
        q.position = position;
        q.radius = radius;
        q.payload = payload;
        q.rollDeg = roll;
        q.pitchDeg = pitch;
        q.yawDeg = yaw;
        q.sampling = sampling(nTheta, nL, capRings);
        return checkPose(*scene.scene(), *defaultRobot(), q);
      },
      py::arg("scene"), py::arg("position"), py::arg("radius"), py::arg("payload") = false,
      py::arg("roll") = 0.0, py::arg("pitch") = 0.0, py::arg("yaw") = 0.0, py::arg("n_theta") = 16,
      py::arg("n_l") = 2, py::arg("cap_rings") = 0, py::call_guard<py::gil_scoped_release>(),
      "Clearance (m) and exact FCL verdict of one pose, as `morphplan check` (angles in degrees)");

  m.def("clearance", &clearanceBatch, py::arg("scene"), py::arg("positions"), py::arg("radii"),
        py::arg("rotations") = py::none(), py::arg("payload") = py::none(), py::arg("n_theta") = 16,
        py::arg("n_l") = 2, py::arg("cap_rings") = 0,
        "Sampled-point clearance (m) and exact FCL verdict of N poses: positions (N, 3), radii (N,), "
        "rotations (N, 3, 3) or None (upright); returns (clearance (N,), collision (N,) bool)");

  m.def(
      "collision_bench",
      [](const std::string& scenePath, const std::optional<Payload>& payload, const std::vector<int>& nTheta,
         const std::vector<int>& nL, int samples, std::uint64_t seed, double margin) {
        CollisionBenchOptions o;
        o.scenePath = scenePath;
        o.payload = payload;
        o.nTheta = nTheta;
        o.nL = nL;
        o.samples = samples;
        o.seed = seed;
        if (!(margin >= 0.0)) throw InputError("--margin", "must be >= 0");
        o.margin = margin;
        const RobotModelPtr robot = defaultRobot();
        o.rMin = robot->minRadius();
        o.rMax = robot->maxRadius();
        o.height = robot->height();
        std::ostringstream progress;
        CollisionBenchResult result;
        {
          py::gil_scoped_release release;
          result = runCollisionBench(o, progress);
        }
        py::dict d = benchColumns(result);
        d["scene"] = result.sceneName;
        d["csv"] = collisionBenchCsv(result);
        d["markdown"] = collisionBenchMarkdown(result, o);
        return d;
      },
      py::arg("scene_path") = "", py::arg("payload") = py::none(),
      py::arg("n_theta") = std::vector<int>{8, 16, 32}, py::arg("n_l") = std::vector<int>{1, 2, 4},
      py::arg("samples") = 2000, py::arg("seed") = 1, py::arg("margin") = 0.05,
      "`morphplan bench collision` (scene_path '' = a generated narrow_gaps scene of that seed): random "
      "states near obstacles, the sampled-point model at each "
      "(N_theta, N_l) against the exact FCL check; a dict of NumPy columns (missed, false_alarms, "
      "clearance_cpu_ns, fcl_cpu_ns, ...) plus 'csv' and 'markdown' texts");
}

}  // namespace morphplan::python
