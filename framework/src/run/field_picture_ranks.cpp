#include "pdsim/run/field_picture_ranks.hpp"

namespace pdsim {

namespace {

// The extent of every rank's points.  The lowest of the minima is the
// largest of their negations; cell indices are exact as doubles.
PictureExtent extent_over_ranks(const RankLinks& l, PictureExtent e) {
  e.imin = static_cast<int>(-l.max_all(-static_cast<double>(e.imin)));
  e.imax = static_cast<int>(l.max_all(e.imax));
  e.jmin = static_cast<int>(-l.max_all(-static_cast<double>(e.jmin)));
  e.jmax = static_cast<int>(l.max_all(e.jmax));
  return e;
}

}  // namespace

void write_model_field_png(const std::filesystem::path& path, const Model& m, const std::vector<double>& values,
                           const std::vector<std::ptrdiff_t>& points, const FieldPicture& picture) {
  const Subdomain& sd = m.subdomain;
  const RankLinks* links = sd.split() ? m.links.get() : nullptr;
  PictureExtent extent = drawn_extent(m.grid, points);
  if (links) extent = extent_over_ranks(*links, extent);
  if (extent.empty()) return;
  const PictureLayout layout(extent, picture);
  // One process: every row of its grid is its own.
  const int first_row = links ? sd.first_row : m.grid.row0();
  const int end_row = links ? sd.end_row : m.grid.row0() + m.grid.ny();
  SampledPixels pixels = sample_pixel_rows(m.grid, values, points, layout, first_row, end_row);
  if (links) pixels = SampledPixels(links->gather_to_root(pixels.bytes()));
  if (!links || links->rank == 0) draw_field_png(path, layout, pixels, picture);
}

}  // namespace pdsim
