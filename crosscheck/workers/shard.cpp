// SPDX-License-Identifier: MIT
// The split of a run's cases into shards, and shard.json (shard.h).
#include "crosscheck/workers/shard.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {

namespace {
// A whole number written with digits only, capped so that it cannot overflow (a cap above every limit).
std::optional<long long> wholeNumber(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return s.size() > 9 ? 1000000000LL : std::stoll(s);
}
}  // namespace

ShardSpec parseShard(const std::string& text, const std::string& flag) {
  const std::string head = "(command line):1:1: " + flag + ": ";
  const std::size_t slash = text.find('/');
  const std::optional<long long> k = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
  const std::optional<long long> n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!k || !n)
    throw InputError({head + "must be K/N, shard K of N, two whole numbers with 1 <= K <= N <= " +
                      std::to_string(kMaxShards) + " (e.g. 2/4), found '" + text + "'"});
  if (*n < 1 || *n > kMaxShards)
    throw InputError({head + "N, the number of shards, must be 1 to " + std::to_string(kMaxShards) +
                      " (Slurm's default array limit; more shards than scenes are only empty ones), found '" + text +
                      "'"});
  if (*k < 1 || *k > *n)
    throw InputError(
        {head + "K must be 1 to N (shards are numbered from 1, as a job array --array=1-N), found '" + text + "'"});
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::vector<std::size_t> casesOfShard(const std::vector<ShardCase>& cases, ShardSpec shard) {
  std::vector<std::size_t> order(cases.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (cases[a].cost != cases[b].cost) return cases[a].cost > cases[b].cost;
    return cases[a].name < cases[b].name;
  });
  std::set<std::string> names;
  for (const ShardCase& c : cases)
    if (!names.insert(c.name).second) throw std::invalid_argument("casesOfShard: two cases are named " + c.name);
  std::vector<std::uint64_t> load(static_cast<std::size_t>(std::max(1, shard.count)), 0);
  std::vector<std::size_t> mine;
  for (std::size_t i : order) {
    const std::size_t least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[least] += std::max<std::uint64_t>(1, cases[i].cost);
    if (static_cast<int>(least) + 1 == shard.index) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

std::uint64_t sceneCost(const Scene& scene) {
  const std::uint64_t bodies = std::max<std::size_t>(1, scene.bodies.size());
  return bodies * static_cast<std::uint64_t>(std::max(1, scene.stepCount));
}

std::string textFingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a's offset basis and prime
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string shardRecordJson(const ShardRecord& r) {
  nlohmann::ordered_json j = {{"crosscheck_shard", kShardRecordVersion},
                              {"shard", r.spec.index},
                              {"of", r.spec.count},
                              {"engines", r.engines},
                              {"skip_code", r.skipCode},
                              {"built", r.built},
                              {"selection", nlohmann::ordered_json::array()},
                              {"scenes", r.scenes},
                              {"result_fingerprints", r.resultFingerprints},
                              {"internal_errors", r.internalErrors}};
  for (const ShardScene& s : r.selection)
    j["selection"].push_back({{"name", s.name}, {"fingerprint", s.fingerprint}, {"cost", s.cost}});
  return j.dump(1) + "\n";
}

namespace {
// The names of a record as crosscheck writes them: the selection's distinct, the shard's among them, once each,
// with one result fingerprint each.
void checkRecordNames(const ShardRecord& r) {
  std::set<std::string> selected, mine;
  for (const ShardScene& s : r.selection)
    if (!selected.insert(s.name).second) throw std::runtime_error("it names the scene '" + s.name + "' twice");
  for (const std::string& s : r.scenes)
    if (!selected.count(s) || !mine.insert(s).second)
      throw std::runtime_error("its scene '" + s + "' is not once in the selection");
  if (r.resultFingerprints.size() != r.scenes.size())
    throw std::runtime_error("it has not one result fingerprint per scene");
}
}  // namespace

ShardRecord parseShardRecord(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("crosscheck_shard").get<int>() != kShardRecordVersion)
      throw std::runtime_error("it is of another version of crosscheck (" + j.at("crosscheck_shard").dump() +
                               ", this one reads " + std::to_string(kShardRecordVersion) + ")");
    ShardRecord r;
    r.spec = {j.at("shard").get<int>(), j.at("of").get<int>()};
    r.engines = j.at("engines").get<std::vector<std::string>>();
    r.skipCode = j.at("skip_code").get<int>();
    r.built = j.at("built").get<std::vector<std::string>>();
    for (const nlohmann::json& s : j.at("selection"))
      r.selection.push_back(
          {s.at("name").get<std::string>(), s.at("fingerprint").get<std::string>(), s.at("cost").get<std::uint64_t>()});
    r.scenes = j.at("scenes").get<std::vector<std::string>>();
    r.resultFingerprints = j.at("result_fingerprints").get<std::vector<std::string>>();
    r.internalErrors = j.at("internal_errors").get<std::size_t>();
    if (r.spec.count < 1 || r.spec.count > kMaxShards || r.spec.index < 1 || r.spec.index > r.spec.count)
      throw std::runtime_error("its shard " + std::to_string(r.spec.index) + " of " + std::to_string(r.spec.count) +
                               " does not exist");
    checkRecordNames(r);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("it is not a shard record crosscheck wrote (") + e.what() + ")");
  }
}

}  // namespace pba::crosscheck
