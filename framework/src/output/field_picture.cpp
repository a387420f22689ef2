#include "pdsim/output/field_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "pdsim/output/raster.hpp"

namespace pdsim {

PictureExtent drawn_extent(const Grid& grid, const std::vector<std::ptrdiff_t>& points) {
  PictureExtent e{std::numeric_limits<int>::max(), -1, std::numeric_limits<int>::max(), -1};
  for (auto c : points) {
    e.imin = std::min(e.imin, grid.i_of(c));
    e.imax = std::max(e.imax, grid.i_of(c));
    e.jmin = std::min(e.jmin, grid.global_row(c));
    e.jmax = std::max(e.jmax, grid.global_row(c));
  }
  return e;
}

PictureLayout::PictureLayout(const PictureExtent& extent, const FieldPicture& pic) : extent_(extent) {
  if (extent.empty()) throw std::logic_error("PictureLayout: no points to draw");
  const int ncx = extent.imax - extent.imin + 1, ncy = extent.jmax - extent.jmin + 1;
  scale_ = std::min(static_cast<double>(pic.max_width) / ncx, static_cast<double>(pic.max_height) / ncy);
  width_ = std::max(1, static_cast<int>(std::floor(ncx * scale_)));
  height_ = std::max(1, static_cast<int>(std::floor(ncy * scale_)));
}

int PictureLayout::cell_column(int px) const {
  return extent_.imin + std::min(extent_.imax - extent_.imin, static_cast<int>((px + 0.5) / scale_));
}

int PictureLayout::cell_row(int py) const {
  return extent_.jmin + std::min(extent_.jmax - extent_.jmin, static_cast<int>((py + 0.5) / scale_));
}

void SampledPixels::add(bool present, double value) {
  const std::size_t at = bytes_.size();
  bytes_.resize(at + kPixelBytes);
  bytes_[at] = present ? 1 : 0;
  std::memcpy(bytes_.data() + at + 1, &value, sizeof value);
}

SampledPixels sample_pixel_rows(const Grid& grid, const std::vector<double>& values,
                                const std::vector<std::ptrdiff_t>& points, const PictureLayout& layout, int first_row,
                                int end_row) {
  std::vector<std::uint8_t> drawn(grid.cells(), 0);
  for (auto c : points) drawn[static_cast<std::size_t>(c)] = 1;
  auto mine = [&](int py) {
    const int row = layout.cell_row(py);
    return row >= first_row && row < end_row;
  };
  std::size_t rows = 0;
  for (int py = 0; py < layout.height(); ++py) rows += mine(py);
  SampledPixels out;
  out.reserve(rows * static_cast<std::size_t>(layout.width()));
  for (int py = 0; py < layout.height(); ++py) {
    if (!mine(py)) continue;
    const int row = layout.cell_row(py);
    for (int px = 0; px < layout.width(); ++px) {
      const std::ptrdiff_t c = grid.index(layout.cell_column(px), row - grid.row0());
      const bool here = drawn[static_cast<std::size_t>(c)] != 0;
      out.add(here, here ? values[static_cast<std::size_t>(c)] : 0.0);
    }
  }
  return out;
}

void draw_field_png(const std::filesystem::path& path, const PictureLayout& layout, const SampledPixels& pixels,
                    const FieldPicture& pic) {
  const int pw = layout.width(), ph = layout.height();
  if (pixels.bytes().size() !=
      static_cast<std::size_t>(pw) * static_cast<std::size_t>(ph) * SampledPixels::kPixelBytes) {
    throw std::logic_error("draw_field_png: the sampled pixels do not fill the plot area");
  }
  const int left = 20, right = 130, bottom = 20, top = 50;
  RgbImage img(left + pw + right, bottom + ph + top);
  const double span = pic.vmax > pic.vmin ? pic.vmax - pic.vmin : 1.0;
  img.fill_rect(left, bottom, left + pw, bottom + ph, {235, 235, 235});
  std::size_t at = 0;
  for (int py = 0; py < ph; ++py) {
    for (int px = 0; px < pw; ++px, ++at) {
      if (!pixels.present(at)) continue;
      const double t = (pixels.value(at) - pic.vmin) / span;
      img.set(left + px, bottom + py, pic.signed_map ? diverging(2.0 * t - 1.0) : viridis(t));
    }
  }
  img.frame_rect(left - 1, bottom - 1, left + pw + 1, bottom + ph + 1, {0, 0, 0});
  const int bar_x = left + pw + 20;
  draw_colour_bar(img, bar_x, bottom + ph / 8, bar_x + 18, bottom + ph - ph / 8, pic.vmin, pic.vmax, pic.label,
                  pic.signed_map);
  img.text(left, bottom + ph + 16, pic.title, 16, {0, 0, 0}, 0, 0);
  img.save_png(path);
}

void write_field_png(const std::filesystem::path& path, const Grid& grid, const std::vector<double>& values,
                     const std::vector<std::ptrdiff_t>& points, const FieldPicture& pic) {
  const PictureExtent extent = drawn_extent(grid, points);
  if (extent.empty()) return;
  const PictureLayout layout(extent, pic);
  const SampledPixels pixels = sample_pixel_rows(grid, values, points, layout, grid.row0(), grid.row0() + grid.ny());
  draw_field_png(path, layout, pixels, pic);
}

}  // namespace pdsim
