#include "deixis/common/hash.hpp"

#include <xxhash.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/files.hpp"

namespace deixis {

std::uint64_t stable_hash(std::string_view bytes, std::uint64_t seed) {
  return XXH3_64bits_withSeed(bytes.data(), bytes.size(), seed);
}

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

StableHasher::StableHasher(std::uint64_t seed) : state_(XXH3_createState()) {
  XXH3_64bits_reset_withSeed(static_cast<XXH3_state_t*>(state_), seed);
}
StableHasher::~StableHasher() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

StableHasher& StableHasher::add(std::string_view field) {
  add(static_cast<std::uint64_t>(field.size()));
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), field.data(), field.size());
  return *this;
}

StableHasher& StableHasher::add(std::uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));  // little-endian always
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), b, 8);
  return *this;
}

StableHasher& StableHasher::add(double v) {
  if (v == 0.0) v = 0.0;
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  return add(bits);
}

std::uint64_t StableHasher::digest() const {
  return XXH3_64bits_digest(static_cast<XXH3_state_t*>(state_));
}

std::string file_hash_hex(const std::string& path) {
  if (const auto why = not_a_regular_file(path); !why.empty()) throw std::runtime_error(fmt::format("{}: {}", path, why));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read file", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return hex64(stable_hash(ss.str()));
}

}  // namespace deixis
