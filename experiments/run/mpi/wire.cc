#include "experiments/run/mpi/wire.h"

#include <fmt/format.h>

#include <bit>
#include <stdexcept>

#include "engine/match_config_json.h"
#include "engine/team_stat_fields.h"

namespace pitchlab {

void WireWriter::U64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void WireWriter::F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }

void WireWriter::Str(std::string_view s) {
  U64(s.size());
  bytes_.append(s);
}

namespace {
[[noreturn]] void Short() {
  throw std::runtime_error(
      "cluster: a message between ranks ended early (do all ranks run the same pitchlab "
      "build?)");
}
}  // namespace

std::uint64_t WireReader::U64() {
  if (bytes_.size() - pos_ < 8) Short();
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i]))
         << (8 * i);
  }
  pos_ += 8;
  return v;
}

int WireReader::Int() {
  const std::int64_t v = I64();
  if (v < INT32_MIN || v > INT32_MAX) Short();
  return static_cast<int>(v);
}

double WireReader::F64() { return std::bit_cast<double>(U64()); }

std::string WireReader::Str() {
  const std::uint64_t n = U64();
  if (bytes_.size() - pos_ < n) Short();
  std::string s(bytes_.substr(pos_, n));
  pos_ += n;
  return s;
}

namespace {

void WriteShares(WireWriter& w, const std::map<std::string, double>& m) {
  w.U64(m.size());
  for (const auto& [k, v] : m) {
    w.Str(k);
    w.F64(v);
  }
}

std::map<std::string, double> ReadShares(WireReader& r) {
  std::map<std::string, double> m;
  const std::uint64_t n = r.U64();
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string k = r.Str();
    m.emplace(std::move(k), r.F64());
  }
  return m;
}

// A team's statistics, in table order (engine/team_stat_fields.h); a derived total is
// not sent, the receiver derives it.
void WriteTeamStats(WireWriter& w, const TeamStats& t) {
  for (const TeamStatField& f : TeamStatFields()) {
    switch (f.type) {
      case TeamStatType::kCount:
        w.I64(t.*f.count);
        break;
      case TeamStatType::kShare:
        w.F64(t.*f.share);
        break;
      case TeamStatType::kFoulCounts:
        for (int n : t.*f.fouls) w.I64(n);
        break;
      case TeamStatType::kFoulTotal:
        break;
      case TeamStatType::kLabelShares:
        WriteShares(w, t.*f.shares);
        break;
    }
  }
}

TeamStats ReadTeamStats(WireReader& r) {
  TeamStats t;
  for (const TeamStatField& f : TeamStatFields()) {
    switch (f.type) {
      case TeamStatType::kCount:
        t.*f.count = r.Int();
        break;
      case TeamStatType::kShare:
        t.*f.share = r.F64();
        break;
      case TeamStatType::kFoulCounts:
        for (int& n : t.*f.fouls) n = r.Int();
        break;
      case TeamStatType::kFoulTotal:
        break;
      case TeamStatType::kLabelShares:
        t.*f.shares = ReadShares(r);
        break;
    }
  }
  return t;
}

}  // namespace

void WriteResult(WireWriter& w, const MatchResult& r) {
  for (int s : r.score) w.I64(s);
  for (const TeamStats& t : r.stats.team) WriteTeamStats(w, t);
  w.I64(r.stats.ticks);
  w.U64(r.hash);
  w.I64(r.ticks);
  w.U64(r.forfeit.has_value() ? 1 : 0);
  if (r.forfeit) {
    w.I64(r.forfeit->team);
    w.I64(r.forfeit->tick);
    w.Str(r.forfeit->reason);
  }
}

MatchResult ReadResult(WireReader& r) {
  MatchResult m;
  for (int& s : m.score) s = r.Int();
  for (TeamStats& t : m.stats.team) t = ReadTeamStats(r);
  m.stats.ticks = r.I64();
  m.hash = r.U64();
  m.ticks = r.I64();
  if (r.U64() != 0) {
    Forfeit f;
    f.team = r.Int();
    f.tick = r.I64();
    f.reason = r.Str();
    m.forfeit = std::move(f);
  }
  return m;
}

bool JobTravels(const Job& job) {
  auto registered = [](const EntrantPtr& e) {
    return FindStrategy(e->def->info->name) != nullptr;
  };
  return job.start == nullptr && job.tick_limit == 0 && !job.return_replay &&
         registered(job.home) && registered(job.away);
}

void WriteJob(WireWriter& w, const Job& job, const std::string& match_json) {
  if (!JobTravels(job)) {
    throw std::logic_error(
        fmt::format("cluster: job {} ({} vs {}) cannot be played by another rank",
                    job.index, job.home_spec(), job.away_spec()));
  }
  w.I64(job.index);
  w.I64(job.encounter);
  w.I64(job.pair);
  w.I64(job.side);
  w.U64(job.seed);
  for (const EntrantPtr& e : {job.home, job.away}) {
    w.Str(e->spec);
    w.Str(e->def->canonical);
    w.Str(e->def->resolved);
    // Absolute (or "" = the current directory): a rank started elsewhere reads the
    // same files. Only resolution uses it; it is in no record.
    w.Str(e->def->base_dir);
  }
  w.Str(match_json);
  w.U64(job.audit ? 1 : 0);
}

Job JobDecoder::Read(WireReader& r) {
  Job job;
  job.index = r.I64();
  job.encounter = r.Int();
  job.pair = r.I64();
  job.side = r.Int();
  job.seed = r.U64();
  for (EntrantPtr* e : {&job.home, &job.away}) {
    std::string spec = r.Str();
    std::string canonical = r.Str();
    std::string resolved = r.Str();
    std::string base_dir = r.Str();
    *e = Entrant(spec, canonical, resolved, base_dir);
  }
  job.match = Match(r.Str());
  job.audit = r.U64() != 0;
  return job;
}

EntrantPtr JobDecoder::Entrant(const std::string& spec, const std::string& canonical,
                               const std::string& resolved, const std::string& base_dir) {
  const std::string key = spec + '\n' + canonical + '\n' + resolved + '\n' + base_dir;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entrants_.find(key);
  if (it != entrants_.end()) return it->second;
  StrategyDef def;
  try {
    def = ResolveStrategy(canonical, base_dir);
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("rank {} cannot resolve '{}': {}", rank_, canonical, e.what()));
  }
  if (def.resolved != resolved) {
    throw std::runtime_error(fmt::format(
        "rank {} resolves '{}' to '{}', rank 0 to '{}'; every rank must run the same "
        "pitchlab build and see the same parameter files and libraries (a shared folder)",
        rank_, canonical, def.resolved, resolved));
  }
  EntrantPtr entrant = std::make_shared<const pitchlab::Entrant>(
      pitchlab::Entrant{spec, std::make_shared<const StrategyDef>(std::move(def))});
  entrants_.emplace(key, entrant);
  return entrant;
}

std::shared_ptr<const MatchConfig> JobDecoder::Match(const std::string& json) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = matches_.find(json);
  if (it != matches_.end()) return it->second;
  auto config = std::make_shared<const MatchConfig>(MatchConfigFromJson(json));
  if (MatchConfigJson(*config) != json) {
    throw std::runtime_error(
        fmt::format("rank {} reads the match config differently from rank 0 (another "
                    "pitchlab build?): "
                    "{} vs {}",
                    rank_, MatchConfigJson(*config), json));
  }
  matches_.emplace(json, config);
  return config;
}

namespace {

void WriteAudit(WireWriter& w, const TeamAudit& a) {
  w.I64(a.ticks);
  w.I64(a.moving_robot_ticks);
  for (const double d : a.distance) w.F64(d);
  w.I64(a.violations);
  w.Str(a.first_violation);
}

TeamAudit ReadAudit(WireReader& r) {
  TeamAudit a;
  a.ticks = r.I64();
  a.moving_robot_ticks = r.I64();
  for (double& d : a.distance) d = r.F64();
  a.violations = r.I64();
  a.first_violation = r.Str();
  return a;
}

}  // namespace

void WritePlayed(WireWriter& w, const PlayedGame& game) {
  WriteResult(w, game.result);
  w.U64(game.audit.has_value() ? 1 : 0);
  if (game.audit) {
    for (const TeamAudit& a : *game.audit) WriteAudit(w, a);
  }
}

PlayedGame ReadPlayed(WireReader& r) {
  PlayedGame game;
  game.result = ReadResult(r);
  if (r.U64() != 0) {
    std::array<TeamAudit, kTeams> audit;
    for (TeamAudit& a : audit) a = ReadAudit(r);
    game.audit = std::move(audit);
  }
  return game;
}

}  // namespace pitchlab
