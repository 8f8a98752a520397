// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Walking a tree: visitors, printing, status snapshots, version.
#include "behaviortree_cpp/behavior_tree.h"

#include <type_traits>

#include "tree/require_root.h"

namespace BT {

namespace {
template <typename NodePtr, typename Visitor>
void visit(NodePtr node, const Visitor& visitor) {
  if (node == nullptr) {
    throw LogicError("One of the children of a DecoratorNode or ControlNode is nullptr");
  }
  visitor(node);
  if (auto control = dynamic_cast<const ControlNode*>(node)) {
    for (const auto& child : control->children()) {
      visit(static_cast<NodePtr>(child), visitor);
    }
  } else if (auto decorator = dynamic_cast<const DecoratorNode*>(node)) {
    // As in 4.x (06 §2): the const walk refuses a decorator without a child,
    // the other one (status snapshots, loggers) skips it.
    constexpr bool kConstWalk = std::is_const_v<std::remove_pointer_t<NodePtr>>;
    if (kConstWalk || decorator->child() != nullptr) {
      visit(const_cast<NodePtr>(decorator->child()), visitor);
    }
  }
}
}  // namespace

// A null root is not a null child: an empty tree (or one not yet created)
// is what the loggers and Tree::applyVisitor are then given.
void detail::requireRoot(const TreeNode* root_node) {
  if (root_node == nullptr) {
    throw LogicError("The tree has no root node: it is empty (default-constructed or moved from)");
  }
}

void applyRecursiveVisitor(const TreeNode* root_node,
                           const std::function<void(const TreeNode*)>& visitor) {
  detail::requireRoot(root_node);
  visit(root_node, visitor);
}

void applyRecursiveVisitor(TreeNode* root_node, const std::function<void(TreeNode*)>& visitor) {
  detail::requireRoot(root_node);
  visit(root_node, visitor);
}

void printTreeRecursively(const TreeNode* root_node, std::ostream& stream) {
  std::function<void(unsigned, const TreeNode*)> recursive_step;
  recursive_step = [&](unsigned indent, const TreeNode* node) {
    for (unsigned i = 0; i < indent; i++) {
      stream << "   ";
    }
    if (node == nullptr) {
      stream << "!nullptr!" << std::endl;
      return;
    }
    stream << node->name() << std::endl;
    indent++;
    if (auto control = dynamic_cast<const ControlNode*>(node)) {
      for (const auto& child : control->children()) {
        recursive_step(indent, child);
      }
    } else if (auto decorator = dynamic_cast<const DecoratorNode*>(node)) {
      recursive_step(indent, decorator->child());
    }
  };
  stream << "----------------" << std::endl;
  recursive_step(0, root_node);
  stream << "----------------" << std::endl;
}

void buildSerializedStatusSnapshot(TreeNode* root_node,
                                   SerializedTreeStatus& serialized_buffer) {
  serialized_buffer.clear();
  applyRecursiveVisitor(root_node, [&serialized_buffer](const TreeNode* node) {
    serialized_buffer.push_back(
        std::make_pair(node->UID(), static_cast<uint8_t>(node->status())));
  });
}

int LibraryVersionNumber() { return 41000; }

const char* LibraryVersionString() { return "4.10.0"; }

}  // namespace BT
