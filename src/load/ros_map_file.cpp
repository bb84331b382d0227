#include "deixis/load/ros_map_file.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "yaml_reader.hpp"

namespace deixis::load {

using namespace detail;

mapimport::RosMapSpec read_ros_map_yaml(const std::string& path) {
  Ctx ctx(path);
  mapimport::RosMapSpec spec;
  spec.yaml_file = path;
  if (auto root = parse_file(ctx, path)) {
    MapReader m(ctx, *root, "$");
    if (auto image = string_field(m, "image", true)) {
      const std::filesystem::path p(*image);
      spec.image = p.is_absolute() ? p.string() : (std::filesystem::path(path).parent_path() / p).string();
    }
    if (auto r = number_field(m, "resolution", true)) {
      if (*r > 0) spec.resolution = *r;
      else ctx.error(*m.get("resolution", false), "$.resolution", fmt::format("resolution must be > 0 m per pixel, got {}", *r));
    }
    if (auto o = m.get("origin", true)) {
      if (!o->IsSequence() || o->size() != 3) {
        ctx.error(*o, "$.origin", fmt::format("expected the pose [x, y, yaw] of the lower-left pixel, got {}", describe_type(*o)));
      } else {
        auto x = read_number(ctx, (*o)[0], "$.origin[0]");
        auto y = read_number(ctx, (*o)[1], "$.origin[1]");
        auto yaw = read_number(ctx, (*o)[2], "$.origin[2]");
        if (x && y) spec.origin = {*x, *y};
        if (yaw) spec.yaw = *yaw;
      }
    }
    if (auto n = m.get("negate", true)) {
      // map_server writes 0 or 1; true and false mean the same.
      if (n->IsScalar() && (n->Scalar() == "true" || n->Scalar() == "false")) spec.negate = n->Scalar() == "true";
      else if (auto v = read_int(ctx, *n, "$.negate")) {
        if (*v == 0 || *v == 1) spec.negate = *v == 1;
        else ctx.error(*n, "$.negate", fmt::format("negate must be 0 or 1, got {}", *v));
      }
    }
    auto thresh = [&](const char* key, double& out) {
      if (auto t = number_field(m, key, true)) {
        if (*t >= 0 && *t <= 1) out = *t;
        else ctx.error(*m.get(key, false), m.child(key), fmt::format("{} must be in [0, 1], got {}", key, *t));
      }
    };
    thresh("occupied_thresh", spec.occupied_thresh);
    thresh("free_thresh", spec.free_thresh);
    if (spec.free_thresh > spec.occupied_thresh && m.has("free_thresh"))
      ctx.error(*m.get("free_thresh", false), "$.free_thresh",
                fmt::format("free_thresh {} is above occupied_thresh {}", spec.free_thresh, spec.occupied_thresh));
    if (auto mode = string_field(m, "mode", false)) {
      if (*mode == "trinary" || *mode == "scale" || *mode == "raw") spec.mode = *mode;
      else ctx.error(*m.get("mode", false), "$.mode", fmt::format("mode must be trinary, scale or raw, got '{}'", *mode));
    }
    m.finish();
  }
  if (ctx.failed()) throw InputError(ctx.diagnostics());
  return spec;
}

}  // namespace deixis::load

namespace deixis::load {

std::string ros_map_yaml_text(const std::string& image, double resolution_m, geo::Vec2 origin_m) {
  return fmt::format("image: {}\nresolution: {:.10g}\norigin: [{:.10g}, {:.10g}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
                     "free_thresh: 0.196\nmode: trinary\n",
                     image, resolution_m, origin_m.x(), origin_m.y());
}

}  // namespace deixis::load
