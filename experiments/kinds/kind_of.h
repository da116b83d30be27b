// The typed base of a kind (kind.h): its section is a struct S declared by a
// KeyTable<S> (experiments/config/key_table.h), which reads it, resolves it and gives
// its keys; the kind adds what one key cannot say (checks across keys, derived values)
// and its run.
//
//   class SprtKind final : public KindOf<SprtSection> {
//     std::string_view name() const override { return "sprt"; }
//     ...
//     const KeyTable<SprtSection>& keys() const override;
//     KindOutput RunSection(const SprtSection& s, const RunContext& ctx) const override;
//   };
//   PITCHLAB_REGISTER_KIND(SprtKind);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/kind.h"

namespace pitchlab {

template <class S>
class KindOf : public Kind {
 public:
  std::vector<const KeyInfo*> Keys() const final {
    std::vector<const KeyInfo*> out;
    for (const auto& e : keys().entries()) out.push_back(&e.info);
    return out;
  }
  std::shared_ptr<const KindSection> Read(const TomlSection& s,
                                          const SectionReading& r) const final {
    auto section = std::make_shared<SectionOf<S>>();
    keys().Read(s, KeyContext{r.config.base_dir}, section->value);
    Check(s, r, section->value);
    return section;
  }
  nlohmann::ordered_json Resolved(const KindSection& s,
                                  const ExperimentConfig&) const override {
    return keys().Json(Of(s));
  }
  std::vector<std::string> Specs(const KindSection& s) const final {
    return SpecsOf(Of(s));
  }
  KindOutput Run(const KindSection& s, const RunContext& ctx) const final {
    return RunSection(Of(s), ctx);
  }

 protected:
  static const S& Of(const KindSection& s) {
    return static_cast<const SectionOf<S>&>(s).value;
  }
  virtual const KeyTable<S>& keys() const = 0;
  // Checks across keys, and values derived from the shared keys (r.config); throws
  // std::invalid_argument starting with a key's s.At(...). Validate before writing:
  // this is the place for every check that can refuse the run (an optimizer's name and
  // options, a budget too small to pay for anything), since it runs when the config is
  // read, before anything is written (and for --dry-run); RunSection should not refuse.
  virtual void Check(const TomlSection& s, const SectionReading& r, S& section) const {
    (void)s, (void)r, (void)section;
  }
  virtual std::vector<std::string> SpecsOf(const S& s) const = 0;
  virtual KindOutput RunSection(const S& s, const RunContext& ctx) const = 0;
};

}  // namespace pitchlab
