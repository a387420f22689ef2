#include "pdsim/run/rank_links.hpp"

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
  l->exchange = ranks::exchange;
  return l;
}

}  // namespace pdsim
