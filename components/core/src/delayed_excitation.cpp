#include <sstream>
#include <stdexcept>

#include "mvip/core/stator_excitation.hpp"

namespace mvip::core {

DelayedExcitation::DelayedExcitation(std::unique_ptr<StatorExcitation> inner, double onset_s)
    : inner_(std::move(inner)), onset_(onset_s) {
  if (!inner_) throw std::invalid_argument("DelayedExcitation: no excitation to delay");
  if (!(onset_s >= 0.0)) throw std::invalid_argument("onset_s must be >= 0");
}

StatorMotion DelayedExcitation::motion(double t) const {
  if (t < onset_) return {};
  return inner_->motion(t - onset_);
}

std::string DelayedExcitation::describe() const {
  std::ostringstream o;
  o << inner_->describe() << '@' << onset_;
  return o.str();
}

}  // namespace mvip::core
