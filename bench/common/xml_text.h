// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Small builders for the XML text of benchmark trees. Attribute values are
// passed already escaped (e.g. "a &gt; 10").
#pragma once

#include <string>

namespace canopy_bench::xml {

/// A BTCPP_format 4 document whose main tree "Main" has `main_body`;
/// `more_trees` (other <BehaviorTree> elements) follow it.
std::string document(const std::string& main_body, const std::string& more_trees = {});

/// <BehaviorTree ID="id"> body </BehaviorTree>
std::string behaviorTree(const std::string& id, const std::string& body);

/// <tag attrs> children </tag>; attrs may be empty.
std::string element(const std::string& tag, const std::string& attrs,
                    const std::string& children);

/// `fragment` repeated `count` times, one per line.
std::string repeated(const std::string& fragment, int count);

}  // namespace canopy_bench::xml
