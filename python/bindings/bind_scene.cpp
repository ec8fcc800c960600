// Scenes (loaded from YAML or .bt/.ot, or generated from a preset) and payloads.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdio>

#include "core/scene_generator.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace morphplan::python {

PyScene::PyScene(ScenePtr scene) : scene_(std::move(scene)) {}

DistanceFieldPtr PyScene::field() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!field_) field_ = DistanceField::fromScene(*scene_, 2.0);
  return field_;
}

std::shared_ptr<const FclCollisionChecker> PyScene::checker(const BodyShape& shape) const {
  char key[256] = "none";
  if (shape.payload) {
    const Payload& p = *shape.payload;
    std::snprintf(key, sizeof(key), "%d %.17g %.17g %.17g %.17g %.17g %.17g", static_cast<int>(p.shape),
                  p.size.x(), p.size.y(), p.size.z(), p.offset.x(), p.offset.y(), p.offset.z());
  }
  const std::string id = std::to_string(shape.height) + " " + key;
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = checkers_[id];
  if (!slot) slot = std::make_shared<const FclCollisionChecker>(*scene_, shape);
  return slot;
}

RobotModelPtr defaultRobot() {
  static const RobotModelPtr robot = RobotModel::loadDefault();
  return robot;
}

namespace {

std::optional<py::dict> endpoint(const std::optional<EndpointState>& e) {
  if (!e) return std::nullopt;
  py::dict d;
  d["position"] = e->position;
  d["radius"] = e->radius ? py::cast(*e->radius) : py::none();
  return d;
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<Payload>(m, "Payload", "A rigid payload held in the body frame (SI units)")
      .def(py::init([](const std::string& shape, const Eigen::Vector3d& size, const Eigen::Vector3d& offset,
                       double mass) {
             Payload p;
             p.shape = parsePayloadShape(shape, "payload.shape");
             p.size = size;
             p.offset = offset;
             p.mass = mass;
             p.validate("payload");
             return p;
           }),
           py::arg("shape") = "box", py::arg("size") = Payload{}.size, py::arg("offset") = Payload{}.offset,
           py::arg("mass") = Payload{}.mass,
           "shape 'box' (size = x, y, z extents, m) or 'cylinder' (size[0] = diameter, size[2] = height); "
           "offset = centre in the body frame, m; mass, kg")
      .def_property_readonly(
          "shape", [](const Payload& p) { return p.shape == Payload::Shape::Box ? "box" : "cylinder"; })
      .def_readonly("size", &Payload::size, "Extents, m")
      .def_readonly("offset", &Payload::offset, "Centre in the body frame, m")
      .def_readonly("mass", &Payload::mass, "Mass, kg")
      .def("__repr__", [](const Payload& p) {
        char buf[160];
        std::snprintf(buf, sizeof(buf), "Payload('%s', size=[%g, %g, %g], offset=[%g, %g, %g])",
                      p.shape == Payload::Shape::Box ? "box" : "cylinder", p.size.x(), p.size.y(), p.size.z(),
                      p.offset.x(), p.offset.y(), p.offset.z());
        return std::string(buf);
      });

  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene", "A loaded or generated scene")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene()->name; })
      .def_property_readonly("source_path", [](const PyScene& s) { return s.scene()->sourcePath; })
      .def_property_readonly(
          "resolution", [](const PyScene& s) { return s.scene()->resolution; }, "Octree resolution, m")
      .def_property_readonly("bounds_min", [](const PyScene& s) { return s.scene()->bounds.min; })
      .def_property_readonly("bounds_max", [](const PyScene& s) { return s.scene()->bounds.max; })
      .def_property_readonly(
          "start", [](const PyScene& s) { return endpoint(s.scene()->start); },
          "{'position', 'radius'} or None")
      .def_property_readonly(
          "goal", [](const PyScene& s) { return endpoint(s.scene()->goal); },
          "{'position', 'radius'} or None")
      .def_property_readonly(
          "payload", [](const PyScene& s) { return s.scene()->payload; },
          "The scene's payload (grasp-transport scenes) or None")
      .def_property_readonly("occupied_voxels",
                             [](const PyScene& s) { return s.scene()->occupiedLeafCount(); })
      .def(
          "save", [](const PyScene& s, const std::string& path) { saveScene(*s.scene(), path); },
          py::arg("yaml_path"), "Writes the scene YAML and its .bt map next to it")
      .def("__repr__", [](const PyScene& s) { return "<morphplan.Scene '" + s.scene()->name + "'>"; });

  m.def(
      "load_scene", [](const std::string& path) { return std::make_shared<PyScene>(loadScene(path)); },
      py::arg("path"), "Loads a scene YAML or a .bt/.ot map", py::call_guard<py::gil_scoped_release>());
  m.def(
      "generate_scene",
      [](const std::string& preset, std::uint64_t seed) {
        return std::make_shared<PyScene>(std::make_shared<const Scene>(generateScene(preset, seed)));
      },
      py::arg("preset"), py::arg("seed") = 1, "Generates a preset scene (see scene_presets())",
      py::call_guard<py::gil_scoped_release>());
  m.def("scene_presets", &scenePresetNames, "Names of the scene generator's presets");
}

}  // namespace morphplan::python
