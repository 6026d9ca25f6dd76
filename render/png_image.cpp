#include "render/png_image.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace herbert::render {

void RgbImage::set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  if (x < 0 || y < 0 || x >= width_px || y >= height_px) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width_px + x) * 3;
  rgb[i] = r;
  rgb[i + 1] = g;
  rgb[i + 2] = b;
}

void RgbImage::paste(const RgbImage& other, int x, int y) {
  for (int row = 0; row < other.height_px; ++row)
    for (int col = 0; col < other.width_px; ++col) {
      const std::size_t i = (static_cast<std::size_t>(row) * other.width_px + col) * 3;
      set(x + col, y + row, other.rgb[i], other.rgb[i + 1], other.rgb[i + 2]);
    }
}

void writePng(const RgbImage& image, const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot start a PNG");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": cannot write the PNG");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width_px), static_cast<png_uint_32>(image.height_px), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < image.height_px; ++row)
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(row) * image.width_px * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

}  // namespace herbert::render
