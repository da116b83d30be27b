#include "optimizer/nlopt_optimizer.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <stdexcept>
#include <thread>
#include <utility>

#include "base/rng.h"
#include "base/seed_streams.h"
#include "optimizer/option_reader.h"

namespace pitchlab {
namespace {

struct NamedAlgorithm {
  const char* name;
  nlopt::algorithm algorithm;
  bool local;
};

constexpr NamedAlgorithm kAlgorithms[] = {
    {"nlopt_gn_crs2_lm", nlopt::GN_CRS2_LM, false},
    {"nlopt_gn_direct_l", nlopt::GN_DIRECT_L, false},
    {"nlopt_gn_esch", nlopt::GN_ESCH, false},
    {"nlopt_gn_isres", nlopt::GN_ISRES, false},
    {"nlopt_gn_mlsl", nlopt::GN_MLSL, false},
    {"nlopt_ln_bobyqa", nlopt::LN_BOBYQA, true},
    {"nlopt_ln_cobyla", nlopt::LN_COBYLA, true},
    {"nlopt_ln_neldermead", nlopt::LN_NELDERMEAD, true},
    {"nlopt_ln_sbplx", nlopt::LN_SBPLX, true},
};

const NamedAlgorithm* Lookup(const std::string& name) {
  for (const auto& a : kAlgorithms) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

std::mutex& SeedMutex() {
  static std::mutex mutex;
  return mutex;
}

const char* ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::STOPVAL_REACHED:
      return "stopval";
    case nlopt::FTOL_REACHED:
      return "ftol";
    case nlopt::XTOL_REACHED:
      return "xtol";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval";
    case nlopt::MAXTIME_REACHED:
      return "maxtime";
    default:
      return "success";
  }
}

}  // namespace

std::vector<std::string> NloptOptimizerNames() {
  std::vector<std::string> names;
  for (const auto& a : kAlgorithms) names.emplace_back(a.name);
  return names;
}

// The rendezvous between the NLopt thread and the caller's thread.
struct NloptOptimizer::Bridge {
  enum class State { kIdle, kRequest, kReply, kFinished };

  explicit Bridge(nlopt::opt o) : opt(std::move(o)) {}

  nlopt::opt opt;
  std::vector<double> start;
  std::uint64_t seed = 0;
  std::thread thread;

  mutable std::mutex mutex;
  std::condition_variable cv;
  State state = State::kIdle;
  std::vector<double> x;  // the point NLopt wants evaluated
  double value = 0.0;     // its value, once told
  bool stop = false;      // the optimizer is being destroyed
  std::exception_ptr error;
  std::string end_reason;

  static double Objective(const std::vector<double>& x, std::vector<double>& /*grad*/,
                          void* data) {
    auto* self = static_cast<Bridge*>(data);
    std::unique_lock<std::mutex> lock(self->mutex);
    if (self->stop) throw nlopt::forced_stop();
    self->x = x;
    self->state = State::kRequest;
    self->cv.notify_all();
    self->cv.wait(lock, [self] { return self->state == State::kReply || self->stop; });
    if (self->stop) throw nlopt::forced_stop();
    self->state = State::kIdle;
    return self->value;
  }

  void Run() {
    {
      // See the header: the generator is thread-local in this build; the lock only
      // keeps the seeding call itself from racing with another optimizer's.
      std::lock_guard<std::mutex> seed_lock(SeedMutex());
      nlopt::srand(static_cast<unsigned long>(seed));
    }
    std::string reason;
    std::exception_ptr failure;
    try {
      std::vector<double> x0 = start;
      double f = 0.0;
      reason = ResultName(opt.optimize(x0, f));
    } catch (const nlopt::forced_stop&) {
      reason = "forced_stop";
    } catch (const nlopt::roundoff_limited&) {
      reason = "roundoff_limited";
    } catch (...) {
      failure = std::current_exception();
      reason = "failure";
    }
    std::lock_guard<std::mutex> lock(mutex);
    end_reason = reason;
    error = failure;
    state = State::kFinished;
    cv.notify_all();
  }

  // Blocks until NLopt asks for a point or has finished.
  State WaitForRequest() {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock,
            [this] { return state == State::kRequest || state == State::kFinished; });
    return state;
  }
};

NloptOptimizer::NloptOptimizer(const std::string& name, const OptimizerOptions& options)
    : Optimizer(options), name_(name) {
  const NamedAlgorithm* algo = Lookup(name);
  if (!algo) {
    std::string list;
    for (const auto& n : NloptOptimizerNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown NLopt algorithm '" + name +
                                "' (allowed: " + list + ")");
  }
  const auto d = static_cast<unsigned>(options.dimension);
  OptionReader reader(name, options.algorithm_options);
  nlopt::opt opt(algo->algorithm, d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_maxeval(static_cast<int>(std::min<std::int64_t>(options.budget, 2000000000)));
  opt.set_xtol_rel(reader.Double("xtol_rel", 0.0, 0.0, 1.0));
  opt.set_xtol_abs(reader.Double("xtol_abs", 0.0, 0.0, 1.0));
  opt.set_ftol_rel(reader.Double("ftol_rel", 0.0, 0.0, 1.0));
  opt.set_ftol_abs(reader.Double("ftol_abs", 0.0, 0.0, 1e300));
  if (algo->local || algo->algorithm == nlopt::GN_MLSL) {
    opt.set_initial_step(std::vector<double>(d, options.step));
  }
  if (options.population > 0)
    opt.set_population(static_cast<unsigned>(options.population));
  if (algo->algorithm == nlopt::GN_MLSL) {
    std::vector<std::string> locals;
    for (const auto& a : kAlgorithms) {
      if (a.local) locals.emplace_back(a.name);
    }
    const NamedAlgorithm* local =
        Lookup(reader.Choice("local", "nlopt_ln_bobyqa", locals));
    nlopt::opt local_opt(local->algorithm, d);
    local_opt.set_xtol_rel(reader.Double("local_xtol_rel", 1e-4, 0.0, 1.0));
    local_opt.set_ftol_abs(reader.Double("local_ftol_abs", 0.0, 0.0, 1e300));
    local_opt.set_maxeval(
        static_cast<int>(reader.Int("local_maxeval", 0, 0, 2000000000)));
    local_opt.set_initial_step(std::vector<double>(d, options.step));
    opt.set_local_optimizer(local_opt);
  }
  reader.CheckAllUsed();

  bridge_ = std::make_unique<Bridge>(std::move(opt));
  bridge_->start = InitialPoint();
  bridge_->seed = SeedFor(options.seed, kNloptStream);
  bridge_->opt.set_min_objective(&Bridge::Objective, bridge_.get());
}

NloptOptimizer::~NloptOptimizer() {
  if (!bridge_) return;
  {
    std::lock_guard<std::mutex> lock(bridge_->mutex);
    bridge_->stop = true;
  }
  bridge_->cv.notify_all();
  if (bridge_->thread.joinable()) bridge_->thread.join();
}

std::vector<std::vector<double>> NloptOptimizer::NextBatch() {
  if (!bridge_->thread.joinable()) {
    bridge_->thread = std::thread([b = bridge_.get()] { b->Run(); });
  }
  if (bridge_->WaitForRequest() == Bridge::State::kFinished) {
    if (bridge_->error) {
      try {
        std::rethrow_exception(bridge_->error);
      } catch (const std::exception& e) {
        throw std::runtime_error("optimizer " + name_ + ": NLopt failed: " + e.what());
      }
    }
    return {};
  }
  std::lock_guard<std::mutex> lock(bridge_->mutex);
  return {bridge_->x};
}

void NloptOptimizer::Update(const std::vector<std::vector<double>>& /*points*/,
                            const std::vector<double>& values) {
  {
    std::lock_guard<std::mutex> lock(bridge_->mutex);
    bridge_->value = values.front();
    bridge_->state = Bridge::State::kReply;
  }
  bridge_->cv.notify_all();
  // Wait for NLopt's next move so Done() is exact when Tell returns.
  bridge_->WaitForRequest();
}

bool NloptOptimizer::Finished() const {
  std::lock_guard<std::mutex> lock(bridge_->mutex);
  return bridge_->state == Bridge::State::kFinished;
}

std::string NloptOptimizer::end_reason() const {
  std::lock_guard<std::mutex> lock(bridge_->mutex);
  return bridge_->end_reason;
}

namespace {
// Every NLopt algorithm of the table, each under its own name.
[[maybe_unused]] const bool kRegisteredNlopt = [] {
  for (const std::string& name : NloptOptimizerNames()) {
    RegisterOptimizer(name,
                      [](const std::string& n,
                         const OptimizerOptions& o) -> std::unique_ptr<Optimizer> {
                        return std::make_unique<NloptOptimizer>(n, o);
                      });
  }
  return true;
}();
}  // namespace

}  // namespace pitchlab
