#pragma once
// A picture of a scalar field on the lattice (damage.png, error maps, grain
// maps): one coloured block per point, a colour bar and a title.
//
// It is made in three steps, so that a lattice split over ranks is drawn
// without any rank holding all of it (pdsim/run/field_picture_ranks.hpp):
// the extent of the drawn points, the sampling of the plot's pixel rows
// (each by whoever holds the lattice row under it) and the drawing of the
// sampled pixels.  write_field_png does all three for a lattice held whole.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim {

struct FieldPicture {
  std::string title;
  std::string label;  // colour-bar label
  double vmin = 0.0, vmax = 1.0;
  bool signed_map = false;                // diverging map around the centre of [vmin, vmax]
  int max_width = 900, max_height = 700;  // of the plot area, pixels
};

// The drawn points in cells: columns imin..imax, rows jmin..jmax of the
// whole lattice (Grid::global_row).  Empty when there are no points.
struct PictureExtent {
  int imin = 0, imax = -1, jmin = 0, jmax = -1;
  bool empty() const { return imax < imin; }
};
PictureExtent drawn_extent(const Grid& grid, const std::vector<std::ptrdiff_t>& points);

// The plot area's pixels and the cell under the centre of each: blocks when
// the lattice is coarse, sampling when it is finer than the picture.  The
// cell row grows with the pixel row.  The extent must not be empty.
class PictureLayout {
 public:
  PictureLayout(const PictureExtent& extent, const FieldPicture& picture);
  int width() const { return width_; }
  int height() const { return height_; }
  int cell_column(int px) const;  // of the lattice
  int cell_row(int py) const;     // of the whole lattice

 private:
  PictureExtent extent_;
  double scale_;  // pixels per cell
  int width_, height_;
};

// Pixel rows of the plot area, row-major: for each pixel whether the cell
// under it is drawn (one byte), then that cell's value (a double's bytes),
// so that pixel rows sampled apart join by concatenating their bytes.
class SampledPixels {
 public:
  static constexpr std::size_t kPixelBytes = 1 + sizeof(double);
  SampledPixels() = default;
  explicit SampledPixels(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::size_t pixels() const { return bytes_.size() / kPixelBytes; }
  bool present(std::size_t k) const { return bytes_[k * kPixelBytes] != 0; }
  double value(std::size_t k) const {
    double v;
    std::memcpy(&v, bytes_.data() + k * kPixelBytes + 1, sizeof v);
    return v;
  }
  void reserve(std::size_t pixels) { bytes_.reserve(pixels * kPixelBytes); }
  void add(bool present, double value);

 private:
  std::vector<std::uint8_t> bytes_;
};

// The pixel rows whose cell row lies in the whole lattice's rows
// [first_row, end_row), which `grid` holds; values: per cell of grid, only
// `points` are drawn.
SampledPixels sample_pixel_rows(const Grid& grid, const std::vector<double>& values,
                                const std::vector<std::ptrdiff_t>& points, const PictureLayout& layout, int first_row,
                                int end_row);

// The picture from every pixel row of the layout.  Throws OutputError.
void draw_field_png(const std::filesystem::path& path, const PictureLayout& layout, const SampledPixels& pixels,
                    const FieldPicture& picture);

// values: per grid cell; only `points` are drawn (nothing is written when
// there are none).  Throws OutputError.
void write_field_png(const std::filesystem::path& path, const Grid& grid, const std::vector<double>& values,
                     const std::vector<std::ptrdiff_t>& points, const FieldPicture& picture);

}  // namespace pdsim
