// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "behaviortree_cpp/utils/polymorphic_cast_registry.hpp"

#include <deque>
#include <mutex>
#include <unordered_set>

#include "types/numeric_safety.h"

namespace BT {

void PolymorphicCastRegistry::addCast(std::type_index derived, std::type_index base,
                                      CastFunction up, CastFunction down) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  auto& bases = upcasts_[derived];
  for (const Edge& edge : bases) {
    if (edge.target == base) {
      return;  // registered already
    }
  }
  bases.push_back({base, std::move(up)});
  downcasts_[base].push_back({derived, std::move(down)});
}

std::vector<const PolymorphicCastRegistry::Edge*> PolymorphicCastRegistry::findPath(
    const std::unordered_map<std::type_index, std::vector<Edge>>& edges,
    std::type_index from, std::type_index to) {
  // Breadth first: the graph is tiny and may have diamonds.
  std::unordered_map<std::type_index, std::pair<std::type_index, const Edge*>> came_from;
  std::deque<std::type_index> queue{from};
  std::unordered_set<std::type_index> seen{from};
  while (!queue.empty()) {
    const std::type_index current = queue.front();
    queue.pop_front();
    if (current == to) {
      std::vector<const Edge*> path;
      for (std::type_index at = to; at != from;) {
        const auto& [previous, edge] = came_from.at(at);
        path.insert(path.begin(), edge);
        at = previous;
      }
      return path;
    }
    auto it = edges.find(current);
    if (it == edges.end()) {
      continue;
    }
    for (const Edge& edge : it->second) {
      if (seen.insert(edge.target).second) {
        came_from.emplace(edge.target, std::make_pair(current, &edge));
        queue.push_back(edge.target);
      }
    }
  }
  return {};
}

bool PolymorphicCastRegistry::canUpcast(std::type_index from, std::type_index to) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return from != to && !findPath(upcasts_, from, to).empty();
}

bool PolymorphicCastRegistry::isConvertible(std::type_index from, std::type_index to) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  return from != to &&
         (!findPath(upcasts_, from, to).empty() || !findPath(downcasts_, from, to).empty());
}

Any PolymorphicCastRegistry::tryCast(const Any& value, std::type_index to) const {
  std::shared_lock<std::shared_mutex> lock(mutex_);
  const std::type_index from = value.type();
  auto path = findPath(upcasts_, from, to);
  if (path.empty()) {
    path = findPath(downcasts_, from, to);
  }
  if (path.empty()) {
    return {};
  }
  Any current = value;
  for (const Edge* edge : path) {
    current = edge->cast(current);
    if (current.empty()) {
      return {};  // a downcast found another derived type
    }
  }
  return current;
}

void PolymorphicCastRegistry::clear() {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  upcasts_.clear();
  downcasts_.clear();
}

namespace detail {

Any polymorphicCastImpl(const std::shared_ptr<PolymorphicCastRegistry>& registry,
                        const Any& value, const std::type_info& wanted) {
  if (!registry || value.empty()) {
    return {};
  }
  return registry->tryCast(value, wanted);
}

}  // namespace detail

}  // namespace BT
