// The ghost rows of a subdomain (pdsim/model/subdomain.hpp): each rank
// sends the owned rows its neighbours hold as ghosts, one horizon of them,
// whole padded rows of every array at once.
#include <cstring>

#include "pdsim/model/model.hpp"

namespace pdsim {

void Model::refresh_ghosts(std::span<double* const> arrays) const {
  if (!subdomain.split()) return;
  std::vector<double*> live;
  for (double* a : arrays) {
    if (a) live.push_back(a);
  }
  if (live.empty()) return;
  const Subdomain& sd = subdomain;
  const int below = sd.rank > 0 ? sd.rank - 1 : -1;
  const int above = sd.rank + 1 < sd.ranks ? sd.rank + 1 : -1;
  const std::size_t row = static_cast<std::size_t>(grid.stride());
  const std::size_t rows = static_cast<std::size_t>(sd.halo);
  const std::size_t count = row * rows * live.size();
  // Local row j's first cell, pad columns included.
  auto row_start = [&](int j) { return static_cast<std::size_t>(grid.index(-grid.pad(), j)); };
  auto pack = [&](int j0, std::vector<double>& buf) {
    buf.resize(count);
    double* out = buf.data();
    for (double* a : live) {
      std::memcpy(out, a + row_start(j0), sizeof(double) * row * rows);
      out += row * rows;
    }
  };
  auto unpack = [&](int j0, const std::vector<double>& buf) {
    const double* in = buf.data();
    for (double* a : live) {
      std::memcpy(a + row_start(j0), in, sizeof(double) * row * rows);
      in += row * rows;
    }
  };
  std::vector<double> send, receive(count);
  // Upwards: my top owned rows become the bottom ghosts of the rank above.
  if (above >= 0) pack(sd.end_local() - sd.halo, send);
  links->exchange(above, send, below, receive);
  if (below >= 0) unpack(sd.first_local() - sd.halo, receive);
  // Downwards: my bottom owned rows become the top ghosts of the rank below.
  if (below >= 0) pack(sd.first_local(), send);
  links->exchange(below, send, above, receive);
  if (above >= 0) unpack(sd.end_local(), receive);
  halo_bytes_sent_ += sizeof(double) * count * static_cast<std::size_t>((above >= 0) + (below >= 0));
}

}  // namespace pdsim
