#include "experiments/scripted/held_wheels_team.h"

#include <fmt/format.h>

#include <utility>

namespace pitchlab {
namespace {

constexpr const char* kName = "held_wheels";

const ParamTable& NoParams() {
  static const ParamTable table;
  return table;
}

}  // namespace

HeldWheelsTeam::HeldWheelsTeam(HeldWheels held, std::unique_ptr<Team> inner)
    : Strategy(ParamValues(kName)), held_(held), inner_(std::move(inner)) {}

void HeldWheelsTeam::Reset(std::uint64_t seed) {
  if (inner_) inner_->Reset(seed);
}

TeamCommand HeldWheelsTeam::Decide(const TeamView& view) {
  TeamCommand cmd = inner_ ? inner_->Decide(view) : TeamCommand{};
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (held_[r]) cmd.wheels[r] = *held_[r];
  }
  return cmd;
}

LabelSet HeldWheelsTeam::Labels() const { return inner_ ? inner_->Labels() : LabelSet{}; }

std::string HeldWheelsTeam::Name() const {
  if (!inner_) return HeldWheelsName(held_, nullptr);
  const std::string inner = inner_->Name();
  return HeldWheelsName(held_, &inner);
}

std::string HeldWheelsName(const HeldWheels& held, const std::string* inner) {
  std::string robots;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (!held[r]) continue;
    robots += (robots.empty() ? "" : ", ") + std::to_string(r);
  }
  if (inner == nullptr)
    return robots.empty() ? "idle" : "held wheels (robots " + robots + ")";
  if (robots.empty()) return *inner;
  return *inner + " + held wheels (robots " + robots + ")";
}

StrategyDef HeldWheelsDef(const HeldWheels& held, StrategyDefPtr inner) {
  auto info = std::make_shared<StrategyInfo>();
  info->name = kName;
  info->summary = "a scenario's team: held wheel speeds over an inner team";
  info->params = &NoParams();
  info->factory = [held, inner](const ParamValues&) -> std::unique_ptr<Strategy> {
    return std::make_unique<HeldWheelsTeam>(held, inner ? inner->Make() : nullptr);
  };
  StrategyDef def;
  def.specialised = info;
  def.info = info.get();
  def.values = ParamValues(kName);
  // A team made by a definition is named by its canonical spec (Strategy::Name).
  def.canonical = HeldWheelsName(held, inner ? &inner->canonical : nullptr);
  std::string wheels;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (held[r]) {
      wheels += fmt::format("{}robot {}: {}, {}", wheels.empty() ? "" : "; ", r,
                            held[r]->left, held[r]->right);
    }
  }
  def.resolved =
      fmt::format("{}(wheels: {}; inner: {})", kName, wheels.empty() ? "none" : wheels,
                  inner ? inner->resolved : "none");
  return def;
}

}  // namespace pitchlab
