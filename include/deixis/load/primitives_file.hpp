#pragma once
// catalog/primitives.yaml -> primitives::Catalog (format: docs/primitives.md).
#include <optional>
#include <string>

#include "deixis/common/diagnostic.hpp"
#include "deixis/primitives/catalog.hpp"

namespace deixis::load {

struct CatalogCheck {
  std::optional<primitives::Catalog> catalog;
  Diagnostics problems;
};

CatalogCheck check_primitive_catalog_file(const std::string& path);
CatalogCheck check_primitive_catalog_text(const std::string& text, const std::string& display_name);
primitives::Catalog load_primitive_catalog(const std::string& path);  // throws InputError

}  // namespace deixis::load
