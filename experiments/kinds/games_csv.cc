#include "experiments/kinds/games_csv.h"

#include <fmt/format.h>

#include <map>
#include <utility>
#include <vector>

#include "base/csv.h"
#include "experiments/run/stream/stream_reader.h"

namespace pitchlab {
namespace {

using Row = std::vector<std::pair<std::string, std::string>>;

std::string Cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return CsvField(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return v.dump();  // exact, 64-bit seeds included
  if (v.is_number()) return CsvNumber(v.get<double>());
  return CsvField(v.dump());
}

void Flatten(const std::string& prefix, const nlohmann::ordered_json& v, Row* row) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      Flatten(prefix + "." + it.key(), it.value(), row);
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      Flatten(fmt::format("{}.{}", prefix, i), v[i], row);
    }
  } else {
    row->emplace_back(prefix, Cell(v));
  }
}

Row GameRow(const nlohmann::ordered_json& g) {
  Row row;
  for (const char* k : {"job", "encounter", "pair", "side", "home", "away", "seed"}) {
    row.emplace_back(k, Cell(g.value(k, nlohmann::ordered_json())));
  }
  const nlohmann::ordered_json& score = g.at("score");
  row.emplace_back("home_goals", Cell(score.at(0)));
  row.emplace_back("away_goals", Cell(score.at(1)));
  row.emplace_back("hash", Cell(g.value("hash", nlohmann::ordered_json())));
  const nlohmann::ordered_json f = g.value("forfeit", nlohmann::ordered_json::object());
  for (const char* k : {"team", "tick", "reason"}) {
    row.emplace_back(std::string("forfeit_") + k,
                     Cell(f.value(k, nlohmann::ordered_json())));
  }
  const nlohmann::ordered_json stats = g.value("stats", nlohmann::ordered_json::object());
  for (const char* side : {"home", "away"}) {
    if (stats.contains(side)) Flatten(side, stats.at(side), &row);
  }
  return row;
}

}  // namespace

std::string GamesCsv(const std::string& path) {
  StreamReader reader(path);
  std::vector<Row> rows;
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> index;
  nlohmann::ordered_json game;
  while (reader.has_header() && reader.Next(&game)) {
    rows.push_back(GameRow(game));
    for (const auto& [name, cell] : rows.back()) {
      if (index.emplace(name, columns.size()).second) columns.push_back(name);
    }
  }
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    out += (c == 0 ? "" : ",") + CsvField(columns[c]);
  }
  if (columns.empty())
    out = "job,encounter,pair,side,home,away,seed,home_goals,away_goals,hash";
  out += "\n";
  for (const Row& row : rows) {
    std::vector<std::string> cells(columns.size());
    for (const auto& [name, cell] : row) cells[index.at(name)] = cell;
    for (std::size_t c = 0; c < cells.size(); ++c) out += (c == 0 ? "" : ",") + cells[c];
    out += "\n";
  }
  return out;
}

}  // namespace pitchlab
