#include "pdsim/output/raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/util/format.hpp"
#include "vtk_quiet.hpp"

namespace pdsim {

namespace {

// Samples of matplotlib's viridis at t = 0, 1/8, ..., 1.
constexpr std::array<std::array<double, 3>, 9> kViridis{{{0.267, 0.005, 0.329},
                                                         {0.283, 0.141, 0.458},
                                                         {0.254, 0.265, 0.530},
                                                         {0.207, 0.372, 0.553},
                                                         {0.164, 0.471, 0.558},
                                                         {0.128, 0.567, 0.551},
                                                         {0.135, 0.659, 0.518},
                                                         {0.267, 0.749, 0.441},
                                                         {0.993, 0.906, 0.144}}};

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
}

}  // namespace

Rgb viridis(double t) {
  if (!std::isfinite(t)) return {200, 200, 200};
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const double f = t - i;
  const auto& a = kViridis[i];
  const auto& b = kViridis[i + 1];
  return {to_byte(a[0] + f * (b[0] - a[0])), to_byte(a[1] + f * (b[1] - a[1])), to_byte(a[2] + f * (b[2] - a[2]))};
}

Rgb diverging(double t) {
  if (!std::isfinite(t)) return {200, 200, 200};
  t = std::clamp(t, -1.0, 1.0);
  if (t < 0) return {to_byte(1.0 + 0.8 * t), to_byte(1.0 + 0.7 * t), 255};
  return {255, to_byte(1.0 - 0.7 * t), to_byte(1.0 - 0.8 * t)};
}

RgbImage::RgbImage(int width, int height, Rgb bg)
    : w_(width), h_(height), px_(static_cast<std::size_t>(width) * height * 3) {
  for (std::size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = bg.r;
    px_[i + 1] = bg.g;
    px_[i + 2] = bg.b;
  }
}

void RgbImage::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * w_ + x) * 3;
  px_[i] = c.r;
  px_[i + 1] = c.g;
  px_[i + 2] = c.b;
}

void RgbImage::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(h_, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) set(x, y, c);
  }
}

void RgbImage::frame_rect(int x0, int y0, int x1, int y1, Rgb c) {
  fill_rect(x0, y0, x1, y0 + 1, c);
  fill_rect(x0, y1 - 1, x1, y1, c);
  fill_rect(x0, y0, x0 + 1, y1, c);
  fill_rect(x1 - 1, y0, x1, y1, c);
}

namespace {
void set_font(vtkTextProperty* prop, int size, Rgb c) {
  prop->SetFontSize(size);
  prop->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
  prop->SetBackgroundOpacity(0.0);
  prop->SetFontFamilyToArial();
}
}  // namespace

int RgbImage::text_width(const std::string& s, int size) {
  if (s.empty()) return 0;
  vtkNew<vtkTextProperty> prop;
  set_font(prop, size, {0, 0, 0});
  int bbox[4] = {0, 0, 0, 0};
  if (!vtkFreeTypeTools::GetInstance()->GetBoundingBox(prop, vtkStdString(s), 72, bbox)) {
    return static_cast<int>(0.6 * size * static_cast<double>(s.size()));
  }
  return bbox[1] - bbox[0] + 1;
}

void RgbImage::text(int x, int y, const std::string& s, int size, Rgb c, int h_align, int v_align) {
  if (s.empty()) return;
  vtkNew<vtkTextProperty> prop;
  set_font(prop, size, c);
  vtkNew<vtkImageData> glyphs;
  int dims[2] = {0, 0};
  if (!vtkFreeTypeTools::GetInstance()->RenderString(prop, vtkStdString(s), 72, glyphs, dims)) return;
  int ext[6];
  glyphs->GetExtent(ext);
  const int gw = ext[1] - ext[0] + 1, gh = ext[3] - ext[2] + 1;
  const int tw = dims[0], th = dims[1];
  const int ox = x - (h_align == 1 ? tw / 2 : h_align == 2 ? tw : 0);
  const int oy = y - (v_align == 1 ? th / 2 : 0);
  const int nc = glyphs->GetNumberOfScalarComponents();
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      const auto* p = static_cast<unsigned char*>(glyphs->GetScalarPointer(ext[0] + gx, ext[2] + gy, 0));
      const double alpha = nc == 4 ? p[3] / 255.0 : 1.0;
      if (alpha <= 0.0) continue;
      const int X = ox + gx, Y = oy + gy;
      if (X < 0 || Y < 0 || X >= w_ || Y >= h_) continue;
      const std::size_t i = (static_cast<std::size_t>(Y) * w_ + X) * 3;
      px_[i] = static_cast<std::uint8_t>(px_[i] * (1 - alpha) + p[0] * alpha);
      px_[i + 1] = static_cast<std::uint8_t>(px_[i + 1] * (1 - alpha) + p[1] * alpha);
      px_[i + 2] = static_cast<std::uint8_t>(px_[i + 2] * (1 - alpha) + p[2] * alpha);
    }
  }
}

void RgbImage::save_png(const std::filesystem::path& path) const {
  vtkNew<vtkImageData> img;
  img->SetDimensions(w_, h_, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(px_.begin(), px_.end(), static_cast<unsigned char*>(img->GetScalarPointer()));
  write_atomic_with(path, [&](const std::filesystem::path& tmp) {
    const QuietVtk quiet;
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(img);
    writer->SetFileName(tmp.c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(tmp)) {
      throw OutputError("VTK could not write " + path.string() + ": " + vtk_write_error(writer->GetErrorCode()));
    }
  });
}

void draw_colour_bar(RgbImage& img, int x0, int y0, int x1, int y1, double vmin, double vmax, const std::string& label,
                     bool signed_map) {
  for (int y = y0; y < y1; ++y) {
    const double t = y1 - 1 > y0 ? static_cast<double>(y - y0) / (y1 - 1 - y0) : 0.0;
    const Rgb c = signed_map ? diverging(2.0 * t - 1.0) : viridis(t);
    img.fill_rect(x0, y, x1, y + 1, c);
  }
  img.frame_rect(x0, y0, x1, y1, {0, 0, 0});
  const Rgb black{0, 0, 0};
  const int tx = x1 + 6;
  img.text(tx, y0, format_sig(vmin, 3), 14, black, 0, 1);
  img.text(tx, (y0 + y1) / 2, format_sig(0.5 * (vmin + vmax), 3), 14, black, 0, 1);
  img.text(tx, y1 - 1, format_sig(vmax, 3), 14, black, 0, 1);
  img.text((x0 + x1) / 2, y1 + 8, label, 14, black, 1, 0);
}

}  // namespace pdsim
