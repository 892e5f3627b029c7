// SPDX-License-Identifier: MIT
// The order of a run's jobs (case_schedule.h).
#include "crosscheck/workers/case_schedule.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace pba::crosscheck {
namespace {
/// A scene split across workers: its engine runs are made first, each in its own worker, then the case itself, in a
/// worker forked with them (RunCache::preload()), runs its checks. A run ahead costs a fork and its states through a
/// pipe (64 B per body and step: a few ms per 10⁵), while 10⁵ body-steps cost about 10 ms in the cheapest engine
/// (core, ~100 ns per body-step, reports/bench.md) and 0.3 s in Bullet: from there on a split gains.
constexpr double kSplitBodySteps = 1e5;

/// kSplitBodySteps, or CROSSCHECK_TEST_SPLIT when set (test only: 0 splits every scene).
double splitBodySteps() {
  const char* text = std::getenv("CROSSCHECK_TEST_SPLIT");
  return text ? std::atof(text) : kSplitBodySteps;
}

double bodySteps(const Scene& scene) {
  return static_cast<double>(scene.bodies.size()) * static_cast<double>(scene.stepCount);
}

}  // namespace

CaseSchedule::CaseSchedule(const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                           std::size_t jobs)
    : done(files.size()),
      crashed(files.size()),
      start(files.size()),
      preloaded(files.size()),
      pending_(files.size()),
      started_(files.size()),
      caseTaken_(files.size()) {
  const double splitFrom = splitBodySteps();
  for (std::size_t i = 0; i < files.size(); ++i)
    if (jobs > 1 && bodySteps(files[i].scene) >= splitFrom) split_.push_back(i);
  std::stable_sort(split_.begin(), split_.end(),
                   [&](std::size_t a, std::size_t b) { return bodySteps(files[a].scene) > bodySteps(files[b].scene); });
  for (auto i = split_.rbegin(); i != split_.rend(); ++i) {
    const std::vector<RunKey> runs = plannedRuns(files[*i], engines);
    for (auto key = runs.rbegin(); key != runs.rend(); ++key) ahead_.push_back({*i, *key});
    pending_[*i] = runs.size();
  }
}

std::optional<Job> CaseSchedule::take() {
  if (!again.empty()) {
    const std::size_t i = again.back();
    again.pop_back();
    return Job{i, std::nullopt};
  }
  for (std::size_t i : split_)
    if (pending_[i] == 0 && !done[i] && !caseTaken_[i]) return startCase(i);
  if (!ahead_.empty()) {
    const Job j = ahead_.back();
    ahead_.pop_back();
    if (!started_[j.index]) start[j.index] = Clock::now(), started_[j.index] = true;
    return j;
  }
  while (next_ < done.size() && (started_[next_] || pending_[next_] > 0)) ++next_;
  if (next_ < done.size()) return startCase(next_);
  return std::nullopt;
}

void CaseSchedule::runAheadBack(std::size_t index, const RunKey& key, std::optional<Trajectory> run) {
  if (run) preloaded[index].emplace_back(key, std::move(*run));
  --pending_[index];
}

Job CaseSchedule::startCase(std::size_t i) {
  if (!started_[i]) start[i] = Clock::now(), started_[i] = true;
  caseTaken_[i] = true;
  return Job{i, std::nullopt};
}

}  // namespace pba::crosscheck
