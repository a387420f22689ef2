#include "pdsim/output/field_picture.hpp"

#include <algorithm>
#include <cmath>

#include "pdsim/output/raster.hpp"

namespace pdsim {

void write_field_png(const std::filesystem::path& path, const Grid& grid, const std::vector<double>& values,
                     const std::vector<std::ptrdiff_t>& points, const FieldPicture& pic) {
  // Extent of the drawn points in cells.
  int imin = grid.nx(), imax = -1, jmin = grid.ny(), jmax = -1;
  for (auto c : points) {
    imin = std::min(imin, grid.i_of(c));
    imax = std::max(imax, grid.i_of(c));
    jmin = std::min(jmin, grid.j_of(c));
    jmax = std::max(jmax, grid.j_of(c));
  }
  if (imax < imin) return;
  const int ncx = imax - imin + 1, ncy = jmax - jmin + 1;
  const double scale = std::min(static_cast<double>(pic.max_width) / ncx, static_cast<double>(pic.max_height) / ncy);
  const int pw = std::max(1, static_cast<int>(std::floor(ncx * scale)));
  const int ph = std::max(1, static_cast<int>(std::floor(ncy * scale)));
  const int left = 20, right = 130, bottom = 20, top = 50;
  RgbImage img(left + pw + right, bottom + ph + top);

  // Each pixel shows the cell under its centre: blocks when the lattice is
  // coarse, sampling when it is finer than the picture.
  std::vector<double> cellval(static_cast<std::size_t>(ncx) * ncy, std::nan(""));
  std::vector<unsigned char> present(cellval.size(), 0);
  for (auto c : points) {
    const std::size_t at = static_cast<std::size_t>(grid.j_of(c) - jmin) * ncx + (grid.i_of(c) - imin);
    cellval[at] = values[c];
    present[at] = 1;
  }
  const double span = pic.vmax > pic.vmin ? pic.vmax - pic.vmin : 1.0;
  img.fill_rect(left, bottom, left + pw, bottom + ph, {235, 235, 235});
  for (int py = 0; py < ph; ++py) {
    const int cj = std::min(ncy - 1, static_cast<int>((py + 0.5) / scale));
    for (int px = 0; px < pw; ++px) {
      const int ci = std::min(ncx - 1, static_cast<int>((px + 0.5) / scale));
      const std::size_t at = static_cast<std::size_t>(cj) * ncx + ci;
      if (!present[at]) continue;
      const double t = (cellval[at] - pic.vmin) / span;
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

}  // namespace pdsim
