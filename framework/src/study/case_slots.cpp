// The slots cases run in (case_slots.hpp): this process, or other ranks.
#include "case_slots.hpp"

#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdsim/parallel/ranks.hpp"

namespace pdsim {

namespace {

// Rank 0 to a worker: a case, or the end of the study.
constexpr int kJobTag = 41;
// A worker to rank 0: how its case ended.
constexpr int kDoneTag = 42;

class LocalSlots final : public CaseSlots {
 public:
  LocalSlots(const Study& study, const Registry& registry, const StudyOptions& options)
      : study_(study), registry_(registry), options_(options) {}
  int slots() const override { return 1; }
  int running() const override { return job_ ? 1 : 0; }
  void start(const CaseJob& job) override {
    if (job_) throw std::logic_error("LocalSlots::start with its slot taken");
    job_ = job;
  }
  FinishedCase next_finished() override {
    if (!job_) throw std::logic_error("LocalSlots::next_finished with nothing started");
    const CaseJob job = *job_;
    job_.reset();
    return {job.index, run_case_attempt(study_, registry_, options_, study_.cases.at(job.index), job.dir, job.resume)};
  }
  void finish(int) override {}

 private:
  const Study& study_;
  const Registry& registry_;
  const StudyOptions& options_;
  std::optional<CaseJob> job_;
};

class RankSlots final : public CaseSlots {
 public:
  RankSlots() : case_of_rank_(static_cast<std::size_t>(ranks::count()), kFree) {}
  ~RankSlots() override {
    // Unwinding from an error on rank 0: the workers must not wait forever.
    if (!finished_) {
      try {
        finish(kExitFailure);
      } catch (...) {
        ranks::abort_all(kExitFailure);
      }
    }
  }
  int slots() const override { return ranks::count() - 1; }
  int running() const override { return running_; }
  void start(const CaseJob& job) override {
    for (int r = 1; r < ranks::count(); ++r) {
      if (case_of_rank_[static_cast<std::size_t>(r)] != kFree) continue;
      nlohmann::json j;
      j["index"] = job.index;
      j["dir"] = job.dir.string();
      j["resume"] = job.resume;
      ranks::send(r, kJobTag, j.dump());
      case_of_rank_[static_cast<std::size_t>(r)] = job.index;
      ++running_;
      return;
    }
    throw std::logic_error("RankSlots::start with every rank busy");
  }
  FinishedCase next_finished() override {
    if (running_ == 0) throw std::logic_error("RankSlots::next_finished with nothing started");
    const ranks::Message m = ranks::receive_any(kDoneTag);
    auto& slot = case_of_rank_.at(static_cast<std::size_t>(m.from));
    if (slot == kFree) throw std::logic_error("a case result from rank " + std::to_string(m.from) + ", which has none");
    FinishedCase f{slot, attempt_from_text(m.text)};
    slot = kFree;
    --running_;
    return f;
  }
  void finish(int exit_code) override {
    finished_ = true;
    // Cases still running (after an error here) end first: their ranks
    // answer before they listen for the next job.
    while (running_ > 0) next_finished();
    nlohmann::json j;
    j["stop"] = exit_code;
    for (int r = 1; r < ranks::count(); ++r) ranks::send(r, kJobTag, j.dump());
  }

 private:
  static constexpr std::size_t kFree = static_cast<std::size_t>(-1);
  std::vector<std::size_t> case_of_rank_;
  int running_ = 0;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<CaseSlots> local_slots(const Study& study, const Registry& registry, const StudyOptions& options) {
  return std::make_unique<LocalSlots>(study, registry, options);
}

std::unique_ptr<CaseSlots> rank_slots() {
  if (ranks::count() < 2) throw std::logic_error("rank_slots on a job of one rank");
  return std::make_unique<RankSlots>();
}

int serve_study_cases(const Study& study, const Registry& registry, const StudyOptions& options) {
  for (;;) {
    const auto j = nlohmann::json::parse(ranks::receive_any(kJobTag).text);
    if (j.contains("stop")) return j.at("stop").get<int>();
    const std::size_t index = j.at("index").get<std::size_t>();
    const CaseAttempt a = run_case_attempt(study, registry, options, study.cases.at(index),
                                           j.at("dir").get<std::string>(), j.at("resume").get<bool>());
    ranks::send(0, kDoneTag, attempt_to_text(a));
  }
}

}  // namespace pdsim
