// The bounded separable transform: z by two scans, y and x by parabola envelopes, each pass
// writing only what the next one reads.
#include "collision/bounded_edt.h"

#include <algorithm>
#include <cstring>

namespace morphplan {

void BoundedEdt::envelope(int n, double capSq) {
  constexpr double kFar = 1e30;
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f_[q] > capSq) continue;  // beyond the cap: cannot give a distance within it
    const double fq = f_[q] + static_cast<double>(q) * q;
    while (true) {
      if (k < 0) {
        k = 0;
        v_[0] = q;
        z_[0] = -kFar;
        z_[1] = kFar;
        break;
      }
      const int p = v_[k];
      const double s = (fq - (f_[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= z_[k]) {
        --k;
        continue;
      }
      ++k;
      v_[k] = q;
      z_[k] = s;
      z_[k + 1] = kFar;
      break;
    }
  }
  if (k < 0) {
    std::fill(d_.begin(), d_.begin() + n, static_cast<double>(kFarSquared));
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z_[k + 1] < q) ++k;
    const double dq = q - v_[k];
    const double d = dq * dq + f_[v_[k]];
    d_[q] = d > capSq ? static_cast<double>(kFarSquared) : d;
  }
}

void BoundedEdt::run(const std::uint8_t* occ, const Eigen::Vector3i& window, std::uint8_t target,
                     const VoxelBox& out, int capCells, const LineSink& sink) {
  const int wx = window.x(), wy = window.y(), wz = window.z();
  const int oz = out.dims.z(), z0 = out.lo.z();
  const double capSq = static_cast<double>(capCells) * capCells;
  const int longest = std::max(wx, std::max(wy, wz));
  v_.resize(longest);
  z_.resize(longest + 1);
  f_.resize(longest);
  d_.resize(longest);
  a_.assign(static_cast<std::size_t>(wx) * wy * oz, kFarSquared);

  // z: distance to the nearest target along each line (a scan each way), for the out z range.
  std::vector<int>& last = v_;
  for (int x = 0; x < wx; ++x)
    for (int y = 0; y < wy; ++y) {
      const std::uint8_t* line = occ + (static_cast<std::size_t>(x) * wy + y) * wz;
      const void* hit = std::memchr(line, target, static_cast<std::size_t>(wz));
      if (!hit) continue;  // no target on this line: stays far
      int prev = -(1 << 29);
      for (int z = 0; z < wz; ++z) {
        if (line[z] == target) prev = z;
        last[z] = prev;
      }
      float* dst = a_.data() + (static_cast<std::size_t>(x) * wy + y) * oz;
      int next = 1 << 29;
      for (int z = wz - 1; z >= z0; --z) {
        if (line[z] == target) next = z;
        if (z >= z0 + oz) continue;
        const int d = std::min(z - last[z], next - z);
        dst[z - z0] = d > capCells ? kFarSquared : static_cast<float>(d * d);
      }
    }

  // y: envelope along y for every window x and out z; only the out y range is written back.
  const int y0 = out.lo.y(), oy = out.dims.y();
  const std::ptrdiff_t ay = oz, ax = static_cast<std::ptrdiff_t>(wy) * oz;
  for (int x = 0; x < wx; ++x)
    for (int z = 0; z < oz; ++z) {
      float* col = a_.data() + x * ax + z;
      bool any = false;
      for (int y = 0; y < wy; ++y) {
        f_[y] = col[y * ay];
        any = any || f_[y] <= capSq;
      }
      if (!any) continue;
      envelope(wy, capSq);
      for (int y = y0; y < y0 + oy; ++y) col[y * ay] = static_cast<float>(d_[y]);
    }

  // x: envelope along x for the out y and z ranges, handed to the sink line by line.
  for (int y = y0; y < y0 + oy; ++y)
    for (int z = 0; z < oz; ++z) {
      const float* col = a_.data() + y * ay + z;
      bool any = false;
      for (int x = 0; x < wx; ++x) {
        f_[x] = col[x * ax];
        any = any || f_[x] <= capSq;
      }
      if (any)
        envelope(wx, capSq);
      else
        std::fill(d_.begin(), d_.begin() + wx, static_cast<double>(kFarSquared));
      sink(y, z0 + z, d_.data());
    }
}

}  // namespace morphplan
