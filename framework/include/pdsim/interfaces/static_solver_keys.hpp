#pragma once
// Keys every static solver declares in its [solver] schema.
#include "pdsim/params/schema.hpp"

namespace pdsim {

// solver.allow_unconverged: a static solution that stopped at its iteration
// limit is a failed run (status "not_converged", exit 4) unless the user
// accepts it (issue 18, item 10).
inline void add_static_solver_keys(Schema& s) {
  s.boolean("allow_unconverged")
      .with_default(false)
      .with_doc(
          "accept a solution that stops at max_iterations above the tolerance (else: status not_converged, exit 4)");
}

}  // namespace pdsim
