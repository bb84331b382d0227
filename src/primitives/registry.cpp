#include "builtin.hpp"

namespace deixis::primitives {

const std::vector<const Primitive*>& registry() {
  static const Approach approach;
  static const Pass pass_left(true), pass_right(false);
  static const GoBetween go_between;
  static const Face face;
  // Add new primitives here (one line each).
  static const std::vector<const Primitive*> all{&approach, &pass_left, &pass_right, &go_between, &face};
  return all;
}

const Primitive* find(std::string_view name) {
  for (const auto* p : registry())
    if (p->name() == name) return p;
  return nullptr;
}

}  // namespace deixis::primitives
