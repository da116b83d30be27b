#include "experiments/tournament/standings.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace pitchlab {

std::string ShortName(const std::string& name, std::size_t max_chars) {
  if (name.size() <= max_chars) return name;
  if (max_chars == 0) return "";
  return name.substr(0, max_chars - 1) + "~";
}

std::string MiddleShortName(const std::string& name, std::size_t max_chars) {
  max_chars = std::max<std::size_t>(max_chars, 5);
  if (name.size() <= max_chars) return name;
  auto continuation = [&](std::size_t i) {
    return i < name.size() && (static_cast<unsigned char>(name[i]) & 0xC0) == 0x80;
  };
  std::size_t head = (max_chars - 1) / 3;
  std::size_t tail_from = name.size() - (max_chars - 1 - head);
  while (head > 0 && continuation(head)) --head;  // whole characters only
  while (tail_from < name.size() && continuation(tail_from)) ++tail_from;
  return name.substr(0, head) + "~" + name.substr(tail_from);
}

std::vector<std::string> DistinctLabels(const std::vector<std::string>& names,
                                        std::size_t max_chars) {
  std::vector<std::string> labels;
  for (const std::string& n : names) labels.push_back(MiddleShortName(n, max_chars));
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < names.size(); ++i) {
      for (std::size_t j = 0; j < names.size(); ++j) {
        if (i == j || labels[i] != labels[j] || names[i] == names[j]) continue;
        for (const std::size_t k : {i, j}) {
          if (labels[k] != names[k]) {
            labels[k] = names[k];
            changed = true;
          }
        }
      }
    }
  }
  return labels;
}

std::string EncounterStatus(const EncounterTally& t) {
  const stats::Trinomial& g = t.games();
  if (g.Games() == 0) return "";
  return fmt::format("W-D-L {}-{}-{} {:.1f}%", g.wins, g.draws, g.losses,
                     100.0 * t.points() / static_cast<double>(g.Games()));
}

std::string StandingsText(const std::vector<std::string>& entrants,
                          const std::vector<EncounterDef>& encounters,
                          const std::vector<EncounterTally>& tallies,
                          std::size_t max_chars) {
  if (encounters.size() == 1) {
    const std::string status = EncounterStatus(tallies.at(0));
    if (status.empty()) return "";
    // Split what is left between the two names.
    const std::size_t room =
        max_chars > status.size() + 2 ? max_chars - status.size() - 2 : 0;
    const std::string& a = entrants.at(encounters[0].a);
    const std::string& b = entrants.at(encounters[0].b);
    std::size_t na = std::min(a.size(), room / 2),
                nb = std::min(b.size(), room - room / 2);
    na = std::min(a.size(), room - nb);  // give b's unused room to a
    if (na + nb == 0) return ShortName(status, max_chars);
    return ShortName(ShortName(a, na) + "-" + ShortName(b, nb) + " " + status, max_chars);
  }

  const std::size_t n = entrants.size();
  std::vector<double> points(n, 0.0);
  std::vector<std::int64_t> games(n, 0);
  for (std::size_t e = 0; e < encounters.size(); ++e) {
    const stats::Trinomial& g = tallies.at(e).games();
    points[encounters[e].a] += g.wins + 0.5 * g.draws;
    points[encounters[e].b] += g.losses + 0.5 * g.draws;
    games[encounters[e].a] += g.Games();
    games[encounters[e].b] += g.Games();
  }
  if (std::accumulate(games.begin(), games.end(), std::int64_t{0}) == 0) return "";
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    if (points[x] != points[y]) return points[x] > points[y];
    return games[x] < games[y];
  });
  std::string out = "top:";
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const std::string score = fmt::format(" {:g}/{}", points[i], games[i]);
    const std::string sep = k == 0 ? " " : ", ";
    const std::size_t left = n - k - 1;
    // Room for "+K more" after this one, unless it is the last.
    const std::string more = left > 0 ? fmt::format(", +{} more", left) : "";
    const std::size_t fixed = out.size() + sep.size() + score.size() + more.size();
    const std::size_t name_room = max_chars > fixed ? max_chars - fixed : 0;
    const std::size_t min_name = std::min<std::size_t>(entrants[i].size(), 6);
    if (name_room < min_name) {
      // This one does not fit (the first one always shows, shortened as needed).
      if (k > 0) return out + fmt::format(", +{} more", n - k);
      return ShortName(out + " " + ShortName(entrants[i], 6) + score, max_chars);
    }
    // Shorten a long name only as far as the rest of the list needs.
    out += sep + ShortName(entrants[i], std::min<std::size_t>(name_room, 24)) + score;
  }
  return out;
}

}  // namespace pitchlab
