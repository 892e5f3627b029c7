// SPDX-License-Identifier: MIT
// `crosscheck grade` (see grade.h).
#include "crosscheck/cli/grade.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/cli/grade_merge.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"

namespace pba::crosscheck {
namespace {
namespace fs = std::filesystem;

[[noreturn]] void bad(const std::string& option, const std::string& message) {
  throw InputError({"(command line):1:1: " + option + ": " + message});
}

struct Submission {
  std::string name, command;
  std::vector<std::string> readOnly;  ///< its folder (or its command's, foldersNamedBy), read-only in the sandbox
};

// A folder with an executable `solve` (named after the folder), or NAME=COMMAND.
Submission submissionOf(const std::string& spec) {
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    const fs::path folder = fs::absolute(spec).lexically_normal();
    const fs::path entry = folder / kSubmissionEntryPoint;
    if (::access(entry.c_str(), X_OK) != 0)
      bad("submission", "'" + spec + "' has no executable '" + kSubmissionEntryPoint + "' (its entry point)");
    std::string name = folder.filename().string();
    if (name.empty()) name = folder.parent_path().filename().string();
    if (const std::string problem = solverNameProblem(name); !problem.empty())
      bad("submission", "folder '" + spec + "': its name names the submission, and " + problem +
                            " (rename the folder, or give NAME=COMMAND)");
    return {name, "'" + entry.string() + "'", {folder.string()}};
  }
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos) bad("submission", "'" + spec + "' is neither a folder nor NAME=COMMAND");
  if (const std::string problem = solverNameProblem(spec.substr(0, eq)); !problem.empty()) bad("submission", problem);
  const std::string command = spec.substr(eq + 1);
  return {spec.substr(0, eq), command, foldersNamedBy(command)};  // in the sandbox, the folders of its files
}

}  // namespace

std::string gradeFolderProblem(const std::string& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return "";
  if (!fs::is_directory(out, ec) || fs::is_symlink(out, ec)) return "'" + out + "' is not a folder";
  for (const fs::directory_entry& e : fs::directory_iterator(out, ec)) {
    const std::string name = e.path().filename().string();
    if (name == "gradebook.csv" || name == "gradebook.json" || name == kGradeShardRecord) continue;
    if (e.is_directory() && !e.is_symlink() && outputFolderProblem(e.path().string()).empty()) continue;
    return "'" + out + "' holds '" + name + "', which grade did not write; give a new or empty folder";
  }
  return "";
}

namespace {
// The hint models a note names: each name of the registry's hint models that stands in it as a word of its own.
std::set<std::string> modelsNamedIn(const std::string& note) {
  const auto partOfAName = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '+'; };
  std::set<std::string> named;
  for (const ProfileInfo& p : profileTable()) {
    if (p.kind != ProfileKind::HintModel) continue;
    for (std::size_t at = note.find(p.name); at != std::string::npos; at = note.find(p.name, at + 1)) {
      const std::size_t end = at + p.name.size();
      if ((at == 0 || !partOfAName(note[at - 1])) && (end == note.size() || !partOfAName(note[end])))
        named.insert(p.name);
    }
  }
  return named;
}

Grade gradeOf(const std::string& name, const std::vector<SceneResult>& results, const std::string& as) {
  Grade g{name};
  for (const SceneResult& r : results) {
    bool ran = false;
    for (const Row& w : r.rows) {
      if (w.engine != name) continue;
      if (w.verdict == Verdict::Pass) ++g.passed, ran = true;
      if (w.verdict == Verdict::Fail) ++g.failed, ran = true;
      if (w.verdict == Verdict::Error || w.verdict == Verdict::Diverged) ++g.errors;
      if (w.verdict == Verdict::NotApplicable) ++g.notApplicable;
      if (!isFailure(w.verdict)) continue;
      if (w.checkIndex == kSchemeCheck) g.mistakes.insert(otherScheme(as));  // x += v_new dt, claiming F4's v_old
      for (const std::string& m : modelsNamedIn(w.note)) g.mistakes.insert(m);
    }
    g.scenes += ran;
  }
  return g;
}

}  // namespace

void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f.flush()) throw std::runtime_error("writing " + tmp);
  }
  fs::rename(tmp, path);
}

void printGradeLine(std::ostream& out, const Grade& g) {
  out << "grade: " << g.name << ": " << g.scenes << " scene(s), " << g.passed << " passed, " << g.failed << " failed, "
      << g.errors << " error(s)" << (g.mistakes.empty() ? "" : "; named:");
  for (const std::string& m : g.mistakes) out << " " << m;
  out << "\n";
}

void writeGradebook(const std::string& out, const std::vector<Grade>& grades) {
  std::string csv = "solver,scenes,passed,failed,errors,n/a,mistakes\n";
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const Grade& g : grades) {
    std::string mistakes;
    for (const std::string& m : g.mistakes) mistakes += (mistakes.empty() ? "" : " ") + m;
    csv += g.name + "," + std::to_string(g.scenes) + "," + std::to_string(g.passed) + "," + std::to_string(g.failed) +
           "," + std::to_string(g.errors) + "," + std::to_string(g.notApplicable) + "," + mistakes + "\n";
    j.push_back({{"solver", g.name},
                 {"scenes", g.scenes},
                 {"passed", g.passed},
                 {"failed", g.failed},
                 {"errors", g.errors},
                 {"not_applicable", g.notApplicable},
                 {"mistakes", g.mistakes},
                 {"report", g.name + "/summary.md"},
                 {"exit_code", g.exitCode}});
  }
  fs::create_directories(out);
  writeAtomically((fs::path(out) / "gradebook.csv").string(), csv);
  writeAtomically((fs::path(out) / "gradebook.json").string(), j.dump(2) + "\n");
}

int runGrade(const GradeArgs& a, const std::string& scenesDir, const volatile std::sig_atomic_t* interrupted) {
  if (a.submissions.empty()) bad("submission", "give at least one submission folder or NAME=COMMAND");
  std::vector<Submission> subs;
  std::vector<std::string> names;
  for (const std::string& s : a.submissions) {
    subs.push_back(submissionOf(s));
    if (std::find(names.begin(), names.end(), subs.back().name) != names.end())
      bad("submission", "two submissions are named '" + subs.back().name + "'");
    names.push_back(subs.back().name);
  }
  if (!a.noSandbox && !sandboxAvailable())
    bad("--no-sandbox", std::string("a submission is untrusted code and grade runs it in a sandbox, but ") +
                            bubblewrapProgram() +
                            " is missing (Debian's package bubblewrap); install it, or give --no-sandbox");
  if (const std::string problem = gradeFolderProblem(a.out); !problem.empty()) bad("--out", problem);
  const std::vector<SceneFile> files = loadSuite(a.scenes, scenesDir);  // all input errors before any run
  std::optional<GradeShardRecord> record;
  if (a.shard) record = gradeShardRecord(parseShard(*a.shard), files, a.as, names);
  for (const Submission& s : subs) {  // each name and command checked as run --solver checks them
    SolverOptions check;
    check.solvers = {s.name + "=" + s.command};
    check.as = a.as;
    configureSolverColumns(check, scenesDir);
  }
  if (record)
    std::cout << "grade: shard " << record->spec.index << "/" << record->spec.count << ": " << record->graded.size()
              << " of the " << subs.size() << " submissions (merge the shards' folders with `crosscheck merge`)\n";
  std::cout << "grade: " << (record ? record->graded.size() : subs.size()) << " submission(s) on " << files.size()
            << " scene(s), judged as " << a.as
            << (a.noSandbox ? ", NOT sandboxed (--no-sandbox)"
                            : ", each in a bubblewrap sandbox (no network, no file "
                              "but its own folder and the system, read-only)")
            << "\n";
  std::vector<Grade> grades;
  int worst = 0;
  for (const Submission& s : subs) {
    if (record && !record->graded.count(s.name)) continue;  // another shard's
    SolverOptions o;
    o.solvers = {s.name + "=" + s.command};
    o.as = a.as, o.sandbox = !a.noSandbox, o.limits.wallSeconds = a.seconds, o.readOnly = s.readOnly;
    configureSolverColumns(o, scenesDir);
    RunOptions run;
    run.jobs = a.jobs, run.interrupted = interrupted;
    RunOutcome outcome;
    const std::vector<SceneResult> results = runCases(files, {a.as}, run, &outcome);
    if (outcome.interrupted || (interrupted && *interrupted)) return 2;
    const std::string folder = (fs::path(a.out) / s.name).string();
    fs::create_directories(a.out);
    writeReport(results, folder);
    Grade g = gradeOf(s.name, results, a.as);
    g.exitCode = outcome.internalErrors ? 3 : g.failed || g.errors ? 1 : 0;
    worst = std::max(worst, g.exitCode);
    printGradeLine(std::cout, g);
    grades.push_back(std::move(g));
  }
  writeGradebook(a.out, grades);
  writeGradeShardRecord(a.out, record);  // or remove an earlier grade's, which would no longer be true
  std::cout << "grade: gradebook in " << (fs::path(a.out) / "gradebook.csv").string() << "\n";
  return worst;
}

}  // namespace pba::crosscheck
