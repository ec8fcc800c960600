// The sampled-point model against the exact checker, per surface resolution.
#include "bench/collision_bench.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>

#include "collision/fcl_checker.h"
#include "collision/shape_clearance.h"
#include "core/errors.h"
#include "core/scene_generator.h"

namespace morphplan {
namespace {

using Clock = std::chrono::steady_clock;

// Our own mapping from the engine to reals, so the states do not depend on the standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::mt19937_64 engine_;
};

struct State {
  BodyPose pose;
};

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Thread CPU time, s: on a shared machine this is the cost of the work itself, while wall
// time also counts the time other processes held the core.
double threadCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Mean CPU time per state of the fastest of several passes over all states (at least 5
// passes and 50 ms of CPU), so that cache-cold first passes do not land in the figure.
template <class Pass>
double bestPassNs(std::size_t states, Pass&& pass) {
  if (states == 0) return 0.0;
  double best = std::numeric_limits<double>::infinity(), total = 0.0;
  for (int k = 0; k < 5 || (total < 0.05 && k < 1000); ++k) {
    const double t0 = threadCpuSeconds();
    pass();
    const double dt = threadCpuSeconds() - t0;
    total += dt;
    best = std::min(best, dt);
  }
  return 1e9 * best / static_cast<double>(states);
}

std::string fmt(double x, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", precision, x);
  return buf;
}

// States with the body origin near an obstacle surface and the whole body inside the bounds
// (leaving the bounds is a collision for FCL only, which would not be a fair count), drawn from
// one stream; the shard keeps state k when it owns k, so every shard sees the same states.
std::vector<State> drawShardStates(const Scene& scene, const DistanceField& field,
                                   const ShapeClearance& reference, const CollisionBenchOptions& options) {
  const double bound = reference.boundingRadius(options.rMax);
  std::vector<State> states;
  Rng rng(options.seed);
  const Eigen::Vector3d lo = scene.bounds.min.array() + bound, hi = scene.bounds.max.array() - bound;
  if (!(hi.array() > lo.array()).all()) throw InputError("scene", "bounds are too small for the body");
  const long maxAttempts = 2000L * options.samples;
  std::size_t drawn = 0;
  for (long attempt = 0; attempt < maxAttempts && static_cast<int>(drawn) < options.samples; ++attempt) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                            rng.uniform(lo.z(), hi.z()));
    const double r = rng.uniform(options.rMin, options.rMax);
    const double roll = rng.uniform(-options.maxTilt, options.maxTilt);
    const double pitch = rng.uniform(-options.maxTilt, options.maxTilt);
    const double yaw = rng.uniform(-M_PI, M_PI);
    if (field.distance(p) >= reference.boundingRadius(r) + options.nearDistance) continue;
    if (!options.shard.owns(drawn++)) continue;
    State s;
    s.pose.position = p;
    s.pose.radius = r;
    s.pose.rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    states.push_back(s);
  }
  if (drawn == 0) throw InputError("scene", "no state near an obstacle was found");
  return states;
}

void validate(const CollisionBenchOptions& options) {
  if (options.samples < 1) throw InputError("--samples", "must be at least 1");
  if (options.nTheta.empty() || options.nL.empty())
    throw InputError("--n-theta/--n-l", "need at least one value");
  for (const int n : options.nTheta)
    if (n < 3) throw InputError("--n-theta", "values must be at least 3, got " + std::to_string(n));
  for (const int n : options.nL)
    if (n < 1) throw InputError("--n-l", "values must be at least 1, got " + std::to_string(n));
  if (!(options.rMin > 0.0 && options.rMax >= options.rMin))
    throw InputError("radius range", "need 0 < r_min <= r_max");
}

// One sampling's row: its clearance timed on every state and compared with the FCL verdicts.
CollisionBenchRow samplingRow(const DistanceFieldPtr& field, const BodyShape& shape, int nTheta, int nL,
                              const std::vector<State>& states, const std::vector<char>& hit, double fclNs,
                              std::size_t collisions, const CollisionBenchOptions& options) {
  std::vector<double> clearance(states.size());
  BodySampling sampling;
  sampling.nTheta = nTheta;
  sampling.nL = nL;
  const ShapeClearance model(field, shape, sampling);
  CollisionBenchRow row;
  row.nTheta = nTheta;
  row.nL = nL;
  row.points = model.samples().size();
  row.states = states.size();
  row.fclCollisions = collisions;
  row.fclNs = fclNs;
  row.clearanceNs = bestPassNs(states.size(), [&] {
    for (std::size_t i = 0; i < states.size(); ++i)
      clearance[i] =
          model.evaluate(states[i].pose.position, states[i].pose.radius, states[i].pose.rotation).clearance;
  });
  for (std::size_t i = 0; i < states.size(); ++i) {
    const bool h = hit[i] != 0;
    if (h && clearance[i] >= 0.0) {
      ++row.missed;
      row.worstMissedClearance = std::max(row.worstMissedClearance, clearance[i]);
    }
    if (!h && clearance[i] < 0.0) ++row.falseAlarms;
    if (h && clearance[i] >= options.margin) ++row.missedAtMargin;
    if (!h && clearance[i] < options.margin) ++row.falseAlarmsAtMargin;
  }
  return row;
}

}  // namespace

CollisionBenchResult runCollisionBench(const CollisionBenchOptions& options, std::ostream& progress) {
  validate(options);

  Scene scene;
  if (options.scenePath.empty()) {
    scene = generateScene("narrow_gaps", options.seed);
  } else {
    scene = *loadScene(options.scenePath);
  }
  CollisionBenchResult result;
  result.sceneName = scene.name;
  result.resolution = scene.resolution;
  progress << "bench collision: scene " << scene.name << " (" << scene.resolution
           << " m), building the field\n";
  const auto t0 = Clock::now();
  const DistanceFieldPtr field = DistanceField::fromScene(scene);
  result.fieldBuildS = seconds(t0, Clock::now());

  BodyShape shape;
  shape.height = options.height;
  shape.payload = options.payload;
  const FclCollisionChecker checker(scene, shape);
  const ShapeClearance reference(field, shape);

  const std::vector<State> states = drawShardStates(scene, *field, reference, options);
  progress << "bench collision: " << states.size() << " states near obstacles"
           << (options.shard.count > 1 ? " in shard " + options.shard.text() : std::string()) << "\n";

  // The exact verdicts, timed.
  std::vector<char> hit(states.size());
  const double fclNs = bestPassNs(states.size(), [&] {
    for (std::size_t i = 0; i < states.size(); ++i) hit[i] = checker.inCollision(states[i].pose) ? 1 : 0;
  });
  std::size_t collisions = 0;
  for (const char h : hit) collisions += h;

  for (const int nTheta : options.nTheta) {
    for (const int nL : options.nL) {
      const CollisionBenchRow row =
          samplingRow(field, shape, nTheta, nL, states, hit, fclNs, collisions, options);
      progress << "bench collision: N_theta " << nTheta << " N_l " << nL << ": missed " << row.missed
               << ", false alarms " << row.falseAlarms << ", " << fmt(row.clearanceNs, 0) << " ns/query\n";
      result.rows.push_back(row);
    }
  }
  return result;
}

std::string collisionBenchCsv(const CollisionBenchResult& result) {
  std::ostringstream out;
  out << "scene,n_theta,n_l,points,states,fcl_collisions,missed,false_alarms,missed_at_margin,"
         "false_alarms_at_margin,worst_missed_clearance_m,clearance_cpu_ns,fcl_cpu_ns\n";
  for (const auto& r : result.rows) {
    out << result.sceneName << ',' << r.nTheta << ',' << r.nL << ',' << r.points << ',' << r.states << ','
        << r.fclCollisions << ',' << r.missed << ',' << r.falseAlarms << ',' << r.missedAtMargin << ','
        << r.falseAlarmsAtMargin << ',' << fmt(r.worstMissedClearance, 4) << ',' << fmt(r.clearanceNs, 1)
        << ',' << fmt(r.fclNs, 1) << '\n';
  }
  return out.str();
}

std::string collisionBenchMarkdown(const CollisionBenchResult& result, const CollisionBenchOptions& options) {
  std::ostringstream out;
  const auto pct = [](std::size_t n, std::size_t of) {
    return of ? fmt(100.0 * n / of, 2) + "%" : std::string("-");
  };
  out << "# Collision model vs exact FCL check\n\n";
  out << "Scene `" << result.sceneName << "` (" << result.resolution << " m), field built in "
      << fmt(result.fieldBuildS, 3) << " s; " << (options.payload ? "with payload" : "no payload")
      << "; seed " << options.seed << "; margin " << options.margin << " m.\n";
  if (!result.rows.empty())
    out << result.rows.front().states << " states with the body origin within " << options.nearDistance
        << " m of an obstacle plus the bounding radius, " << result.rows.front().fclCollisions
        << " of them in collision (FCL). Missed: FCL collides but the model is >= threshold; "
           "false alarm: FCL free but the model is below it (percent of all states); worst missed: the "
           "largest "
           "clearance the model reported for a state FCL finds in collision. Times are thread CPU time per "
           "query (best of several passes).\n\n";
  if (options.shard.count > 1)
    out << "Shard " << options.shard.text() << " only: states k (in draw order) with k mod "
        << options.shard.count << " = " << options.shard.index - 1 << ".\n\n";
  out << "| N_theta | N_l | points | missed (<0) | false alarms (<0) | missed (<margin) | false alarms "
         "(<margin) | "
         "worst missed (m) | clearance ns/query | FCL ns/query |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : result.rows) {
    out << "| " << r.nTheta << " | " << r.nL << " | " << r.points << " | " << r.missed << " ("
        << pct(r.missed, r.states) << ") | " << r.falseAlarms << " (" << pct(r.falseAlarms, r.states)
        << ") | " << r.missedAtMargin << " (" << pct(r.missedAtMargin, r.states) << ") | "
        << r.falseAlarmsAtMargin << " (" << pct(r.falseAlarmsAtMargin, r.states) << ") | "
        << fmt(r.worstMissedClearance, 3) << " | " << fmt(r.clearanceNs, 0) << " | " << fmt(r.fclNs, 0)
        << " |\n";
  }
  return out.str();
}

std::vector<BenchFile> collisionBenchOutputs(const CollisionBenchResult& result,
                                             const CollisionBenchOptions& options) {
  return {{"collision.csv", collisionBenchCsv(result)},
          {"collision.md", collisionBenchMarkdown(result, options)},
          {kShardFileName, shardFileText(collisionBenchShardFile(result, options))}};
}

}  // namespace morphplan
