#include "optimize/fit_canonical.h"
#include "optimize/internal/fit_canonical_reference.h"

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "core/errors.h"
#include "optimize/internal/procrustes.h"

namespace tessella {
namespace {

std::vector<internal::PlanarTriangle> planar_all(const std::vector<Eigen::Matrix3d>& triangles) {
  if (triangles.empty()) throw InvalidInput("fit_canonical: the class has no triangles");
  std::vector<internal::PlanarTriangle> planar;
  planar.reserve(triangles.size());
  for (const Eigen::Matrix3d& t : triangles) planar.push_back(internal::make_planar(t));
  return planar;
}

double summed_distance(const std::vector<internal::PlanarTriangle>& planar, const CanonicalTriangle& shape,
                       bool allow_mirror) {
  const internal::PlanarCanonical c = internal::make_planar(shape);
  double sum = 0.0;
  for (const auto& t : planar) sum += internal::match_planar(c.c, t.q, allow_mirror).squared_distance;
  return sum;
}

// Residuals √D(P_i, C) over the three canonical parameters, for Eigen's LM.
struct CanonicalResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const std::vector<internal::PlanarTriangle>* planar;
  bool allow_mirror;

  int inputs() const { return 3; }
  int values() const { return std::max<int>(3, static_cast<int>(planar->size())); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& residuals) const {
    residuals.setZero(values());
    const internal::PlanarCanonical c = internal::make_planar(CanonicalTriangle{x(0), x(1), x(2)});
    for (size_t i = 0; i < planar->size(); ++i) {
      const auto& t = (*planar)[i];
      residuals(static_cast<Eigen::Index>(i)) =
          std::sqrt(internal::match_planar(c.c, t.q, allow_mirror).squared_distance);
    }
    return 0;
  }
};

CanonicalFit levenberg_marquardt(const std::vector<internal::PlanarTriangle>& planar, const CanonicalTriangle& initial,
                                 const FitCanonicalOptions& options) {
  CanonicalResiduals functor{&planar, options.allow_mirror};
  Eigen::NumericalDiff<CanonicalResiduals> numeric(functor);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CanonicalResiduals>> lm(numeric);
  lm.parameters.maxfev = 400 * options.max_iterations;
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  Eigen::VectorXd x(3);
  x << initial.x1, initial.x2, initial.y2;
  lm.minimize(x);
  CanonicalFit fit;
  fit.shape = {x(0), x(1), std::abs(x(2))};
  fit.total_distance = summed_distance(planar, fit.shape, options.allow_mirror);
  fit.iterations = static_cast<int>(lm.iter);
  if (!(fit.shape.x1 > 0.0 && fit.shape.y2 > 0.0) || !(fit.total_distance <= summed_distance(planar, initial, options.allow_mirror)))
    return {initial, summed_distance(planar, initial, options.allow_mirror), fit.iterations};
  return fit;
}

}  // namespace

CanonicalFit fit_canonical(const std::vector<Eigen::Matrix3d>& triangles, const CanonicalTriangle& initial,
                           const FitCanonicalOptions& options) {
  const std::vector<internal::PlanarTriangle> planar = planar_all(triangles);
  std::vector<const internal::PlanarTriangle*> members;
  members.reserve(planar.size());
  for (const auto& t : planar) members.push_back(&t);
  CanonicalFit fit;
  fit.shape = internal::refine_canonical(members, initial, options.allow_mirror, options.max_iterations,
                                         options.relative_tolerance, fit.total_distance, fit.iterations);
  // Procrustes stalls where the best correspondence of some member is about to switch; an LM
  // polish from its result walks across such kinks. Keep whichever sum is lower.
  const CanonicalFit polished = levenberg_marquardt(planar, fit.shape, options);
  if (polished.total_distance < fit.total_distance) {
    fit.shape = polished.shape;
    fit.total_distance = polished.total_distance;
    fit.iterations += polished.iterations;
  }
  return fit;
}

namespace internal {

CanonicalFit fit_canonical_levenberg_marquardt(const std::vector<Eigen::Matrix3d>& triangles,
                                               const CanonicalTriangle& initial,
                                               const FitCanonicalOptions& options) {
  return levenberg_marquardt(planar_all(triangles), initial, options);
}

}  // namespace internal

}  // namespace tessella
