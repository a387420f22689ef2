// Contact sheets of study reports: every case's picture, scaled down into
// one labelled grid (framework raster; pictures read by VTK's PNG reader).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>

#include "pdsim/output/raster.hpp"
#include "pdsim/study/plots.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

struct Picture {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;  // row 0 at the bottom, as VTK reads it
  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

bool read_png(const fs::path& path, Picture& pic) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return false;
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) return false;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  if (!img) return false;
  int dims[3] = {0, 0, 0};
  img->GetDimensions(dims);
  vtkDataArray* scalars = img->GetPointData() ? img->GetPointData()->GetScalars() : nullptr;
  if (!scalars || dims[0] <= 0 || dims[1] <= 0) return false;
  const int nc = scalars->GetNumberOfComponents();
  if (nc < 1) return false;
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_SHORT ? 1.0 / 257.0 : 1.0;
  pic.w = dims[0];
  pic.h = dims[1];
  pic.rgb.assign(static_cast<std::size_t>(pic.w) * pic.h * 3, 255);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(pic.w) * pic.h; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = scalars->GetComponent(i, nc >= 3 ? c : 0) * scale;
      pic.rgb[static_cast<std::size_t>(i) * 3 + c] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
  }
  return true;
}

// The picture scaled by `s` <= 1 (box filter) with its lower left corner at
// (x0, y0) of the sheet.
void place(RgbImage& sheet, const Picture& pic, int x0, int y0, double s) {
  const int w = std::max(1, static_cast<int>(std::floor(pic.w * s)));
  const int h = std::max(1, static_cast<int>(std::floor(pic.h * s)));
  for (int y = 0; y < h; ++y) {
    const int sy0 = std::min(pic.h - 1, static_cast<int>(y / s));
    const int sy1 = std::max(sy0 + 1, std::min(pic.h, static_cast<int>((y + 1) / s)));
    for (int x = 0; x < w; ++x) {
      const int sx0 = std::min(pic.w - 1, static_cast<int>(x / s));
      const int sx1 = std::max(sx0 + 1, std::min(pic.w, static_cast<int>((x + 1) / s)));
      unsigned long r = 0, g = 0, b = 0, n = 0;
      for (int sy = sy0; sy < sy1; ++sy) {
        for (int sx = sx0; sx < sx1; ++sx) {
          const Rgb c = pic.at(sx, sy);
          r += c.r;
          g += c.g;
          b += c.b;
          ++n;
        }
      }
      sheet.set(x0 + x, y0 + y,
                {static_cast<std::uint8_t>(r / n), static_cast<std::uint8_t>(g / n), static_cast<std::uint8_t>(b / n)});
    }
  }
}

// Distance between the baselines of wrapped label lines.
int line_height(int size) {
  return static_cast<int>(std::lround(1.3 * size));
}

}  // namespace

int sheet_cell_width(int columns, int picture_width) {
  const int want = static_cast<int>(std::lround(0.6 * picture_width));
  const int fit = 3600 / std::max(1, columns);
  return std::max(320, std::min({720, want, fit}));
}

int sheet_label_size(int cell_width) {
  return std::clamp(cell_width / 28, 12, 22);
}

std::vector<std::string> wrap_label(const std::string& label, int width, int size, int max_lines) {
  std::vector<std::string> lines;
  std::string rest = label;
  auto fits = [&](const std::string& s) { return RgbImage::text_width(s, size) <= width; };
  while (!rest.empty()) {
    if (fits(rest)) {
      lines.push_back(rest);
      break;
    }
    if (static_cast<int>(lines.size()) + 1 >= max_lines) {  // the last line: cut
      std::string cut = rest;
      while (cut.size() > 1 && !fits(cut + "...")) cut.pop_back();
      lines.push_back(cut + "...");
      break;
    }
    // The longest head that fits, ending at a break character if one fits.
    std::size_t n = 1;
    while (n < rest.size() && fits(rest.substr(0, n + 1))) ++n;
    std::size_t brk = std::string::npos;
    for (std::size_t k = n; k > 0; --k) {
      const char c = rest[k - 1];
      if (c == ' ' || c == '_' || c == ',' || c == '=') {
        brk = k;
        break;
      }
    }
    const std::size_t take = brk != std::string::npos ? brk : n;
    std::string head = rest.substr(0, take);
    if (!head.empty() && head.back() == ' ') head.pop_back();
    lines.push_back(head);
    rest = rest.substr(take);
    if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
  }
  return lines;
}

int write_contact_sheet(const fs::path& path, const SheetLayout& layout) {
  const int rows = std::max(1, layout.rows), cols = std::max(1, layout.columns);
  std::vector<Picture> pics(layout.cells.size());
  std::vector<bool> ok(layout.cells.size(), false);
  double aspect = 0.0;  // height / width of the tallest picture
  int widest = 0;
  for (std::size_t i = 0; i < layout.cells.size(); ++i) {
    ok[i] = read_png(layout.cells[i].image, pics[i]);
    if (ok[i]) {
      aspect = std::max(aspect, static_cast<double>(pics[i].h) / pics[i].w);
      widest = std::max(widest, pics[i].w);
    }
  }
  if (aspect <= 0.0) aspect = 0.75;
  const int cell_w = layout.cell_width > 0 ? std::max(64, layout.cell_width) : sheet_cell_width(cols, widest);
  const int cell_h = static_cast<int>(std::clamp(aspect, 0.3, 1.6) * cell_w);

  // Text sized to the thumbnails; labels wrap rather than lose their end.
  const int label_size = sheet_label_size(cell_w), header_size = label_size + 2, title_size = label_size + 6;
  std::vector<std::vector<std::string>> cell_lines(layout.cells.size());
  int label_lines = 1;
  for (std::size_t i = 0; i < layout.cells.size(); ++i) {
    cell_lines[i] = wrap_label(layout.cells[i].label, cell_w, label_size);
    label_lines = std::max(label_lines, static_cast<int>(cell_lines[i].size()));
  }
  int gutter = 0;
  for (const auto& r : layout.row_labels) {
    gutter = std::max(gutter, std::min(RgbImage::text_width(r, header_size), cell_w) + 16);
  }
  const int margin = 16, gap = 14, label_h = label_lines * line_height(label_size) + 6;
  const int title_h = line_height(title_size) + 12;
  const int subtitle_h = layout.row_heading.empty() && layout.column_heading.empty() ? 0 : line_height(header_size) + 4;
  const int header_h = layout.column_labels.empty() ? 0 : line_height(header_size) + 6;
  const int width = 2 * margin + gutter + cols * (cell_w + gap) - gap;
  const int height = 2 * margin + title_h + subtitle_h + header_h + rows * (label_h + cell_h + gap) - gap;
  RgbImage sheet(width, height);
  const Rgb black{0, 0, 0}, grey{150, 150, 150}, light{235, 235, 235}, dark{90, 90, 90};
  // Layout in top-down rows; the raster counts from the bottom.
  auto flip = [&](int y_top) { return height - 1 - y_top; };

  int y = margin;
  sheet.text(width / 2, flip(y + title_h / 2), wrap_label(layout.title, width - 2 * margin, title_size, 1)[0],
             title_size, black, 1, 1);
  y += title_h;
  if (subtitle_h > 0) {
    std::string sub;
    if (!layout.row_heading.empty()) sub.append("rows: ").append(layout.row_heading);
    if (!layout.column_heading.empty()) {
      if (!sub.empty()) sub.append("    ");
      sub.append("columns: ").append(layout.column_heading);
    }
    sheet.text(width / 2, flip(y + subtitle_h / 2), wrap_label(sub, width - 2 * margin, header_size, 1)[0], header_size,
               dark, 1, 1);
    y += subtitle_h;
  }
  const int x_cells = margin + gutter;
  if (header_h > 0) {
    for (int c = 0; c < cols && c < static_cast<int>(layout.column_labels.size()); ++c) {
      const int cx = x_cells + c * (cell_w + gap) + cell_w / 2;
      sheet.text(cx, flip(y + header_h / 2),
                 wrap_label(layout.column_labels[static_cast<std::size_t>(c)], cell_w, header_size, 1)[0], header_size,
                 black, 1, 1);
    }
    y += header_h;
  }
  int placed = 0;
  for (int r = 0; r < rows; ++r) {
    const int top = y + r * (label_h + cell_h + gap);
    if (gutter > 0 && r < static_cast<int>(layout.row_labels.size())) {
      sheet.text(margin, flip(top + label_h + cell_h / 2),
                 wrap_label(layout.row_labels[static_cast<std::size_t>(r)], gutter - 16, header_size, 1)[0],
                 header_size, black, 0, 1);
    }
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      const int left = x_cells + c * (cell_w + gap);
      const int box_top = top + label_h, box_bottom = box_top + cell_h;  // top-down, [top, bottom)
      if (i >= layout.cells.size()) continue;
      const SheetCell& cell = layout.cells[i];
      if (cell.label.empty() && cell.image.empty()) continue;  // no case in this cell
      const auto& lines = cell_lines[i];
      const int lh = line_height(label_size);
      const int first = top + (label_h - static_cast<int>(lines.size()) * lh) / 2 + lh / 2;
      for (std::size_t l = 0; l < lines.size(); ++l) {
        sheet.text(left + cell_w / 2, flip(first + static_cast<int>(l) * lh), lines[l], label_size, black, 1, 1);
      }
      if (ok[i]) {
        const Picture& p = pics[i];
        const double s = std::min({1.0, static_cast<double>(cell_w) / p.w, static_cast<double>(cell_h) / p.h});
        const int w = static_cast<int>(std::floor(p.w * s)), h = static_cast<int>(std::floor(p.h * s));
        const int px = left + (cell_w - w) / 2;
        const int py_top = box_top + (cell_h - h) / 2;
        place(sheet, p, px, flip(py_top + h - 1), s);
        ++placed;
      } else {
        sheet.fill_rect(left, flip(box_bottom - 1), left + cell_w, flip(box_top) + 1, light);
        sheet.text(left + cell_w / 2, flip(box_top + cell_h / 2), "no picture", label_size, dark, 1, 1);
      }
      sheet.frame_rect(left, flip(box_bottom - 1), left + cell_w, flip(box_top) + 1, grey);
    }
  }
  sheet.save_png(path);
  return placed;
}

}  // namespace pdsim
