#pragma once
// Stable hashing for task identities, seeds and file fingerprints.
// XXH3-64: identical on every platform and build, unlike std::hash.
#include <cstdint>
#include <string>
#include <string_view>

namespace deixis {

std::uint64_t stable_hash(std::string_view bytes, std::uint64_t seed = 0);
std::string hex64(std::uint64_t v);  // 16 lowercase hex digits

// Incremental hash of a sequence of fields; each field is length-prefixed so
// ("ab","c") and ("a","bc") differ.
class StableHasher {
 public:
  explicit StableHasher(std::uint64_t seed = 0);
  ~StableHasher();
  StableHasher(const StableHasher&) = delete;
  StableHasher& operator=(const StableHasher&) = delete;
  StableHasher& add(std::string_view field);
  StableHasher& add(std::uint64_t v);
  StableHasher& add(double v);  // by bit pattern, -0.0 folded into 0.0
  std::uint64_t digest() const;

 private:
  void* state_;
};

// Hash of a file's bytes; throws std::runtime_error if it cannot be read.
std::string file_hash_hex(const std::string& path);

}  // namespace deixis
