#include "pdsim/run/rank_links.hpp"

#include <exception>

#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"

namespace pdsim {

std::shared_ptr<const RankLinks> job_rank_links() {
  if (ranks::count() == 1) return nullptr;
  auto l = std::make_shared<RankLinks>();
  l->rank = ranks::rank();
  l->count = ranks::count();
  l->gather_all = ranks::gather_all;
  l->max_all = ranks::max_all;
  l->sum_all = ranks::sum_all;
  l->gather_to_root = ranks::gather_to_root;
  l->broadcast_from_root = ranks::broadcast_from_root;
  l->exchange = ranks::exchange;
  return l;
}

void run_on_root(const RankLinks* links, const std::function<void()>& fn) {
  if (!links) {
    fn();
    return;
  }
  std::int64_t code = 0;
  std::exception_ptr error;
  if (links->rank == 0) {
    try {
      fn();
    } catch (const InputError&) {
      code = kExitInvalidInput;
      error = std::current_exception();
    } catch (const NumericalError&) {
      code = kExitNumerical;
      error = std::current_exception();
    } catch (...) {
      code = kExitFailure;
      error = std::current_exception();
    }
  }
  const std::int64_t agreed = links->sum_all(code);
  if (error) std::rethrow_exception(error);
  if (agreed != 0) throw PeerFailure(static_cast<int>(agreed));
}

FirstFailure first_failure(const RankLinks& links, bool failed, const std::string& message) {
  // The lowest failing rank; the rank count when none failed.
  const int first = static_cast<int>(min_all(links, failed ? links.rank : links.count));
  if (first == links.count) return {};
  std::vector<std::uint8_t> mine;
  if (links.rank == first) mine.assign(message.begin(), message.end());
  const std::vector<std::uint8_t> text = links.gather_to_root(mine);
  return {first, std::string(text.begin(), text.end())};
}

}  // namespace pdsim
