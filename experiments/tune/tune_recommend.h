// The tuning run's recommendation (tune.h): the point reported as best, re-evaluated
// as leader, drawn on the convergence curve and admitted as the next champion.
//
// Without a hall of fame it is the optimizer's own Recommendation(). With one, the
// optimizer's values include the games against the champions, which change between
// generations, so the recommendation is chosen on the fixed opponents alone: the
// lowest pooled mean of `fixed` (every evaluation's value on the fixed opponents, by
// point) among points evaluated at least recommend_min_evaluations times, else among
// those evaluated once (the optimizer's fallback, on the same yardstick); only before
// any evaluation the optimizer's answer (its start point).
#pragma once

#include <vector>

#include "optimizer/evaluation_archive.h"
#include "optimizer/optimizer.h"

namespace pitchlab {

// `fixed` = nullptr: no hall of fame (the optimizer's Recommendation()).
std::vector<double> TuneRecommendation(const EvaluationArchive* fixed,
                                       const Optimizer& opt);

}  // namespace pitchlab
