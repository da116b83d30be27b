// The outputs of a sweep made from its per-point rows: points.csv / points.jsonl, a
// plot per headline statistic (curves with interval bands for a 1-D grid and for each
// slice, heatmaps for a 2-D grid, scatter against each parameter for a Latin
// hypercube), the answer (pooled results and best points) and summary.md's tables.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/kinds/sweep/sweep_best.h"
#include "experiments/kinds/sweep/sweep_points.h"
#include "experiments/kinds/sweep/sweep_section.h"
#include "experiments/run/run_context.h"

namespace pitchlab {

struct SweepTable {
  const SweepSection& sweep;
  const RunContext& run;
  const std::vector<SweepPoint>& points;
  // rows[point][opponent]: {"point", "values", "opponent", "spec", the encounter's
  // statistics (EncounterStats::Json without "a"/"b")}.
  std::vector<std::vector<nlohmann::ordered_json>> rows;
  // A slices design: the base strategy's value of each swept parameter (else empty).
  std::vector<double> base_values;
};

// What the sweep answers (sweep_best.h): every point's goal difference and score
// against the opponents pooled by sweep.weights, and the best points of each group of
// points along one parameter (a 1-D grid: one group; slices: one per parameter; none
// for a 2-D grid or a Latin hypercube), ranked by pooled goal difference.
struct SweepAnswer {
  std::vector<PooledValue> goal_diff, score;  // per point
  std::vector<BestOfGroup> best;              // per group
};
SweepAnswer AnswerSweep(const SweepTable& t);
// summary.json's "pooled" (per point: values, goal_diff, score) and "best" (per group).
nlohmann::ordered_json AnswerJson(const SweepTable& t, const SweepAnswer& a);

std::string PointsJsonl(const SweepTable& t);
std::string PointsCsv(const SweepTable& t);
// The plots: file name -> SVG text. With more than one opponent the goal difference and
// score plots add the pooled curve; marks are drawn as dashed lines.
std::vector<std::pair<std::string, std::string>> SweepPlots(const SweepTable& t,
                                                            const SweepAnswer& a);
// summary.md's body; `plots` are the plot files to show.
std::string SweepMarkdown(const SweepTable& t, const SweepAnswer& a,
                          const std::vector<std::string>& plots);

}  // namespace pitchlab
