// Simple truth values (strength, confidence), as OpenCog's SimpleTruthValue.
#pragma once

namespace atomplan::atomspace {

struct TruthValue {
  double strength = 1.0;
  double confidence = 0.0;

  // OpenCog's DEFAULT_TV is (stv 1 0); it is not printed.
  static constexpr TruthValue default_tv() { return {1.0, 0.0}; }
  static constexpr TruthValue true_tv() { return {1.0, 1.0}; }
  static constexpr TruthValue false_tv() { return {0.0, 1.0}; }
  bool is_default() const { return strength == 1.0 && confidence == 0.0; }
  friend bool operator==(const TruthValue&, const TruthValue&) = default;
};

}  // namespace atomplan::atomspace
