// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Base/derived relations between types held in std::shared_ptr, so that a
// port of type shared_ptr<Base> can read an entry holding shared_ptr<Derived>
// (and, checked with dynamic_pointer_cast, the reverse). Registered with
// BehaviorTreeFactory::registerPolymorphicCast<Derived, Base>(); shared by the
// factory, its trees and their blackboards.
#pragma once

#include <functional>
#include <memory>
#include <shared_mutex>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "behaviortree_cpp/utils/safe_any.hpp"

namespace BT {

class PolymorphicCastRegistry {
 public:
  /// Converts an Any holding one shared_ptr type into another; an empty Any
  /// when the object is not of the wanted type (a failed downcast).
  using CastFunction = std::function<Any(const Any&)>;

  /// Records that shared_ptr<Derived> converts to shared_ptr<Base> (upcast)
  /// and back (dynamic_pointer_cast). Thread-safe.
  template <typename Derived, typename Base>
  void registerCast() {
    static_assert(std::is_base_of_v<Base, Derived>, "Derived must derive from Base");
    static_assert(!std::is_same_v<Derived, Base>, "a type is not its own base");
    CastFunction up = [](const Any& from) {
      return Any(std::static_pointer_cast<Base>(from.cast<std::shared_ptr<Derived>>()));
    };
    CastFunction down = [](const Any& from) {
      auto base = from.cast<std::shared_ptr<Base>>();
      if (!base) {
        return Any(std::shared_ptr<Derived>());  // a null pointer stays null
      }
      if constexpr (std::is_polymorphic_v<Base>) {
        if (auto derived = std::dynamic_pointer_cast<Derived>(base)) {
          return Any(derived);
        }
      }
      return Any();
    };
    addCast(typeid(std::shared_ptr<Derived>), typeid(std::shared_ptr<Base>), std::move(up),
            std::move(down));
  }

  /// True when `from` reaches `to` through registered upcasts (transitively).
  [[nodiscard]] bool canUpcast(std::type_index from, std::type_index to) const;

  /// True when a value of type `from` may be read as `to`: an upcast, or a
  /// downcast that is checked when the value is read.
  [[nodiscard]] bool isConvertible(std::type_index from, std::type_index to) const;

  /// `value` converted to `to` by a chain of upcasts, or of checked
  /// downcasts; an empty Any when no chain exists or a downcast fails.
  [[nodiscard]] Any tryCast(const Any& value, std::type_index to) const;

  /// Forgets every relation.
  void clear();

 private:
  struct Edge {
    std::type_index target;
    CastFunction cast;
  };
  void addCast(std::type_index derived, std::type_index base, CastFunction up,
               CastFunction down);
  /// The types from `from` to `to` following `edges` (breadth first), empty if none.
  static std::vector<const Edge*> findPath(
      const std::unordered_map<std::type_index, std::vector<Edge>>& edges,
      std::type_index from, std::type_index to);

  mutable std::shared_mutex mutex_;
  std::unordered_map<std::type_index, std::vector<Edge>> upcasts_;    // derived -> bases
  std::unordered_map<std::type_index, std::vector<Edge>> downcasts_;  // base -> derived
};

}  // namespace BT
