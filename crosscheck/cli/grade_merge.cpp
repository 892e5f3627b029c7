// SPDX-License-Identifier: MIT
// Grade shards and their merge (grade_merge.h).
#include "crosscheck/cli/grade_merge.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "crosscheck/cli/grade.h"
#include "crosscheck/cli/solver_columns.h"
#include "crosscheck/scene/input_file.h"
#include "crosscheck/scene/loader.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {
namespace {
constexpr int kRecordVersion = 1;
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;  // a gradebook of 10^5 submissions takes about 20 MB

// The submissions of shard `spec` of `names`: every submission costs 1 (a submission is graded on the same scenes).
std::set<std::string> gradedBy(ShardSpec spec, const std::vector<std::string>& names) {
  std::vector<ShardCase> cases;
  for (const std::string& n : names) cases.push_back({n, 1});
  std::set<std::string> graded;
  for (std::size_t i : casesOfShard(cases, spec)) graded.insert(names[i]);
  return graded;
}

nlohmann::json readJson(const fs::path& path) {
  const InputFile f = readInputFile(path.string(), kMaxFileBytes);
  if (!f.problem.empty()) throw std::runtime_error(f.problem);
  try {
    return nlohmann::json::parse(f.text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.filename().string() + " is not JSON: " + e.what());
  }
}

GradeShardRecord parseRecord(const nlohmann::json& j) {
  if (!j.is_object() || j.value("version", 0) != kRecordVersion)
    throw std::runtime_error(std::string(kGradeShardRecord) + " is not of version " + std::to_string(kRecordVersion));
  GradeShardRecord r{parseShard(j.at("shard").get<std::string>()), j.at("as").get<std::string>(),
                     j.at("scenes").get<std::vector<std::string>>(),
                     j.at("submissions").get<std::vector<std::string>>(), j.at("graded").get<std::set<std::string>>()};
  for (const std::string& name : r.submissions)  // merge writes OUT/<name>: a name grade would refuse names nothing
    if (const std::string problem = solverNameProblem(name); !problem.empty())
      throw std::runtime_error("a submission of it is not one grade takes: " + problem);
  if (r.graded != gradedBy(r.spec, r.submissions))
    throw std::runtime_error("its submissions are not those of its shard");
  return r;
}

std::vector<Grade> parseGradebook(const nlohmann::json& j) {
  std::vector<Grade> grades;
  for (const nlohmann::json& g : j)
    grades.push_back({g.at("solver").get<std::string>(), g.at("scenes").get<int>(), g.at("passed").get<int>(),
                      g.at("failed").get<int>(), g.at("errors").get<int>(), g.at("not_applicable").get<int>(),
                      g.at("exit_code").get<int>(), g.at("mistakes").get<std::set<std::string>>()});
  return grades;
}

/// A grade shard's folder as merge read it.
struct ReadGradeShard {
  std::string folder;
  GradeShardRecord record;
  std::vector<Grade> grades;
};

std::string problemOf(const std::string& folder, const std::string& what) {
  return "(command line):1:1: shards: '" + folder + "' " + what;
}

// The shard in `folder` with its gradebook, or the problem that names it.
std::optional<ReadGradeShard> readGradeShard(const std::string& folder, std::vector<std::string>& problems) {
  try {
    if (!isGradeShard(folder)) throw std::runtime_error(std::string("holds no ") + kGradeShardRecord);
    ReadGradeShard s{folder, parseRecord(readJson(fs::path(folder) / kGradeShardRecord)),
                     parseGradebook(readJson(fs::path(folder) / "gradebook.json"))};
    std::set<std::string> inBook;
    for (const Grade& g : s.grades) {
      inBook.insert(g.name);
      if (!fs::is_regular_file(fs::path(folder) / g.name / "summary.md"))
        throw std::runtime_error("has no report folder for '" + g.name + "'");
    }
    if (inBook != s.record.graded) throw std::runtime_error("has a gradebook that is not its shard's");
    return s;
  } catch (const std::exception& e) {
    problems.push_back(problemOf(folder, std::string("is not a grade shard's folder: ") + e.what()));
  }
  return std::nullopt;
}

// Problems with the shards as a whole: of different grades, one twice, one missing, the --out folder among them.
void checkWhole(const std::vector<ReadGradeShard>& shards, const std::string& out, std::vector<std::string>& problems) {
  const GradeShardRecord& first = shards.front().record;
  std::map<int, std::string> byIndex;
  std::error_code ec;
  for (const ReadGradeShard& s : shards) {
    const GradeShardRecord& r = s.record;
    if (r.spec.count != first.spec.count || r.as != first.as || r.scenes != first.scenes ||
        r.submissions != first.submissions)
      problems.push_back(problemOf(s.folder, "is a shard of another grade than '" + shards.front().folder +
                                                 "' (other shard count, profile, scenes or submissions)"));
    else if (!byIndex.emplace(r.spec.index, s.folder).second)
      problems.push_back(problemOf(s.folder, "is shard " + std::to_string(r.spec.index) + ", as '" +
                                                 byIndex[r.spec.index] + "' is: give every shard once"));
    if (fs::exists(out, ec) && fs::equivalent(s.folder, out, ec))
      problems.push_back(problemOf(s.folder, "is also the --out folder: merge the shards into another folder"));
  }
  if (!problems.empty()) return;
  for (int k = 1; k <= first.spec.count; ++k)
    if (!byIndex.count(k))
      problems.push_back("(command line):1:1: shards: shard " + std::to_string(k) + "/" +
                         std::to_string(first.spec.count) + " is missing");
}
}  // namespace

GradeShardRecord gradeShardRecord(ShardSpec spec, const std::vector<SceneFile>& files, const std::string& as,
                                  const std::vector<std::string>& submissions) {
  GradeShardRecord r{spec, as, {}, submissions, gradedBy(spec, submissions)};
  for (const SceneFile& f : files) r.scenes.push_back(f.scene.name);
  return r;
}

void writeGradeShardRecord(const std::string& out, const std::optional<GradeShardRecord>& record) {
  const fs::path path = fs::path(out) / kGradeShardRecord;
  if (!record) return (void)fs::remove(path);  // an earlier shard's record in a grade folder grade owns
  const nlohmann::ordered_json j = {
      {"version", kRecordVersion},
      {"shard", std::to_string(record->spec.index) + "/" + std::to_string(record->spec.count)},
      {"as", record->as},
      {"scenes", record->scenes},
      {"submissions", record->submissions},
      {"graded", record->graded}};
  writeAtomically(path.string(), j.dump(2) + "\n");
}

bool isGradeShard(const std::string& folder) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(folder) / kGradeShardRecord, ec);
}

int mergeGradeShards(const std::vector<std::string>& folders, const std::string& out) {
  std::vector<std::string> problems;
  std::vector<ReadGradeShard> shards;
  for (const std::string& f : folders)
    if (std::optional<ReadGradeShard> s = readGradeShard(f, problems)) shards.push_back(std::move(*s));
  if (problems.empty()) checkWhole(shards, out, problems);
  if (const std::string p = gradeFolderProblem(out); !p.empty()) problems.push_back("(command line):1:1: --out: " + p);
  if (!problems.empty()) throw InputError(problems);
  std::map<std::string, std::pair<const ReadGradeShard*, const Grade*>> where;
  for (const ReadGradeShard& s : shards)
    for (const Grade& g : s.grades) where[g.name] = {&s, &g};
  fs::create_directories(out);
  std::vector<Grade> grades;
  int worst = 0;
  for (const std::string& name : shards.front().record.submissions) {
    const auto [shard, grade] = where.at(name);
    const fs::path target = fs::path(out) / name;
    fs::remove_all(target);  // a report folder an earlier grade or merge wrote (gradeFolderProblem checked it)
    fs::copy(fs::path(shard->folder) / name, target, fs::copy_options::recursive);
    printGradeLine(std::cout, *grade);
    worst = std::max(worst, grade->exitCode);
    grades.push_back(*grade);
  }
  writeGradebook(out, grades);
  writeGradeShardRecord(out, std::nullopt);
  std::cout << "grade: merged " << shards.size() << " shard(s); gradebook in "
            << (fs::path(out) / "gradebook.csv").string() << "\n";
  return worst;
}

}  // namespace pba::crosscheck
