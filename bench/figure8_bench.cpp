#include "bench/figure8_bench.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/robot_model.h"
#include "pipeline/builtin_plugins.h"
#include "pipeline/closed_loop.h"

namespace morphplan {

PiecewiseTrajectory makeFigureEight(double peakSpeed, int laps, double rMin, double rMax, double amplitude,
                                    double height, int piecesPerLap) {
  if (!(peakSpeed > 0.0) || !std::isfinite(peakSpeed))
    throw InputError("--speeds", "speeds must be positive");
  if (laps < 1) throw InputError("--laps", "must be at least 1");
  const double A = amplitude;
  const double w = peakSpeed / (std::sqrt(2.0) * A);
  const double rm = 0.5 * (rMin + rMax), ra = 0.5 * (rMax - rMin);
  // Flat output and its first two derivatives at time t.
  auto sample = [&](double t, int order) {
    const double s1 = std::sin(w * t), c1 = std::cos(w * t), s2 = std::sin(2 * w * t),
                 c2 = std::cos(2 * w * t);
    Eigen::Vector4d o;
    if (order == 0) o << A * s1, 0.5 * A * s2, height, rm + ra * c2;
    if (order == 1) o << A * w * c1, A * w * c2, 0.0, -2 * w * ra * s2;
    if (order == 2) o << -A * w * w * s1, -2 * A * w * w * s2, 0.0, -4 * w * w * ra * c2;
    return o;
  };
  const int n = laps * piecesPerLap;
  const double d = (2.0 * M_PI / w) / piecesPerLap;
  std::vector<TrajectoryPiece> pieces(n);
  for (int i = 0; i < n; ++i) {
    const double t0 = i * d, t1 = (i + 1) * d;
    const Eigen::Vector4d p0 = sample(t0, 0), v0 = sample(t0, 1), a0 = sample(t0, 2);
    const Eigen::Vector4d dp = sample(t1, 0) - (p0 + v0 * d + 0.5 * a0 * d * d);
    const Eigen::Vector4d dv = sample(t1, 1) - (v0 + a0 * d);
    const Eigen::Vector4d da = sample(t1, 2) - a0;
    TrajectoryPiece& piece = pieces[i];
    piece.duration = d;
    piece.coefficients.row(0) = p0.transpose();
    piece.coefficients.row(1) = v0.transpose();
    piece.coefficients.row(2) = 0.5 * a0.transpose();
    piece.coefficients.row(3) = ((10.0 * dp - 4.0 * d * dv + 0.5 * d * d * da) / std::pow(d, 3)).transpose();
    piece.coefficients.row(4) = ((-15.0 * dp + 7.0 * d * dv - d * d * da) / std::pow(d, 4)).transpose();
    piece.coefficients.row(5) = ((6.0 * dp - 3.0 * d * dv + 0.5 * d * d * da) / std::pow(d, 5)).transpose();
  }
  return PiecewiseTrajectory(std::move(pieces));
}

std::vector<Figure8Result> runFigure8Bench(const Figure8Options& options, std::ostream& progress) {
  const RobotModelPtr robot = RobotModel::loadDefault();
  const PluginRegistry registry = makeBuiltinRegistry();
  std::vector<Figure8Result> results;
  std::size_t k = 0;
  for (double speed : options.speeds) {
    // The reference is fitted only when one of this speed's runs is ours.
    bool ours = false;
    for (std::size_t c = 0; c < options.controllers.size(); ++c) ours = ours || options.shard.owns(k + c);
    if (!ours) {
      k += options.controllers.size();
      continue;
    }
    // One lap more than is flown, so the horizon never sees the path end.
    const PiecewiseTrajectory ref =
        makeFigureEight(speed, options.laps + 1, robot->minRadius(), robot->maxRadius(), options.amplitude);
    const double lapTime = ref.duration() / (options.laps + 1);
    for (const std::string& name : options.controllers) {
      if (!options.shard.owns(k++)) continue;
      ControllerPtr controller = registry.makeController(name, Params("controller " + name));
      ClosedLoopOptions loop;
      loop.seed = options.seed;
      loop.duration = lapTime * options.laps;
      const ClosedLoopResult r = runClosedLoop(robot, *controller, ref, options.disturbances, loop);
      Figure8Result out;
      out.run = k - 1;
      out.controller = name;
      out.speed = speed;
      out.rmse = r.rmse;
      out.maxError = r.maxError;
      out.diverged = r.diverged;
      out.simulatedSeconds = r.simulatedSeconds;
      out.wallSeconds = r.wallSeconds;
      results.push_back(out);
      progress << "figure8 speed " << speed << " m/s " << name << ": rmse " << r.rmse << " m, max "
               << r.maxError << " m" << (r.diverged ? " (diverged: " + r.divergence + ")" : "") << ", "
               << r.wallSeconds << " s wall (" << r.cpuSeconds << " s CPU) for " << r.simulatedSeconds
               << " s\n";
    }
  }
  return results;
}

std::string figure8Csv(const std::vector<Figure8Result>& results) {
  std::ostringstream os;
  os << std::setprecision(6) << "controller,speed_mps,rmse_m,max_error_m,diverged,simulated_s,wall_s\n";
  for (const auto& r : results) {
    os << r.controller << ',' << r.speed << ',' << r.rmse << ',' << r.maxError << ',' << (r.diverged ? 1 : 0)
       << ',' << r.simulatedSeconds << ',' << r.wallSeconds << '\n';
  }
  return os.str();
}

std::string figure8Markdown(const std::vector<Figure8Result>& results, const Figure8Options& options) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(4);
  os << "# Figure-eight tracking\n\n"
     << "Disturbances: `" << options.disturbanceSource << "`; " << options.laps << " laps, amplitude "
     << options.amplitude << " m, seed " << options.seed << ".\n\n";
  if (options.shard.count > 1)
    os << "Shard " << options.shard.text() << " only: runs k (speed index x controllers + controller index) "
       << "with k mod " << options.shard.count << " = " << options.shard.index - 1 << ".\n\n";
  os << "| speed (m/s) | controller | RMSE (m) | max error (m) | diverged |\n|---|---|---|---|---|\n";
  std::map<double, std::map<std::string, double>> rmse;
  for (const auto& r : results) {
    os << "| " << std::setprecision(1) << r.speed << std::setprecision(4) << " | " << r.controller << " | "
       << r.rmse << " | " << r.maxError << " | " << (r.diverged ? "yes" : "no") << " |\n";
    if (!r.diverged) rmse[r.speed][r.controller] = r.rmse;
  }
  os << "\n| speed (m/s) | nmpc RMSE (m) | nmpc_enhanced RMSE (m) | reduction |\n|---|---|---|---|\n";
  for (const auto& [speed, byName] : rmse) {
    auto b = byName.find("nmpc"), e = byName.find("nmpc_enhanced");
    if (b == byName.end() || e == byName.end()) continue;
    os << "| " << std::setprecision(1) << speed << std::setprecision(4) << " | " << b->second << " | "
       << e->second << " | " << std::setprecision(1) << 100.0 * (b->second - e->second) / b->second
       << "% |\n";
  }
  return os.str();
}

std::vector<BenchFile> figure8Outputs(const std::vector<Figure8Result>& results,
                                      const Figure8Options& options) {
  return {{"figure8.csv", figure8Csv(results)},
          {"figure8.md", figure8Markdown(results, options)},
          {kShardFileName, shardFileText(figure8ShardFile(results, options))}};
}

}  // namespace morphplan
