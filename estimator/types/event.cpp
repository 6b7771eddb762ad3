#include "estimator/types/event.hpp"

#include <stdexcept>
#include <type_traits>
#include <utility>

namespace gf {
namespace ev {

namespace {

// The payload kinds, from Payload's alternatives (index 0 is "none").
template <std::size_t... I>
bool namesAlternative(const std::string& type, std::index_sequence<I...>) {
  return ((type == std::variant_alternative_t<I + 1, Payload>::kType) || ...);
}

}  // namespace

bool isTyped(const std::string& type) {
  return namesAlternative(type, std::make_index_sequence<std::variant_size_v<Payload> - 1>{});
}

}  // namespace ev

Event::Event(TimeNs t, std::string type, nlohmann::json detail)
    : t_ns(t), type(std::move(type)), detail(std::move(detail)) {
  if (ev::isTyped(this->type))
    throw std::logic_error("event '" + this->type + "' has a typed payload: make it with Event::of");
}

nlohmann::json Event::toJson() const {
  nlohmann::json j = detail.is_object() ? detail : nlohmann::json::object();
  std::visit(
      [&j](const auto& p) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(p)>, std::monostate>) j.update(nlohmann::json(p));
      },
      payload);
  j["t"] = toSec(t_ns);
  j["type"] = type;
  return j;
}

}  // namespace gf
