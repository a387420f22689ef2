#pragma once
// Pictures without a display: an RGB raster with text drawn by FreeType
// (through VTK) and written by VTK's PNG writer.  Row 0 is the bottom, as
// in VTK images and in the physical frame.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pdsim {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Perceptually uniform colour map (viridis), t in [0, 1].
Rgb viridis(double t);
// Diverging map for signed data (blue - white - red), t in [-1, 1].
Rgb diverging(double t);

class RgbImage {
 public:
  RgbImage(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Rgb c);
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);  // [x0, x1) x [y0, y1)
  void frame_rect(int x0, int y0, int x1, int y1, Rgb c);
  // Text with its anchor: h = 0 left, 1 centre, 2 right; v = 0 bottom, 1 middle.
  void text(int x, int y, const std::string& s, int size, Rgb c, int h_align = 0, int v_align = 0);
  // Width in pixels of `s` drawn at `size` by text() (0 for an empty string).
  static int text_width(const std::string& s, int size);
  void save_png(const std::filesystem::path& path) const;  // atomically; throws OutputError

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

// A colour bar with min / mid / max labels at [x0, x1) x [y0, y1).
void draw_colour_bar(RgbImage& img, int x0, int y0, int x1, int y1, double vmin, double vmax, const std::string& label,
                     bool signed_map);

}  // namespace pdsim
