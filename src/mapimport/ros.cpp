// ROS map_server occupancy grids: http://wiki.ros.org/map_server (the YAML is read by src/load).
#include <png.h>

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "deixis/mapimport/import.hpp"
#include "text.hpp"

namespace deixis::mapimport {
namespace {

GrayImage read_pgm(const std::string& path, const std::string& s) {
  size_t i = 2;
  int line = 1;
  auto skip = [&] {
    while (i < s.size()) {
      if (s[i] == '#') {
        while (i < s.size() && s[i] != '\n') ++i;
      } else if (std::isspace(static_cast<unsigned char>(s[i]))) {
        if (s[i] == '\n') ++line;
        ++i;
      } else break;
    }
  };
  auto number = [&](const char* what) {
    skip();
    const auto [ln, col] = line_col(s, i);
    long v = 0;
    size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && i - start < 9) v = v * 10 + (s[i++] - '0');
    if (i == start) fail(path, ln, col, fmt::format("the PGM header needs the {} here", what));
    return std::pair<long, std::pair<int, int>>(v, {ln, col});
  };
  const bool ascii = s[1] == '2';
  const auto [w, wpos] = number("width");
  const auto [h, hpos] = number("height");
  const auto [maxval, mpos] = number("maximum value");
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000 || w * h > (1l << 28))
    fail(path, wpos.first, wpos.second, fmt::format("image size {} x {} is out of range", w, h));
  if (maxval <= 0 || maxval > 65535) fail(path, mpos.first, mpos.second, "the maximum value must be in 1..65535");
  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.pixels.resize(static_cast<size_t>(w * h));
  const long top = maxval;  // a copy: clang 14 cannot capture a structured binding
  auto scale = [top](long v) { return static_cast<std::uint8_t>(top == 255 ? v : (v * 255 + top / 2) / top); };
  if (ascii) {
    for (auto& p : img.pixels) {
      const auto [v, pos] = number("next pixel value");
      if (v > maxval) fail(path, pos.first, pos.second, fmt::format("pixel value {} is above the maximum {}", v, maxval));
      p = scale(v);
    }
    return img;
  }
  ++i;  // one whitespace character ends the header
  const size_t bytes = static_cast<size_t>(w * h) * (maxval > 255 ? 2 : 1);
  if (s.size() - std::min(i, s.size()) < bytes)
    fail(path, 0, 0, fmt::format("the PGM data is truncated: {} x {} pixels need {} bytes, found {}", w, h, bytes,
                                 s.size() - std::min(i, s.size())));
  for (size_t k = 0; k < img.pixels.size(); ++k) {
    const long v = maxval > 255 ? (static_cast<unsigned char>(s[i + 2 * k]) << 8) | static_cast<unsigned char>(s[i + 2 * k + 1])
                                : static_cast<unsigned char>(s[i + k]);
    if (v > maxval) fail(path, 0, 0, fmt::format("pixel {} has value {}, above the maximum {}", k, v, maxval));
    img.pixels[k] = scale(v);
  }
  return img;
}

GrayImage read_png(const std::string& path, const std::string& s) {
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&im, s.data(), s.size()))
    fail(path, 0, 0, fmt::format("not a readable PNG: {}", im.message));
  if (im.width == 0 || im.height == 0 || im.width > 100000 || im.height > 100000 ||
      static_cast<size_t>(im.width) * im.height > (1u << 28)) {
    png_image_free(&im);
    fail(path, 0, 0, fmt::format("image size {} x {} is out of range", im.width, im.height));
  }
  im.format = PNG_FORMAT_RGB;  // map_server averages the colour channels; alpha is not read
  std::vector<std::uint8_t> rgb(PNG_IMAGE_SIZE(im));
  if (!png_image_finish_read(&im, nullptr, rgb.data(), 0, nullptr))
    fail(path, 0, 0, fmt::format("cannot decode the PNG: {}", im.message));
  GrayImage img;
  img.width = static_cast<int>(im.width);
  img.height = static_cast<int>(im.height);
  img.pixels.resize(static_cast<size_t>(img.width) * img.height);
  for (size_t k = 0; k < img.pixels.size(); ++k)
    img.pixels[k] = static_cast<std::uint8_t>((rgb[3 * k] + rgb[3 * k + 1] + rgb[3 * k + 2]) / 3);
  return img;
}

}  // namespace

GrayImage read_image(const std::string& path) { return decode_image(path, read_bytes(path)); }

GrayImage decode_image(const std::string& path, const std::string& s) {
  if (s.size() >= 2 && s[0] == 'P' && (s[1] == '5' || s[1] == '2')) return read_pgm(path, s);
  if (s.size() >= 8 && std::memcmp(s.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return read_png(path, s);
  fail(path, 1, 1, "not a PGM (P5 or P2) or PNG image");
}

Grid ros_grid(const RosMapSpec& spec, const GrayImage& img) {
  Grid g;
  g.width = img.width;
  g.height = img.height;
  g.cell_size = spec.resolution;
  g.origin = spec.origin;
  g.yaw = spec.yaw;
  g.blocked.assign(img.pixels.size(), 0);
  for (int row = 0; row < img.height; ++row)
    for (int c = 0; c < img.width; ++c) {
      const int v = img.pixels[static_cast<size_t>(row) * img.width + c];
      double p;
      if (spec.mode == "raw") p = v <= 100 ? v / 100.0 : -1;  // > 100: unknown
      else p = spec.negate ? v / 255.0 : (255 - v) / 255.0;
      const bool free = p >= 0 && p < spec.free_thresh;  // occupied (> occupied_thresh) and unknown both block
      // Image rows run down; the origin is the lower-left pixel, so grid rows run up.
      g.set(c, img.height - 1 - row, !free);
    }
  return g;
}

Imported import_ros(const RosMapSpec& spec, const RosOptions& opt) {
  const GrayImage img = read_image(spec.image);
  Grid g = ros_grid(spec, img);
  long free0 = 0;
  for (auto b : g.blocked) free0 += b == 0;
  const long specks = remove_specks(g, opt.min_speck_area_m2);
  const long closed = close_gaps(g, opt.close_gaps_m);
  Imported im = grid_environment(g, spec.yaml_file);
  std::vector<std::string> head = {
      fmt::format("Imported from the ROS map {} (image {}, {} x {} pixels, {} m per pixel, origin ({}, {}) yaw {} "
                  "rad at the lower-left pixel).",
                  spec.yaml_file, spec.image, img.width, img.height, spec.resolution, spec.origin.x(),
                  spec.origin.y(), spec.yaw),
      fmt::format("Occupancy p = {} ({} mode); p > {} occupied, p < {} free, between: unknown, treated as blocked; {} "
                  "free cells.",
                  spec.mode == "raw" ? "value / 100" : (spec.negate ? "value / 255" : "(255 - value) / 255"),
                  spec.mode, spec.occupied_thresh, spec.free_thresh, free0)};
  if (opt.min_speck_area_m2 > 0)
    head.push_back(fmt::format("Specks: blocked regions under {} m^2 made free ({} cells).", opt.min_speck_area_m2, specks));
  if (opt.close_gaps_m > 0)
    head.push_back(fmt::format("Gaps: closing with a square of half-width floor({} m / 2 / cell) cells ({} cells changed).",
                               opt.close_gaps_m, closed));
  im.notes.insert(im.notes.begin(), head.begin(), head.end());
  return im;
}

}  // namespace deixis::mapimport
