#pragma once
// The built-in primitives (one .cpp each).
#include "deixis/primitives/primitive.hpp"

namespace deixis::primitives {

class Approach final : public Primitive {
 public:
  std::string_view name() const override;
  std::string_view description() const override;
  std::vector<std::string> keys() const override;
  Guidance guide(const Params& p, const Percept& in, Memory& mem) const override;
  // It stops at its stop distance from the landmark (the range estimate's error and braking within the margin).
  double end_radius(const Params& p, double) const override { return p.stop_distance + kReachMargin; }
};

class Pass final : public Primitive {
 public:
  explicit Pass(bool left) : left_(left) {}
  std::string_view name() const override;
  std::string_view description() const override;
  std::vector<std::string> keys() const override;
  Guidance guide(const Params& p, const Percept& in, Memory& mem) const override;

 private:
  bool left_;
};

class GoBetween final : public Primitive {
 public:
  std::string_view name() const override;
  std::string_view description() const override;
  int landmark_count() const override { return 2; }
  std::vector<std::string> keys() const override;
  Guidance guide(const Params& p, const Percept& in, Memory& mem) const override;
};

class Face final : public Primitive {
 public:
  std::string_view name() const override;
  std::string_view description() const override;
  bool moves() const override { return false; }
  std::vector<std::string> keys() const override;
  Guidance guide(const Params& p, const Percept& in, Memory& mem) const override;
};

}  // namespace deixis::primitives
