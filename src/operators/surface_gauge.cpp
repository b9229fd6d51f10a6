#include "cpm/operators/surface_gauge.hpp"

#include <cmath>
#include <limits>

namespace cpm {

void surface_top_heights(const std::vector<Real>& points, const std::vector<Real>& gauge_x, Real half_width,
                         Real band, MPI_Comm comm, std::vector<double>& top) {
  const size_t ng = gauge_x.size(), np = points.size() / 2;
  const double lowest = -std::numeric_limits<double>::infinity();
  std::vector<double> ymax(ng, lowest), gmax(ng);
  for (size_t k = 0; k < np; ++k)
    for (size_t g = 0; g < ng; ++g)
      if (std::fabs(points[2 * k] - gauge_x[g]) < half_width && points[2 * k + 1] > ymax[g]) ymax[g] = points[2 * k + 1];
  MPI_Allreduce(ymax.data(), gmax.data(), (int)ng, MPI_DOUBLE, MPI_MAX, comm);
  std::vector<double> acc(2 * ng, 0.0), glob(2 * ng);
  for (size_t k = 0; k < np; ++k)
    for (size_t g = 0; g < ng; ++g) {
      const Real d = std::fabs(points[2 * k] - gauge_x[g]);
      if (d >= half_width || points[2 * k + 1] < gmax[g] - band) continue;
      const Real w = 1 - d / half_width;
      acc[2 * g] += w * points[2 * k + 1];
      acc[2 * g + 1] += w;
    }
  MPI_Allreduce(acc.data(), glob.data(), (int)acc.size(), MPI_DOUBLE, MPI_SUM, comm);
  top.assign(ng, NAN);
  for (size_t g = 0; g < ng; ++g)
    if (glob[2 * g + 1] > 0) top[g] = glob[2 * g] / glob[2 * g + 1];
}

}  // namespace cpm
