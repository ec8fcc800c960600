// Helpers shared by the presets.
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan::detail {

double gridCoord(double units, double res) {
  // With res = 1/N (0.1, 0.02, ...) dividing keeps coordinates exact in decimal (4.9, not
  // 4.9000000000000004), so the YAML stays readable.
  const double inv = 1.0 / res;
  if (std::abs(inv - std::round(inv)) < 1e-9) return units / std::round(inv);
  return units * res;
}

double roundMm(double x) {
  return std::round(x * 1000.0) / 1000.0;
}

void requireRange(double value, double lo, double hi, const std::string& name) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "], got " << value;
    throw InputError(name, os.str());
  }
}

Primitive makeCylinder(double x, double y, double z, double radius, double height) {
  Primitive p;
  p.kind = Primitive::Kind::Cylinder;
  p.centre = Eigen::Vector3d(x, y, z);
  p.radius = radius;
  p.height = height;
  return p;
}

Primitive makeBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  Primitive p;
  p.kind = Primitive::Kind::Box;
  p.centre = centre;
  p.size = size;
  return p;
}

void finishScene(Scene& scene) {
  scene.octree = rasterisePrimitives(scene.primitives, scene.bounds, scene.resolution);
}

}  // namespace morphplan::detail
