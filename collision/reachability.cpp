#include "collision/reachability.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <queue>
#include <sstream>
#include <vector>

#include "collision/reachability_cell.h"

namespace morphplan {
namespace {

using Clock = std::chrono::steady_clock;

// Labels of the flood: calloc'd so that untouched pages of a large grid cost nothing.
enum Label : std::uint8_t { kUnseen = 0, kStartSide = 1, kGoalSide = 2, kRejected = 3 };

struct FreeDeleter {
  void operator()(std::uint8_t* p) const { std::free(p); }
};

/** One open voxel of a flood: squared distance (voxels) to the other end, then the voxel. */
struct Entry {
  std::int64_t priority;
  std::int64_t index;
  Eigen::Vector3i voxel;
  bool operator>(const Entry& o) const {
    return priority != o.priority ? priority > o.priority : index > o.index;
  }
};

/** One of the two floods: best-first towards the other end's voxel. */
struct Side {
  Label label;
  Eigen::Vector3i target;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::size_t labelled = 0;
};

std::string pointText(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/** The two floods over one grid; run() returns which side ran out first, if any. */
class Flood {
 public:
  Flood(const ReachabilityCellTest& test, const Eigen::Vector3i& dims, double timeBudgetS)
      : test_(test), dims_(dims), timeBudgetS_(timeBudgetS), t0_(Clock::now()) {
    const std::size_t n = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
    labels_.reset(static_cast<std::uint8_t*>(std::calloc(n, 1)));
  }

  bool allocated() const { return labels_ != nullptr; }

  /** Seeds side `s` at `voxel`; false when the voxel fails the test (nothing can be said). */
  bool seed(Side& s, const Eigen::Vector3i& voxel) {
    if (!test_.inRegion(voxel) || !test_.passes(voxel)) return false;
    const std::int64_t i = index(voxel);
    if (labels_.get()[i] != kUnseen) return true;  // both ends in one voxel: met already
    labels_.get()[i] = s.label;
    ++s.labelled;
    s.open.push({0, i, voxel});
    return true;
  }

  /** Alternates single expansions; the side that ran out, nullptr when they met (or the time
   *  cap was reached: timedOut()). */
  const Side* run(Side& a, Side& b) {
    for (std::size_t step = 0;; ++step) {
      if ((step & 1023) == 0 && std::chrono::duration<double>(Clock::now() - t0_).count() > timeBudgetS_) {
        timedOut_ = true;
        return nullptr;
      }
      Side& s = (step % 2 == 0) ? a : b;
      Side& other = (step % 2 == 0) ? b : a;
      if (s.open.empty()) return &s;
      if (expand(s, other.label)) return nullptr;
    }
  }

  bool timedOut() const { return timedOut_; }
  std::size_t rejected() const { return rejected_; }

 private:
  std::int64_t index(const Eigen::Vector3i& v) const {
    return (static_cast<std::int64_t>(v.x()) * dims_.y() + v.y()) * dims_.z() + v.z();
  }

  /** Pops one voxel of `s` and labels its passing 26-neighbours; true when one carries the
   *  other side's label (the floods met). */
  bool expand(Side& s, Label otherLabel) {
    const Entry e = s.open.top();
    s.open.pop();
    std::uint8_t* labels = labels_.get();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i n = e.voxel + Eigen::Vector3i(dx, dy, dz);
          if (!test_.inRegion(n)) continue;
          const std::int64_t i = index(n);
          const std::uint8_t l = labels[i];
          if (l == otherLabel) return true;
          if (l != kUnseen) continue;
          if (!test_.passes(n)) {
            labels[i] = kRejected;
            ++rejected_;
            continue;
          }
          labels[i] = s.label;
          ++s.labelled;
          s.open.push({(n - s.target).cast<std::int64_t>().squaredNorm(), i, n});
        }
    return false;
  }

  const ReachabilityCellTest& test_;
  Eigen::Vector3i dims_;
  double timeBudgetS_;
  Clock::time_point t0_;
  std::unique_ptr<std::uint8_t, FreeDeleter> labels_;
  bool timedOut_ = false;
  std::size_t rejected_ = 0;
};

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

const char* toString(Reachability verdict) {
  switch (verdict) {
    case Reachability::Reachable: return "reachable";
    case Reachability::StartEnclosed: return "start_enclosed";
    case Reachability::GoalEnclosed: return "goal_enclosed";
  }
  return "unknown";
}

double cylinderCentreClearance(double radius, double height) {
  return std::max(0.0, std::min(radius, 0.5 * height));
}

ReachabilityResult checkReachability(const DistanceField& field, const Bounds& bounds,
                                     const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                     double bodyClearance, const ReachabilityOptions& options) {
  const auto t0 = Clock::now();
  ReachabilityResult result;
  const ReachabilityCellTest test(field, bounds, bodyClearance, options);
  Flood flood(test, field.dimensions(), options.timeBudgetS);
  const auto finish = [&](const std::string& message) {
    result.message = message;
    result.wallTimeS = secondsSince(t0);
    return result;
  };
  if (!test.regionNonEmpty() || !flood.allocated())
    return finish("not decided: no voxel can hold the body centre");
  Side startSide{kStartSide, test.voxelOf(goal), {}, 0};
  Side goalSide{kGoalSide, test.voxelOf(start), {}, 0};
  if (!flood.seed(startSide, test.voxelOf(start)))
    return finish("not decided: the start's voxel fails the free-space test");
  if (!flood.seed(goalSide, test.voxelOf(goal)))
    return finish("not decided: the goal's voxel fails the free-space test");
  const Side* exhausted = goalSide.labelled == 0 ? nullptr : flood.run(startSide, goalSide);
  result.visitedCells = startSide.labelled + goalSide.labelled + flood.rejected();
  if (flood.timedOut()) return finish("not decided: time cap reached");
  if (!exhausted) return finish("");
  const bool startEnclosed = exhausted == &startSide;
  const double res = field.resolution();
  result.verdict = startEnclosed ? Reachability::StartEnclosed : Reachability::GoalEnclosed;
  result.enclosedVolumeM3 = static_cast<double>(exhausted->labelled) * res * res * res;
  std::ostringstream m;
  m << (startEnclosed ? "the start " + pointText(start) : "the goal " + pointText(goal))
    << " lies in an enclosed free region of " << std::setprecision(3) << result.enclosedVolumeM3 << " m^3";
  return finish(m.str());
}

}  // namespace morphplan
