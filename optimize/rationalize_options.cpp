#include "optimize/rationalize_options.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace tessella {

// Messages name the options' fields: the CLI checks its flags (and names them) before calling.
// Every comparison is written so that NaN fails it.
void check_rationalize_options(const RationalizeOptions& o, int faces) {
  using L = RationalizeLimits;
  if (o.types < L::min_types || o.types > faces)
    throw InvalidInput("RationalizeOptions::types " + std::to_string(o.types) + " must be between 1 and the face count " + std::to_string(faces));
  if (o.max_types < L::min_types || o.max_types > faces)
    throw InvalidInput("RationalizeOptions::max_types " + std::to_string(o.max_types) + " must be between 1 and the face count " +
                       std::to_string(faces));
  if (o.mode == RationalizeMode::incremental && o.max_types < o.types)
    throw InvalidInput("RationalizeOptions::max_types " + std::to_string(o.max_types) + " is below types " + std::to_string(o.types));
  if (!(o.tolerance.value > 0)) throw InvalidInput("the tolerance must be positive");
  if (!(o.fairness >= L::min_fairness && o.fairness <= L::max_fairness))
    throw InvalidInput("RationalizeOptions::fairness must be between 0 and 1");
  if (!(o.custom_share >= L::min_custom_share && o.custom_share < L::max_custom_share))
    throw InvalidInput("RationalizeOptions::custom_share must be in [0, 1)");
  if (!(o.alpha >= L::min_weight) || !(o.beta >= L::min_weight) || !std::isfinite(o.alpha) || !std::isfinite(o.beta))
    throw InvalidInput("RationalizeOptions::alpha and beta must be finite numbers >= 0");
  if (!(o.merge_budget >= L::min_merge_budget) || !std::isfinite(o.merge_budget))
    throw InvalidInput("RationalizeOptions::merge_budget must be a finite number >= 0");
  if (!(o.surface_tolerance.value >= L::min_surface_tolerance) || !std::isfinite(o.surface_tolerance.value))
    throw InvalidInput("the surface tolerance must be a finite length >= 0");
  if (!(o.crease_angle_deg > L::min_crease_angle_deg)) throw InvalidInput("the crease angle must be positive");
}

}  // namespace tessella
