// Reading nested fields of results.json-like objects that may lack them (a run that stopped
// early, an older file): a pointer or nothing, a number or NaN.
#pragma once

#include <cmath>
#include <initializer_list>

#include <nlohmann/json.hpp>

namespace gf {

/// j[k0][k1]..., or nullptr when a level is not an object or lacks the key.
inline const nlohmann::json* jsonAt(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  const nlohmann::json* p = &j;
  for (const char* k : keys) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

/// The number at p, NaN when p is null or not a number.
inline double jsonNumber(const nlohmann::json* p) { return p && p->is_number() ? p->get<double>() : std::nan(""); }

}  // namespace gf
