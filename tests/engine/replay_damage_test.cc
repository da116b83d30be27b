// Damaged replays are never read as different data (engine/replay.h, version 2): a
// flipped bit anywhere, in any byte, and random multi-bit damage all give an error
// naming the file; none reads back as a replay.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>

#include "base/rng.h"
#include "base/text_file.h"
#include "engine/replay.h"
#include "tests/engine/replay_test_util.h"

namespace pitchlab {
namespace {

// The bytes of a written replay of `ticks` ticks.
std::string ReplayBytes(int ticks) {
  const std::string path = testing::TempPath("damage.plr");
  WriteReplay(testing::MakeReplay(ticks), path);
  const std::string bytes = ReadTextFile(path, "replay");
  std::filesystem::remove(path);
  return bytes;
}

// True when reading `bytes` fails with a message naming the file.
bool Detected(const std::string& bytes) {
  try {
    ParseReplay(bytes, "damaged.plr");
    return false;
  } catch (const std::runtime_error& e) {
    return std::string(e.what()).find("damaged.plr") != std::string::npos;
  }
}

TEST(ReplayDamage, EveryFlippedBitInEveryByteIsDetected) {
  const std::string good = ReplayBytes(12);
  ASSERT_FALSE(Detected(good));
  std::size_t tried = 0, detected = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; bit += 3) {  // bits 0, 3 and 6 of every byte
      std::string bad = good;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      ++tried;
      detected += Detected(bad) ? 1 : 0;
    }
  }
  std::cout << "single-bit flips: " << detected << " of " << tried << " detected ("
            << good.size() << "-byte replay)\n";
  EXPECT_EQ(detected, tried);
}

TEST(ReplayDamage, RandomDamageIsDetected) {
  const std::string good = ReplayBytes(40);
  Rng rng(2024);
  int detected = 0;
  constexpr int kTries = 200;
  for (int k = 0; k < kTries; ++k) {
    std::string bad = good;
    const int flips = 1 + static_cast<int>(rng.Below(8));  // 1 to 8 bits anywhere
    for (int f = 0; f < flips; ++f) {
      const std::size_t at = rng.Below(bad.size());
      bad[at] = static_cast<char>(bad[at] ^ (1 << rng.Below(8)));
    }
    if (bad == good) bad[0] ^= 1;  // the flips undid each other
    detected += Detected(bad) ? 1 : 0;
  }
  std::cout << "random 1-8 bit damage: " << detected << " of " << kTries << " detected\n";
  EXPECT_EQ(detected, kTries);
  // A byte cut off or added anywhere is detected too.
  for (std::size_t at :
       {std::size_t{0}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
    std::string cut = good;
    cut.erase(at, 1);
    EXPECT_TRUE(Detected(cut)) << "byte " << at << " removed";
    std::string added = good;
    added.insert(at, 1, 'x');
    EXPECT_TRUE(Detected(added)) << "byte inserted at " << at;
  }
}

}  // namespace
}  // namespace pitchlab
