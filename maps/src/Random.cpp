#include "swarmplan/maps/Random.hpp"

#include <limits>

namespace swarmplan {

double Rng::normalEdge(unsigned layer, double u) {
  if (layer == 0) {
    // Past r in the base strip: a draw from the tail x > r (Marsaglia 1964), x = r + e with e
    // exponential of rate r, kept with probability exp(-e^2 / 2), i.e. while 2 E >= e^2 for
    // E exponential of rate 1.
    const double r = detail::kZigTailStart;
    double e, rate1;
    do {
      e = -std::log(1.0 - uniform()) / r;  // 1 - uniform() lies in (0, 1]
      rate1 = -std::log(1.0 - uniform());
    } while (rate1 + rate1 < e * e);
    return u < 0.0 ? -(r + e) : r + e;
  }
  // Layer i is [0, X[i]) x [f(X[i]), f(X[i+1])] under f(x) = exp(-x^2 / 2); x = |u| X[i] lies
  // past X[i+1], where the curve crosses the layer. Its height, uniform in the layer and as a
  // fraction of f(x), runs from f0 = f(X[i]) / f(x) to f1 = f(X[i+1]) / f(x); below 1 it lies
  // under the curve.
  const double x = u * detail::kZigX[layer];
  const double xi = detail::kZigX[layer], next = detail::kZigX[layer + 1];
  const double f0 = std::exp(-0.5 * (xi * xi - x * x));
  const double f1 = std::exp(-0.5 * (next * next - x * x));
  if (f0 + uniform() * (f1 - f0) < 1.0) return x;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace swarmplan
