#include "experiments/tune/tune_recommend.h"

namespace pitchlab {

std::vector<double> TuneRecommendation(const EvaluationArchive* fixed,
                                       const Optimizer& opt) {
  if (fixed != nullptr) {
    if (const auto id = fixed->BestByMean(opt.options().recommend_min_evaluations))
      return fixed->Get(*id).x;
    if (const auto id = fixed->BestByMean(1)) return fixed->Get(*id).x;
  }
  return opt.Recommendation();
}

}  // namespace pitchlab
