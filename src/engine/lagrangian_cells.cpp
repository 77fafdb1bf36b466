#include "dustflow/engine/lagrangian_cells.h"

#include <cmath>
#include <limits>
#include <map>

#include "dustflow/core/units.h"

namespace dustflow {
namespace {
// Signed shoelace area and the first moment ∫ϱ dA of the polygon.
void moments(const std::array<Point2, 4>& p, double& area, double& first_moment) {
  area = first_moment = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % 4];
    const double cross = a.rho * b.z - b.rho * a.z;
    area += 0.5 * cross;
    first_moment += cross * (a.rho + b.rho) / 6.0;
  }
}
}  // namespace

double quadrilateralArea(const std::array<Point2, 4>& p) {
  double a, m;
  moments(p, a, m);
  return std::abs(a);
}

double ringVolume(const std::array<Point2, 4>& p) {
  double a, m;
  moments(p, a, m);
  // V = 2π ∫ϱ dA = 2π ϱ_c A; the sign of the orientation cancels in m/a · |a|.
  return 2.0 * constants::kPi * std::abs(m);
}

std::vector<Point2> cadencePath(const Trajectory& t, const UnitSystem& units, double cadence_days) {
  std::vector<Point2> p;
  for (const Sample& s : t.samples) {
    const double days = units.scaledToDays(s.t);
    const long k = std::lround(days / cadence_days);
    if (k != static_cast<long>(p.size()) || std::abs(days - k * cadence_days) > 1e-6 * cadence_days)
      break;
    p.push_back({s.y[kRho], s.y[kZ]});
  }
  return p;
}

CellTable buildCells(const std::vector<std::array<int, 4>>& corners, double cadence_days,
                     double t_end_days, const UnitSystem& units,
                     const std::function<Trajectory(int)>& trajectory) {
  CellTable cells;
  const long n_times = static_cast<long>(std::floor(t_end_days / cadence_days + 1e-9)) + 1;
  for (long k = 0; k < n_times; ++k) cells.time_days.push_back(k * cadence_days);
  std::map<int, std::vector<Point2>> paths;  // corner grains only: (ϱ, z) per time index
  auto pathOf = [&](int id) -> const std::vector<Point2>& {
    auto it = paths.find(id);
    if (it != paths.end()) return it->second;
    return paths.emplace(id, cadencePath(trajectory(id), units, cadence_days)).first->second;
  };
  for (const auto& ids : corners) {
    cells.corners.push_back(ids);
    std::array<const std::vector<Point2>*, 4> p;
    for (int q = 0; q < 4; ++q) p[q] = &pathOf(ids[q]);
    const double v0 = ringVolume({(*p[0])[0], (*p[1])[0], (*p[2])[0], (*p[3])[0]});
    cells.volume0_rstar3.push_back(v0);
    for (long k = 0; k < n_times; ++k) {
      bool alive = true;
      for (int q = 0; q < 4; ++q) alive = alive && k < static_cast<long>(p[q]->size());
      cells.volume_ratio.push_back(
          alive ? ringVolume({(*p[0])[k], (*p[1])[k], (*p[2])[k], (*p[3])[k]}) / v0
                : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return cells;
}

}  // namespace dustflow
