#include "pdsim/run/field_picture_ranks.hpp"

namespace pdsim {

namespace {

// The extent of every rank's points; cell indices are exact as doubles.
PictureExtent extent_over_ranks(const RankLinks& l, PictureExtent e) {
  e.imin = static_cast<int>(min_all(l, e.imin));
  e.imax = static_cast<int>(l.max_all(e.imax));
  e.jmin = static_cast<int>(min_all(l, e.jmin));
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
  // The owned rows: on one process every row of the lattice.
  SampledPixels pixels = sample_pixel_rows(m.grid, values, points, layout, sd.first_row, sd.end_row);
  if (links) pixels = SampledPixels(links->gather_to_root(pixels.bytes()));
  if (!links || links->rank == 0) draw_field_png(path, layout, pixels, picture);
}

}  // namespace pdsim
