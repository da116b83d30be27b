#include "experiments/scripted/scenario_measure.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pitchlab {
namespace {

double SignalOf(const ScenarioMeasure& m, const TickRecord& r) {
  const bool ball = m.team < 0;
  const Vec2 v = ball ? r.ball_vel : r.robot_vel[m.team][m.robot];
  switch (m.signal) {
    case MeasureSignal::kSpeed:
      return v.Norm();
    case MeasureSignal::kVx:
      return v.x;
    case MeasureSignal::kVy:
      return v.y;
    case MeasureSignal::kTurnRate:
      return ball ? 0.0 : r.robot_angular_vel[m.team][m.robot];
  }
  return 0.0;
}

// The value of `series` at time `t`, linear between ticks (the last value past its end).
double At(const std::vector<double>& series, double t, double dt) {
  if (series.size() < 2) return series.empty() ? 0.0 : series.front();
  const double k = std::max(0.0, t / dt);
  const std::size_t i = std::min(series.size() - 2, static_cast<std::size_t>(k));
  const double f = std::min(1.0, k - static_cast<double>(i));
  return series[i] + (series[i + 1] - series[i]) * f;
}

// The first time `series` reaches `level`, linear between ticks; its end when never.
double TimeToReach(const std::vector<double>& series, double level, double dt) {
  for (std::size_t k = 1; k < series.size(); ++k) {
    if (series[k] >= level) {
      const double a = series[k - 1], b = series[k];
      const double f = b > a ? (level - a) / (b - a) : 1.0;
      return (static_cast<double>(k - 1) + std::clamp(f, 0.0, 1.0)) * dt;
    }
  }
  return static_cast<double>(series.empty() ? 0 : series.size() - 1) * dt;
}

// The first tick whose value has the opposite sign of the start's (0: none).
std::size_t FirstReversal(const std::vector<double>& series) {
  for (std::size_t k = 1; k < series.size(); ++k) {
    if ((series[k - 1] > 0.0 && series[k] < 0.0) ||
        (series[k - 1] < 0.0 && series[k] > 0.0))
      return k;
  }
  return 0;
}

double Figure(const ScenarioMeasure& m, const std::vector<double>& s, double dt) {
  switch (m.stat) {
    case MeasureStat::kAt:
      return At(s, m.t, dt);
    case MeasureStat::kMax:
      return s.empty() ? 0.0 : *std::max_element(s.begin(), s.end());
    case MeasureStat::kTimeToFraction:
      return TimeToReach(s, m.fraction * At(s, m.t, dt), dt);
    case MeasureStat::kDeceleration:
      return (At(s, m.from, dt) - At(s, m.to, dt)) / (m.to - m.from);
    case MeasureStat::kKeptAtReversal:
    case MeasureStat::kKeptAfterReversal: {
      const std::size_t k = FirstReversal(s);
      if (k == 0 || s[k - 1] == 0.0) return 0.0;
      if (m.stat == MeasureStat::kKeptAtReversal) return std::abs(s[k] / s[k - 1]);
      std::vector<double> magnitude(s.size());
      for (std::size_t i = 0; i < s.size(); ++i) magnitude[i] = std::abs(s[i]);
      return At(magnitude, static_cast<double>(k) * dt + m.after, dt) /
             std::abs(s[k - 1]);
    }
  }
  return 0.0;
}

std::string UnitOf(const ScenarioMeasure& m) {
  if (m.per != 0.0) return "";
  const bool turn = m.signal == MeasureSignal::kTurnRate;
  switch (m.stat) {
    case MeasureStat::kAt:
    case MeasureStat::kMax:
      return turn ? "rad/s" : "m/s";
    case MeasureStat::kTimeToFraction:
      return "s";
    case MeasureStat::kDeceleration:
      return turn ? "rad/s^2" : "m/s^2";
    case MeasureStat::kKeptAtReversal:
    case MeasureStat::kKeptAfterReversal:
      return "";
  }
  return "";
}

}  // namespace

const std::vector<std::string>& MeasureSignalNames() {
  static const std::vector<std::string> names = {"speed", "vx", "vy", "turn_rate"};
  return names;
}

const std::vector<std::string>& MeasureStatNames() {
  static const std::vector<std::string> names = {"at",
                                                 "max",
                                                 "time_to_fraction",
                                                 "deceleration",
                                                 "kept_at_reversal",
                                                 "kept_after_reversal"};
  return names;
}

std::vector<double> MeasureSeries(const ScenarioMeasure& m, const TickRecord& start,
                                  const Replay& replay) {
  std::vector<double> out;
  out.reserve(replay.ticks.size() + 1);
  out.push_back(SignalOf(m, start));
  for (const TickRecord& r : replay.ticks) out.push_back(SignalOf(m, r));
  return out;
}

std::vector<MeasuredFigure> MeasureScenario(const std::vector<ScenarioMeasure>& measures,
                                            const TickRecord& start, const Replay& replay,
                                            double dt) {
  std::vector<MeasuredFigure> out;
  for (const ScenarioMeasure& m : measures) {
    double value = Figure(m, MeasureSeries(m, start, replay), dt);
    if (m.per != 0.0) value /= m.per;
    out.push_back({m.name, value, UnitOf(m)});
  }
  return out;
}

}  // namespace pitchlab
