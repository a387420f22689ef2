// Field pictures of a lattice cut into bands of rows (pdsim/output/field_picture.hpp,
// docs/mpi.md "Damage over ranks"): each band's grid holding its rows and a
// few ghost rows, the extents of the bands' points combined, and the pixel
// rows each band samples over its own rows joined in band order, give the
// pixels of the whole lattice, bit for bit, whether the picture has more
// pixel rows than the lattice has rows (blocks) or fewer (sampling).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "pdsim/output/field_picture.hpp"

namespace pdsim::test {
namespace {

constexpr int kNx = 9, kGhostRows = 3;

bool material_at(int i, int j) {
  return (i * 7 + j * 3) % 5 != 0;  // holes in every row
}

// The rows [row0, row0 + ny) of a lattice of kNx columns.
Grid rows_of_lattice(int row0, int ny) {
  Grid g(kNx, ny, 2, 1.0, {0.0, 0.0}, row0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < kNx; ++i) {
      if (material_at(i, j + row0)) g.set_kind(g.index(i, j), PointKind::Material);
    }
  }
  return g;
}

// Per cell of g: a value of the cell's global position, NaN for a few, as an
// error map may hold.
std::vector<double> values_on(const Grid& g) {
  std::vector<double> v(g.cells(), -1.0);
  for (auto c : g.points()) {
    const int i = g.i_of(c), j = g.global_row(c);
    v[static_cast<std::size_t>(c)] = (i * 31 + j * 17) % 23 == 0 ? std::nan("") : std::sin(0.37 * i + 0.011 * j);
  }
  return v;
}

std::vector<std::ptrdiff_t> points_in_rows(const Grid& g, int first, int end) {
  std::vector<std::ptrdiff_t> out;
  for (auto c : g.points()) {
    if (g.global_row(c) >= first && g.global_row(c) < end) out.push_back(c);
  }
  return out;
}

void expect_bands_give_whole(int rows, const std::vector<int>& cuts) {
  FieldPicture pic;
  const Grid whole = rows_of_lattice(0, rows);
  const std::vector<double> whole_values = values_on(whole);
  const std::vector<std::ptrdiff_t> whole_points = whole.points();
  const PictureExtent want_extent = drawn_extent(whole, whole_points);
  const PictureLayout layout(want_extent, pic);
  const SampledPixels want = sample_pixel_rows(whole, whole_values, whole_points, layout, 0, rows);
  ASSERT_EQ(want.pixels(), static_cast<std::size_t>(layout.width()) * layout.height());

  PictureExtent extent{1 << 30, -1, 1 << 30, -1};
  std::vector<std::uint8_t> got;
  for (std::size_t b = 0; b + 1 < cuts.size(); ++b) {
    const int row0 = std::max(0, cuts[b] - kGhostRows), end = std::min(rows, cuts[b + 1] + kGhostRows);
    const Grid band = rows_of_lattice(row0, end - row0);
    const std::vector<std::ptrdiff_t> owned = points_in_rows(band, cuts[b], cuts[b + 1]);
    const PictureExtent e = drawn_extent(band, owned);
    extent = {std::min(extent.imin, e.imin), std::max(extent.imax, e.imax), std::min(extent.jmin, e.jmin),
              std::max(extent.jmax, e.jmax)};
    const SampledPixels part = sample_pixel_rows(band, values_on(band), owned, layout, cuts[b], cuts[b + 1]);
    got.insert(got.end(), part.bytes().begin(), part.bytes().end());
  }
  EXPECT_EQ(extent.imin, want_extent.imin);
  EXPECT_EQ(extent.imax, want_extent.imax);
  EXPECT_EQ(extent.jmin, want_extent.jmin);
  EXPECT_EQ(extent.jmax, want_extent.jmax);
  // The drawn flags and the values' bits.
  EXPECT_EQ(got, want.bytes());
}

TEST(FieldPicture, BandsOfACoarseLatticeGiveItsBlocks) {
  expect_bands_give_whole(40, {0, 13, 14, 27, 40});  // 17.5 pixel rows per row, a band of one row
}

TEST(FieldPicture, BandsOfAFineLatticeGiveItsSampledRows) {
  expect_bands_give_whole(1000, {0, 301, 302, 650, 1000});  // 0.7 pixel rows per row: rows skipped
}

TEST(FieldPicture, NoPointsDrawNothing) {
  const Grid g = rows_of_lattice(0, 4);
  EXPECT_TRUE(drawn_extent(g, {}).empty());
}

}  // namespace
}  // namespace pdsim::test
