#include "deixis/load/primitives_file.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "yaml_reader.hpp"

namespace deixis::load {

using namespace detail;

namespace {

CatalogCheck finish(Ctx& ctx, std::optional<YAML::Node> root) {
  CatalogCheck out;
  if (!root) {
    out.problems = ctx.diagnostics();
    return out;
  }
  primitives::Catalog cat;
  MapReader m(ctx, *root, "$");
  if (auto prims = m.get("primitives", true)) {
    MapReader pm(ctx, *prims, "$.primitives");
    for (const auto& [name, body] : pm.entries()) {
      pm.get(name, false);
      const std::string path = "$.primitives." + name;
      const auto* impl = primitives::find(name);
      if (!impl) {
        std::string known;
        for (const auto* p : primitives::registry()) known += (known.empty() ? "" : ", ") + std::string(p->name());
        ctx.error(body.IsNull() ? *prims : body, path,
                  fmt::format("no primitive named '{}' is implemented (known: {})", name, known));
        continue;
      }
      primitives::Entry e{impl, {}};
      if (!body.IsNull()) {
        MapReader b(ctx, body, path);
        const auto keys = impl->keys();
        for (const auto& [key, v] : b.entries()) {
          if (std::find(keys.begin(), keys.end(), key) == keys.end()) continue;  // finish() reports it
          b.get(key, false);
          if (auto num = read_number(ctx, v, path + "." + key)) {
            std::string err;
            if (!primitives::set_key(e.params, key, *num, &err)) ctx.error(v, path + "." + key, err);
          }
        }
        auto allowed = keys;
        allowed.push_back("description");
        b.finish(allowed);
      }
      cat.primitives[name] = e;
    }
  }
  if (auto sets = m.get("sets", true)) {
    MapReader sm(ctx, *sets, "$.sets");
    for (const auto& [name, body] : sm.entries()) {
      sm.get(name, false);
      const std::string path = "$.sets." + name;
      auto list = read_string_list(ctx, body, path);
      if (!list) continue;
      if (list->empty()) ctx.error(body, path, "a primitive set needs at least one primitive");
      for (size_t i = 0; i < list->size(); ++i)
        if (!cat.find((*list)[i]))
          ctx.error(body[i], fmt::format("{}[{}]", path, i),
                    fmt::format("set '{}' names '{}', which is not under primitives:", name, (*list)[i]));
      cat.sets[name] = *list;
    }
  }
  m.finish({"description"});
  if (!ctx.failed()) out.catalog = std::move(cat);
  out.problems = ctx.diagnostics();
  return out;
}

}  // namespace

CatalogCheck check_primitive_catalog_text(const std::string& text, const std::string& display_name) {
  Ctx ctx(display_name);
  auto root = parse_text(ctx, text);
  return finish(ctx, root);
}

CatalogCheck check_primitive_catalog_file(const std::string& path) {
  Ctx ctx(path);
  auto root = parse_file(ctx, path);
  return finish(ctx, root);
}

primitives::Catalog load_primitive_catalog(const std::string& path) {
  auto c = check_primitive_catalog_file(path);
  if (!c.catalog) throw InputError(std::move(c.problems));
  return std::move(*c.catalog);
}

}  // namespace deixis::load
