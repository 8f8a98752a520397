// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// TreeNode: the abstract base of every node, its configuration, its ports.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "behaviortree_cpp/basic_types.h"
#include "behaviortree_cpp/blackboard.h"
#include "behaviortree_cpp/compat/old_names.h"
#include "behaviortree_cpp/exceptions.h"
#include "behaviortree_cpp/scripting/script_parser.hpp"
#include "behaviortree_cpp/utils/signal.h"
#include "behaviortree_cpp/utils/wakeup_signal.hpp"

// The port accessors' fast paths are inlined into the user's tick(), where
// the port name is usually a literal: the compiler then knows its length and
// bytes, and the slot search becomes a few compares.
#if defined(__GNUC__) || defined(__clang__)
#define CANOPY_PORT_INLINE inline __attribute__((always_inline))
#else
#define CANOPY_PORT_INLINE inline
#endif

namespace BT {

/// Port name -> raw text from the XML (a literal or a "{key}" pointer).
using PortsRemapping = std::unordered_map<std::string, std::string>;
/// XML attributes that are neither ports nor reserved names (e.g. `_description`).
using NonPortAttributes = std::unordered_map<std::string, std::string>;

enum class PreCond { FAILURE_IF = 0, SUCCESS_IF, SKIP_IF, WHILE_TRUE, COUNT_ };
enum class PostCond { ON_HALTED = 0, ON_FAILURE, ON_SUCCESS, ALWAYS, COUNT_ };

/// Attribute names of the pre-conditions, in enum order.
inline const std::array<std::string, 4> PreCondNames = {"_failureIf", "_successIf",
                                                        "_skipIf", "_while"};
/// Attribute names of the post-conditions, in enum order.
inline const std::array<std::string, 4> PostCondNames = {"_onHalted", "_onFailure",
                                                         "_onSuccess", "_post"};

template <>
std::string toStr<PreCond>(const PreCond& cond);
template <>
std::string toStr<PostCond>(const PostCond& cond);

using ScriptingEnumsRegistry = std::unordered_map<std::string, int>;

/// Type, ID, ports and metadata of a registered node type.
struct TreeNodeManifest {
  NodeType type;
  std::string registration_ID;
  PortsList ports;
  KeyValueVector metadata;
};

/// Everything a node is constructed with.
struct NodeConfig {
  NodeConfig() {}

  /// Blackboard of the (sub)tree the node belongs to.
  Blackboard::Ptr blackboard;
  /// Name -> value table used by scripts and by enum ports.
  std::shared_ptr<ScriptingEnumsRegistry> enums;
  /// Input (and in/out) ports: port name -> literal or "{key}".
  PortsRemapping input_ports;
  /// Output (and in/out) ports.
  PortsRemapping output_ports;
  NonPortAttributes other_attributes;
  /// Manifest of the node type (null for nodes built by hand).
  const TreeNodeManifest* manifest = nullptr;
  /// Unique inside the tree (0 when built by hand).
  uint16_t uid = 0;
  /// Full path, e.g. "Sequence::1" or "sub::3/MyAction".
  std::string path;
  std::map<PreCond, std::string> pre_conditions;
  std::map<PostCond, std::string> post_conditions;
};

class TreeNode;

/// Whether T has the constructor the factory calls with a NodeConfig
/// (name, config, extra arguments...) (4.x API).
template <typename T, typename... ExtraArgs>
constexpr bool hasNodeFullCtor() {
  return std::is_constructible_v<T, const std::string&, const NodeConfig&, ExtraArgs...>;
}

/// Whether T can be built from its name (and extra arguments) alone, a node
/// without ports (4.x API).
template <typename T, typename... ExtraArgs>
constexpr bool hasNodeNameCtor() {
  return std::is_constructible_v<T, const std::string&, ExtraArgs...>;
}

namespace detail {
/// Selects the constructor the factory uses for a built-in node that 4.x
/// builds from a name only. The node receives its config (and may take it
/// over) while the registration traits, which look for a
/// (name, const NodeConfig&) constructor, see the class as in 4.x: a user
/// class derived from it with a name-only constructor registers as before.
struct FactoryBuilt {
  explicit FactoryBuilt() = default;
};

void finishInstantiation(const std::unique_ptr<TreeNode>& node, const std::string& ID,
                         const std::shared_ptr<ScriptingEnumsRegistry>& enums,
                         const NodeConfig& conditions);
class TreeContext;
/// A timer a node (Sleep, Delay, Timeout, TestNode) armed in its context,
/// kept with that context: the node cancels it there even once it has
/// another one (setWakeUpInstance while it waits), and an id never reaches
/// another context's timers. Armed and cancelled by node/tree_context.h.
struct NodeTimer {
  std::shared_ptr<TreeContext> context;
  uint64_t id = 0;
};
struct ObserverList;
struct NodeHooks;
struct NodeScripts;
struct TickCallbacks;
struct TickCallbacksAccess;
struct InlineTick;
struct NodeConfigAccess;

/// The first and the last sizeof(Word) bytes of `a` and `b` are equal (for
/// sizeof(Word) <= size <= 2 * sizeof(Word): the two words cover them all).
template <typename Word>
CANOPY_PORT_INLINE bool sameEnds(const char* a, const char* b, size_t size) noexcept {
  Word a0, b0, a1, b1;
  std::memcpy(&a0, a, sizeof(Word));
  std::memcpy(&b0, b, sizeof(Word));
  std::memcpy(&a1, a + size - sizeof(Word), sizeof(Word));
  std::memcpy(&b1, b + size - sizeof(Word), sizeof(Word));
  return ((a0 ^ b0) | (a1 ^ b1)) == 0;
}

/// Whether the `size` bytes at `a` and `b` are equal, for port names: short,
/// and with a literal name inlined into the caller the size is a constant,
/// so one branch remains. From 4 bytes on, two overlapping word compares (a
/// 12-byte "num_attempts" is two 8-byte compares, not 12 byte compares);
/// below, a byte loop; past 16, memcmp.
CANOPY_PORT_INLINE bool samePortName(const char* a, const char* b, size_t size) noexcept {
  if (size > 16) {
    return std::memcmp(a, b, size) == 0;
  }
  if (size >= 8) {
    return sameEnds<uint64_t>(a, b, size);
  }
  if (size >= 4) {
    return sameEnds<uint32_t>(a, b, size);
  }
  size_t i = 0;
  while (i < size && a[i] == b[i]) {
    i++;
  }
  return i == size;
}

/// A port of one node instance, resolved when the tree is built: a literal
/// converted at most once per requested type, or a direct reference to the
/// blackboard entry its "{key}" names (through any number of remappings).
struct PortSlot {
  enum class Mode : uint8_t { LITERAL, ENTRY, DEFAULT_VALUE };

  /// The last text of a string entry that the port read as another type,
  /// and its conversion: the text is parsed again only when it changes.
  /// Compared by content, not by the entry's sequence id, so a string
  /// modified in place through a locked pointer is seen too.
  struct TextConversion {
    std::string text;
    Any value;
    std::type_index type{typeid(void)};
  };
  /// An ENTRY slot's blackboard entry.
  struct EntryRef : CachedEntry {
    mutable std::unique_ptr<TextConversion> converted;  // made at the first conversion
  };
  /// A LITERAL or DEFAULT_VALUE slot's converted value.
  struct Literal {
    Any cache;
    std::type_index cache_type{typeid(void)};  // type held by `cache`; void: none
  };

  explicit PortSlot(Mode slot_mode) : mode(slot_mode) {
    if (mode == Mode::ENTRY) {
      new (&ref) EntryRef();
    } else {
      new (&literal) Literal();
    }
  }
  PortSlot(PortSlot&& other) noexcept
      : name(other.name),
        key(other.key),
        raw(other.raw),
        mode(other.mode),
        is_input(other.is_input),
        is_output(other.is_output),
        entry_input(other.entry_input),
        entry_output(other.entry_output),
        info(other.info) {
    if (mode == Mode::ENTRY) {
      new (&ref) EntryRef(std::move(other.ref));
    } else {
      new (&literal) Literal(std::move(other.literal));
    }
  }
  PortSlot(const PortSlot&) = delete;
  PortSlot& operator=(const PortSlot&) = delete;
  PortSlot& operator=(PortSlot&&) = delete;
  ~PortSlot() {
    if (mode == Mode::ENTRY) {
      ref.~EntryRef();
    } else {
      literal.~Literal();
    }
  }

  StringView name;  // port name (view into the node's config or its tree's arena)
  StringView key;   // remapped blackboard key (ENTRY)
  StringView raw;   // raw text
  const Mode mode;  // which member of the union below is there
  bool is_input = false;
  bool is_output = false;
  // ENTRY and is_input / is_output, for the accessors' fast paths (one test
  // each instead of two); kept by updateEntryAccess().
  bool entry_input = false;
  bool entry_output = false;
  const PortInfo* info = nullptr;  // declared port (may be null)
  // A slot is one or the other for its lifetime: 64 bytes instead of 104.
  union {
    EntryRef ref;             // ENTRY
    mutable Literal literal;  // LITERAL, DEFAULT_VALUE (converted at most once per type)
  };

  void updateEntryAccess() noexcept {
    entry_input = mode == Mode::ENTRY && is_input;
    entry_output = mode == Mode::ENTRY && is_output;
  }
  bool entryValid() const noexcept { return mode == Mode::ENTRY && ref.current(); }
};

class NodeBlockArena;

/// What the nodes of one (sub)tree built by the factory share of their
/// configs, kept once in the tree's arena instead of in every node.
struct SharedConfigFields {
  Blackboard::Ptr blackboard;
  std::shared_ptr<ScriptingEnumsRegistry> enums;
  std::string path_prefix;  // "" or "<subtree instance>/": the start of the nodes' paths
  // The nodes pointing here, and the builder while it builds: the last one
  // to go releases the blackboard and the enum table (the arena itself may
  // live on in a weak_ptr's control block).
  std::atomic<size_t> users{0};

  void release() noexcept {
    if (users.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      blackboard.reset();
      enums.reset();
    }
  }
};

/// What the factory's build already knows of a node's ports (defined in the
/// library's sources; see TreeNode::resolvePorts).
struct KnownPorts;

/// A node's port slots. They live in the node's tree's arena when the
/// factory built the node (freed with the tree, after the node), on the
/// heap otherwise. 16 bytes: a std::vector with an arena-aware allocator
/// would take 32 in every node.
class PortSlots {
 public:
  PortSlots() : capacity_(0), on_heap_(1) {}
  PortSlots(const PortSlots&) = delete;
  PortSlots& operator=(const PortSlots&) = delete;
  ~PortSlots() { reset(nullptr, 0); }

  PortSlot* begin() const noexcept { return data_; }
  PortSlot* end() const noexcept { return data_ + size_; }
  bool empty() const noexcept { return size_ == 0; }
  size_t size() const noexcept { return size_; }

  /// Destroys the slots and makes room for `capacity` new ones, taken from
  /// `arena` (nullptr: the heap), and for `text_bytes` of the texts they
  /// view, returned (nullptr for none): the slots own their texts, since a
  /// node may change its NodeConfig's port maps after it was built.
  char* reset(NodeBlockArena* arena, size_t capacity, size_t text_bytes = 0);
  /// At most the capacity given to reset().
  void push_back(PortSlot&& slot);

 private:
  PortSlot* data_ = nullptr;
  uint32_t size_ = 0;
  uint32_t capacity_ : 31;
  uint32_t on_heap_ : 1;
};

/// One status change, as handed to StatusObserver::onTransitions().
struct Transition {
  const TreeNode* node;
  TimePoint timestamp;  // see TransitionStamps
  NodeStatus prev;
  NodeStatus status;
};

/// How the `timestamp` of a batch's transitions reads. With the default
/// clock and a usable TSC a tick records the raw TSC count of each change
/// (`tsc_counts`, the count in timestamp.time_since_epoch()), and the
/// observer turns the counts it uses into times: the clock's time point of
/// a count c is base_ns + ((c - base_tsc) * mult) / 2^32 nanoseconds since
/// the epoch (src/node/transition_stamps.h). Converting where the observer
/// reads the stamp, instead of in a pass of its own over the batch, saves
/// the pass. Otherwise the stamps are the clock's time points.
struct TransitionStamps {
  bool tsc_counts = false;
  uint64_t base_tsc = 0;
  int64_t base_ns = 0;  // includes the SteadyClock's wall offset
  uint64_t mult = 0;    // nanoseconds per count, 32.32 fixed point
  /// The tree context the batch comes from (its identity only; null when the
  /// transitions are not one tree's batch).
  const void* context = nullptr;
};

/// The clock's time point of `transition` of a batch read with `stamps`.
TimePoint transitionTime(const TransitionStamps& stamps,
                         const Transition& transition) noexcept;

/// Receives every status change of the nodes it is attached to; what the
/// built-in loggers use (no weak_ptr to lock, no std::function per change).
class StatusObserver {
 public:
  virtual void onStatusChange(TimePoint timestamp, const TreeNode& node, NodeStatus prev,
                              NodeStatus status) = 0;
  /// `node` is being destroyed: forget it.
  virtual void onNodeDestroyed(const TreeNode& node) = 0;

  /// Canopy: an observer whose work does not depend on *when* it runs inside
  /// a tick may answer true. A node whose observers all answer true then
  /// records its changes made on the tick thread during Tree::tick*() and the
  /// tree hands them over in order through onTransitions(), at the latest
  /// when the tick returns (docs/observability.md, "Batched transitions").
  /// Asked once the observer is in use, never from its constructor.
  virtual bool batchesTransitions() const { return false; }
  /// The recorded changes of the observer's tree, oldest first. They may
  /// include nodes this observer is not attached to: skip those.
  virtual void onTransitions(const Transition* /*first*/, size_t /*count*/,
                             const TransitionStamps& /*stamps*/) {}
  /// Canopy: Tree::setClock() replaced the tree context `from`, whose
  /// batches this observer takes, by `to`; `shift` is how far the old clock
  /// was ahead of the new one at that moment.
  virtual void contextReplaced(const std::shared_ptr<TreeContext>& /*from*/,
                               const std::shared_ptr<TreeContext>& /*to*/,
                               Duration /*shift*/) {}

 protected:
  ~StatusObserver() = default;
};

/// Integer in the whole of `text` (decimal), for enum ports given as numbers.
bool parseWholeInt(StringView text, int64_t& out) noexcept;

/// RuntimeError: `text` names a number that enum `type` cannot hold.
[[noreturn]] void throwEnumOutOfRange(const std::string& text, int64_t number,
                                      const std::type_info& type);

/// `number` as enum E, by the rule of Any's conversion (enumFromInt64).
template <typename E>
E enumFromNumber(int64_t number, const std::string& text) {
  E value{};
  if (enumFromInt64(number, value) != CastError::OK) {
    throwEnumOutOfRange(text, number, typeid(E));
  }
  return value;
}

/// TreeNode::getRemappedKey without building an error text: true and the
/// blackboard key in `key` when `raw` ("{key}", "{=}" or "=") names one.
bool remappedKey(StringView port_name, StringView raw, StringView& key) noexcept;
}  // namespace detail

/// Abstract base of all nodes. Not copyable.
class TreeNode {
 public:
  using Ptr = std::shared_ptr<TreeNode>;

  /// `name` is the instance name; `config` is kept (4.x takes it by value;
  /// these two overloads accept the same arguments without the temporary
  /// NodeConfig a by-value parameter costs every node). A node the factory
  /// builds keeps its config's fields, not a NodeConfig: config() makes one
  /// the first time it is called (docs/compat.md, "What a node keeps").
  TreeNode(std::string name, const NodeConfig& config);
  TreeNode(std::string name, NodeConfig&& config);
  virtual ~TreeNode();

  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  using StatusChangeSignal = Signal<TimePoint, const TreeNode&, NodeStatus, NodeStatus>;
  using StatusChangeSubscriber = StatusChangeSignal::Subscriber;
  using StatusChangeCallback = StatusChangeSignal::CallableFunction;

  using PreTickCallback = std::function<NodeStatus(TreeNode&)>;
  using PostTickCallback = std::function<NodeStatus(TreeNode&, NodeStatus)>;
  using TickMonitorCallback =
      std::function<void(TreeNode&, NodeStatus, std::chrono::microseconds)>;

  /// Ticks the node: pre-conditions, the node's own tick(), post-conditions,
  /// then stores the result. Exceptions escaping tick() are wrapped into
  /// NodeExecutionError naming this node. The only entry point parents use.
  virtual NodeStatus executeTick();

  /// Stops the node (halt()) and runs its `_onHalted` script, whatever its
  /// status, as 4.x's did. (A parent's reset of a RUNNING child goes
  /// another way for a ThreadedAction whose worker has finished: see
  /// docs/async.md.)
  void haltNode();

  /// True when the status is IDLE.
  bool isHalted() const { return status() == NodeStatus::IDLE; }

  /// Current status. Thread-safe.
  NodeStatus status() const noexcept { return status_.load(std::memory_order_acquire); }

  /// Instance name.
  const std::string& name() const { return name_; }

  /// Blocks while the status is IDLE; returns the first other status. Thread-safe.
  NodeStatus waitValidStatus();

  virtual NodeType type() const = 0;

  /// Subscribes to status changes; dropping the returned pointer unsubscribes.
  /// Not thread-safe with respect to ticking: subscribe before the tree runs.
  [[nodiscard]] StatusChangeSubscriber subscribeToStatusChange(StatusChangeCallback callback);

  /// Called before tick() when the node is not completed; a SUCCESS/FAILURE
  /// result replaces the tick. Thread-safe.
  void setPreTickFunction(PreTickCallback callback);
  /// Called after tick(); a SUCCESS/FAILURE result replaces the status. Thread-safe.
  void setPostTickFunction(PostTickCallback callback);
  /// Called after tick() with its result and duration. Thread-safe.
  void setTickMonitorCallback(TickMonitorCallback callback);

  /// The uid and path the node was built with.
  uint16_t UID() const { return uid_; }
  const std::string& fullPath() const {
    const std::string* made = path_.load(std::memory_order_acquire);
    return made != nullptr ? *made : makePath();
  }
  const std::string& registrationName() const { return *registration_ID_; }
  /// The node's configuration; the same object for the node's lifetime.
  /// Thread-safe.
  const NodeConfig& config() const {
    const NodeConfig* made = config_.load(std::memory_order_acquire);
    return made != nullptr ? *made : makeConfig();
  }

  /// Reads input port `key` into `destination`. Returns an error text (never
  /// throws for a missing or unconvertible port). Literals are converted once;
  /// "{key}" ports read the blackboard entry resolved when the tree was built.
  template <typename T>
  Result getInput(StringView key, T& destination) const {
    if (readResolvedFast(key, destination)) {
      return {};
    }
    return readInputSlow(key, destination);
  }

  /// Like getInput(key, destination), also returning when the value was written.
  template <typename T>
  [[nodiscard]] Expected<Timestamp> getInputStamped(StringView key, T& destination) const;

  template <typename T>
  [[nodiscard]] Expected<T> getInput(StringView key) const {
    // One returned object on every path, so that it is built in place (a
    // std::string value is not moved once more on the way out).
    Expected<T> result;
    if (readResolvedFast(key, *result)) {
      return result;
    }
    readInputSlow(key, result);
    return result;
  }

  template <typename T>
  [[nodiscard]] Expected<StampedValue<T>> getInputStamped(StringView key) const {
    StampedValue<T> out;
    auto res = getInputStamped(key, out.value);
    if (!res) {
      return nonstd::make_unexpected(std::move(res.error()));
    }
    out.stamp = *res;
    return out;
  }

  /// Writes `value` to the blackboard entry of output port `key`. Returns an
  /// error if the port is not an output or not a "{key}" pointer; throws
  /// LogicError if the entry already holds an incompatible type.
  template <typename T>
  Result setOutput(StringView key, const T& value);

  /// The entry of port `key` locked (created if needed); empty for literals.
  /// Throws std::logic_error if the node has no such port.
  [[nodiscard]] AnyPtrLocked getLockedPortContent(const std::string& key);

  /// True for "{key}" (spaces around are ignored, at least 3 characters).
  static bool isBlackboardPointer(StringView str, StringView* stripped_pointer = nullptr);
  static StringView stripBlackboardPointer(StringView str);
  /// "{=}"/"=" give the port name, "{key}" gives key, anything else is an error.
  static Expected<StringView> getRemappedKey(StringView port_name, StringView remapped_port);

  /// Wakes the tree's tick loop (no-op outside an initialised tree). Thread-safe.
  void emitWakeUpSignal();
  /// True when the node belongs to an initialised tree.
  bool requiresWakeUp() const;

  /// Builds a DerivedT with `(name, config, args...)` or `(name, args...)`.
  template <class DerivedT, typename... ExtraArgs>
  static std::unique_ptr<TreeNode> Instantiate(const std::string& name,
                                               const NodeConfig& config, ExtraArgs... args) {
    static_assert(
        std::is_constructible_v<DerivedT, const std::string&, const NodeConfig&, ExtraArgs...> ||
            std::is_constructible_v<DerivedT, const std::string&, ExtraArgs...>,
        "A node needs a constructor (const std::string&, const NodeConfig&, ...) "
        "or (const std::string&, ...)");
    if constexpr (std::is_constructible_v<DerivedT, const std::string&, const NodeConfig&,
                                          ExtraArgs...>) {
      return std::make_unique<DerivedT>(name, config, args...);
    } else {
      auto node = std::make_unique<DerivedT>(name, args...);
      static_cast<TreeNode&>(*node).assignConfig(config);
      return node;
    }
  }

  /// Raw text of port `key` (input first, then output). Throws
  /// std::logic_error("[<key>] not found").
  StringView getRawPortValue(const std::string& key) const;

  using PreScripts = std::array<ScriptFunction, size_t(PreCond::COUNT_)>;
  using PostScripts = std::array<ScriptFunction, size_t(PostCond::COUNT_)>;
  /// Compiled pre-condition scripts, indexed by PreCond.
  PreScripts& preConditionsScripts();
  /// Compiled post-condition scripts, indexed by PostCond.
  PostScripts& postConditionsScripts();

  // ---- Canopy internals (called by the factory and the tree)

  /// Resolves every port of the configuration to a literal or to a
  /// blackboard entry. Throws LogicError when a literal cannot be converted
  /// to the declared type. Called once the node is fully configured.
  void resolvePorts();
  /// The factory's form: the slots go into `known`'s arena, and the ports
  /// it already resolved are not looked up again.
  void resolvePorts(const detail::KnownPorts& known);
  /// Installs the tree context (wake-up signal, clock, timers).
  void setTreeContext(std::shared_ptr<detail::TreeContext> context);
  const std::shared_ptr<detail::TreeContext>& treeContext() const { return context_; }
  /// Marks the pre/post scripts as installed so the tick takes the full path.
  void refreshTickFlags();
  // The factory's way to set a condition script (preConditionsScripts()
  // hands the array out for writing, which turns the evaluator cache off).
  void installConditionScript(bool pre_condition, size_t index, ScriptFunction script);

  void setRegistrationID(StringView ID);
  void setWakeUpInstance(std::shared_ptr<WakeUpSignal> instance);

  /// Attaches / detaches an observer; safe while another thread ticks. When
  /// removeStatusObserver returns, no call to `observer` from this node is
  /// running (do not call them from inside an observer's callback).
  void addStatusObserver(detail::StatusObserver* observer);
  void removeStatusObserver(detail::StatusObserver* observer);

 protected:
  friend class BehaviorTreeFactory;
  friend class DecoratorNode;
  friend class ControlNode;
  friend class SyncActionNode;
  friend class CoroActionNode;
  friend class ThreadedAction;
  friend class Tree;
  friend struct detail::InlineTick;
  friend struct detail::NodeConfigAccess;
  friend struct detail::TickCallbacksAccess;
  friend void detail::finishInstantiation(const std::unique_ptr<TreeNode>& node,
                                          const std::string& ID,
                                          const std::shared_ptr<ScriptingEnumsRegistry>& enums,
                                          const NodeConfig& conditions);

  NodeConfig& config() { return const_cast<NodeConfig&>(std::as_const(*this).config()); }

  /// The node's own work. Never returns IDLE.
  virtual NodeStatus tick() = 0;

  /// Sets IDLE (notifying observers if it changed). Throws only what an
  /// observer throws, as 4.x does; the status is IDLE by then.
  void resetStatus() {
    const NodeStatus prev = status_.load(std::memory_order_relaxed);
    if (prev != NodeStatus::IDLE) {
      status_.store(NodeStatus::IDLE, std::memory_order_release);
      if (flags_.load(std::memory_order_relaxed) & kObserved) {
        notifyStatusChange(prev, NodeStatus::IDLE);
      }
    }
  }

  /// Stores a status; throws RuntimeError for IDLE (use resetStatus()).
  void setStatus(NodeStatus new_status) {
    if (new_status == NodeStatus::IDLE) {
      throwSetIdle();
    }
    const NodeStatus prev = status_.load(std::memory_order_relaxed);
    if (prev != new_status) {
      status_.store(new_status, std::memory_order_release);
      if (flags_.load(std::memory_order_relaxed) & kObserved) {
        notifyStatusChange(prev, new_status);
      }
    }
  }

  void modifyPortsRemapping(const PortsRemapping& new_remapping);

  /// Parses `str` as T: enums through the scripting enum table, then as a
  /// number, then with convertFromString<T>.
  template <typename T>
  T parseString(const std::string& str) const;

 private:
  virtual void halt() = 0;

  static constexpr uint8_t kObserved = 1;      // status subscribers or waiters
  static constexpr uint8_t kHasScripts = 2;    // pre/post condition scripts
  static constexpr uint8_t kHasCallbacks = 4;  // pre/post tick or monitor callbacks
  // Set from construction; cleared at creation when executeTick() is
  // TreeNode's or SyncActionNode's, or DecoratorNode's for a decorator that
  // resets its completed child itself: parents then run that algorithm
  // inline instead of making a second virtual call. Inverted (set means
  // "call executeTick()") so that a plain node is one whose low four flags
  // are all clear: the parent's test is one test-and-branch.
  static constexpr uint8_t kVirtualTick = 8;
  // A ThreadedAction: its worker may finish on its own thread before a tick
  // publishes the result (haltFromParent() and Timeout's timer look for that).
  static constexpr uint8_t kOffThreadWork = 16;
  // The node's family, found (with dynamic_cast) the first time a SKIPPED
  // result needs it and kept: kKindKnown, then kIsControl or kIsDecorator.
  static constexpr uint8_t kKindKnown = 32;
  static constexpr uint8_t kIsControl = 64;
  static constexpr uint8_t kIsDecorator = 128;

  static constexpr uint8_t kNotifyLive = 0;
  static constexpr uint8_t kNotifyUndecided = 1;
  static constexpr uint8_t kNotifyBatched = 2;

  [[noreturn]] void throwSetIdle() const;
  // The halt of a RUNNING child by its parent's reset (haltChild, resetChild,
  // haltTree): a ThreadedAction whose worker has finished publishes its
  // result instead, as 4.x's parent found the status that worker had stored
  // and halted nothing; the parent then sets it IDLE.
  void haltFromParent();
  bool hasSubscribers() const noexcept;  // 4.x status-change subscribers
  // The config's fields, read without making a NodeConfig: once config()
  // made one, that object holds them (a subclass may change them there).
  const Blackboard::Ptr& configBlackboard() const noexcept {
    const NodeConfig* made = config_.load(std::memory_order_acquire);
    return made != nullptr ? made->blackboard : shared_->blackboard;
  }
  const std::shared_ptr<ScriptingEnumsRegistry>& configEnums() const noexcept {
    const NodeConfig* made = config_.load(std::memory_order_acquire);
    return made != nullptr ? made->enums : shared_->enums;
  }
  const TreeNodeManifest* configManifest() const noexcept {
    const NodeConfig* made = config_.load(std::memory_order_acquire);
    return made != nullptr ? made->manifest : manifest_;
  }
  /// The remapped text of port `key` (an input port's or an output port's),
  /// as NodeConfig's input_ports / output_ports would hold it.
  bool portText(StringView key, bool input, StringView& text) const;
  /// setOutput<Any>'s LogicError for a port declared with another type,
  /// when the write would reach a remapped entry (04 §4.1 step 5).
  void checkSetOutputOfAny(StringView key) const;
  /// config() the first time: the NodeConfig of the kept fields.
  const NodeConfig& makeConfig() const;
  /// fullPath() the first time, for a node whose path is its (sub)tree's
  /// prefix and its name (kPathOfName, kPathOfNameAndUID).
  const std::string& makePath() const;
  void forgetPath() noexcept;
  void releaseSharedFields() noexcept;
  /// For a node that claimed the builder's config but is not the node the
  /// builder returned (a helper its builder made first): a copy of it all.
  void keepWholeBuildingConfig();
  /// Keeps `config`: its fields only when it is the factory's config of
  /// this node (node/building_node.h), a copy otherwise.
  void keepConfig(const NodeConfig& config);
  /// Instantiate()'s form for a node built from its name only.
  void assignConfig(const NodeConfig& config);
  void notifyStatusChange(NodeStatus prev, NodeStatus status);
  void notifyLive(NodeStatus prev, NodeStatus status);
  void notifyLiveGeneral(NodeStatus prev, NodeStatus status);
  /// kNotifyBatched when every observer in `list` batches and nobody else listens.
  uint8_t decideNotifyMode(const detail::ObserverList* list) const;
  void refreshObservedFlag();
  /// Sets kObserved for a new observer or subscriber (called before it is
  /// added); keeps the status in status_at_attach_ when the node had none.
  void markObserved();
  /// Destructor: tells the observers, frees the list.
  void forgetObservers();
  /// The whole executeTick algorithm (src/node/execute_tick.cpp), shared by
  /// the executeTick overrides of the base classes.
  NodeStatus tickAndStore(uint8_t flags);
  NodeStatus tickWithHooks();
  NodeStatus tickWithScripts();  // tickWithHooks() for a node with scripts and no hooks
  NodeStatus tickAndWrap();
  // The two halves of tickWithHooks(), also used by ThreadedAction around
  // its worker: pre-conditions and the pre-tick hook (a decided result, or
  // none), then post-conditions and the post-tick hook.
  std::shared_ptr<const detail::TickCallbacks> currentCallbacks() const;
  std::optional<NodeStatus> checkBeforeTick(const detail::TickCallbacks* callbacks);
  NodeStatus finishAfterTick(const detail::TickCallbacks* callbacks, NodeStatus result);
  // A RUNNING node whose work goes on elsewhere (a ThreadedAction's worker,
  // a suspended CoroActionNode) on a new tick: its pre-checks. A decided
  // result stops the work (halt(), unless a `_while` halt already did), goes
  // through the post-checks and is stored (SKIPPED: left IDLE); nullopt: the
  // work goes on.
  std::optional<NodeStatus> decideWhileRunning();
  // The same node's tick that leaves it RUNNING: its post-tick hook, with
  // RUNNING (11 §2 step 6). A completed substitute stops the work (halt())
  // and is stored (SKIPPED: left IDLE); nullopt: the work goes on.
  std::optional<NodeStatus> decideAfterRunningTick();
  bool hasTickExtras() const noexcept {
    return (flags_.load(std::memory_order_relaxed) & (kHasScripts | kHasCallbacks)) != 0;
  }
  CANOPY_PORT_INLINE const detail::PortSlot* findSlot(StringView key) const noexcept {
    for (const auto& slot : port_slots_) {
      if (slot.name.size() == key.size() &&
          detail::samePortName(slot.name.data(), key.data(), key.size())) {
        return &slot;
      }
    }
    return nullptr;
  }
  /// Raw text of input port `key` after applying manifest defaults; sets
  /// `default_any` when the manifest default is a non-string value.
  Expected<StringView> rawInputText(StringView key, const Any** default_any) const;
  /// Entry of blackboard key `bb_key` read by port `port` (the port's slot is
  /// resolved on the way when the entry exists).
  std::shared_ptr<Blackboard::Entry> lookupEntry(StringView port, StringView bb_key) const;
  std::string portError(StringView what, StringView key) const;
  template <typename T>
  Expected<T> parsePortText(StringView text, const PortInfo* info) const;
  /// The common case of getInput, inlined: a resolved port whose entry holds
  /// a number or a string of the requested kind. False means "take the
  /// general path" (which also produces the error messages).
  template <typename T>
  CANOPY_PORT_INLINE bool readResolvedFast(StringView key, T& destination) const;
  // The rest of getInput() and setOutput() once their inline fast path said
  // no. Out of line, so that the node's own tick() (where the fast paths
  // are inlined) keeps no error strings, temporaries or extra saved
  // registers for them.
  template <typename T>
  __attribute__((noinline)) Result readInputSlow(StringView key, T& destination) const;
  template <typename T>
  __attribute__((noinline)) void readInputSlow(StringView key, Expected<T>& result) const;
  template <typename T>
  __attribute__((noinline)) void assignSlow(Blackboard::Entry& entry, StringView bb_key,
                                            const T& value) const;
  template <typename T>
  __attribute__((noinline)) Result writeUnresolvedSlow(StringView key, const T& value);
  // A value written to an output port as both slow paths hand it to the
  // blackboard: boxed, with the type it is declared as and how it was given.
  struct BoxedOutput {
    Any value;
    std::type_index type;
    detail::WriteOrigin origin;
    TypeInfo (*make_info)();
  };
  template <typename T>
  static BoxedOutput boxOutput(const T& value);
  template <typename T>
  Expected<Timestamp> readEntryInto(
      const Blackboard::Entry& entry, const PortInfo* info, StringView key, StringView bb_key,
      T& destination,
      std::unique_ptr<detail::PortSlot::TextConversion>* conversion = nullptr) const;
  Result writeOutputSlow(StringView key, Any&& value, const std::type_index& type,
                         detail::WriteOrigin origin, TypeInfo (*make_info)(), bool is_any);
  template <typename T>
  static TypeInfo makeInfoFor() {
    return TypeInfo::Create<T>();
  }

  // Hot state first: the tick path reads these two fields.
  std::atomic<NodeStatus> status_{NodeStatus::IDLE};
  std::atomic<uint8_t> flags_{kVirtualTick};
  // How notifyStatusChange() reaches the observers: kNotifyLive,
  // kNotifyUndecided (the observers changed) or kNotifyBatched.
  std::atomic<uint8_t> notify_mode_{0};
  // How fullPath() finds the path: in the NodeConfig (kPathInConfig), or
  // made from the prefix shared_ holds, the name and maybe the uid, the
  // first time it is asked for (the builder's paths), or held alone.
  static constexpr uint8_t kPathInConfig = 0;
  static constexpr uint8_t kPathOfName = 1;        // prefix + name
  static constexpr uint8_t kPathOfNameAndUID = 2;  // prefix + name + "::" + uid
  static constexpr uint8_t kPathHeld = 3;          // path_ owns its own string
  uint8_t path_form_ = kPathInConfig;
  // The status the node had when it went from unobserved to observed, until
  // its next notification (kNoStatusAtAttach otherwise). An observer
  // attached during the node's own tick, or a descendant's, comes after the
  // parent's one test of kObserved: the parent stores the result without
  // notifying it, and that notification reports the change first
  // (status_observers.cpp). In the padding byte: the node does not grow.
  static constexpr uint8_t kNoStatusAtAttach = 0xff;
  std::atomic<uint8_t> status_at_attach_{kNoStatusAtAttach};
  // Held (a spin lock, for a shared_ptr copy or swap) while context_ is
  // replaced (setTreeContext) and while another thread, a timer's or a
  // worker's, copies it to emit the wake-up signal. In a padding byte.
  mutable std::atomic<bool> context_guard_{false};
  std::atomic<uint16_t> waiters_{0};
  uint16_t uid_ = 0;

  std::string name_;
  // The path (see path_form_): 8 bytes instead of a std::string of its own.
  mutable std::atomic<const std::string*> path_{nullptr};
  // One string per distinct ID in the process (src/util/interned_names.h).
  const std::string* registration_ID_;
  // What a NodeConfig would hold besides the ports (whose texts the port
  // slots keep), the uid and the path: a tree of many nodes does not pay for
  // a NodeConfig, its five maps and their entries in each node. Once
  // config() made one (and for a node built by hand, from the start)
  // config_ owns it and the fields below are not read again. `shared_` is
  // in the tree's arena, which outlives the node.
  detail::SharedConfigFields* shared_ = nullptr;
  const TreeNodeManifest* manifest_ = nullptr;
  mutable std::atomic<NodeConfig*> config_{nullptr};
  mutable detail::PortSlots port_slots_;  // resolved lazily by const reads
  std::shared_ptr<detail::TreeContext> context_;
  // Created once by the first set*Function or subscribeToStatusChange (any
  // thread), read by the tick thread: published through an atomic, owned by
  // the node. Also holds the 4.x status-change subscribers.
  std::atomic<detail::NodeHooks*> hooks_{nullptr};
  std::unique_ptr<detail::NodeScripts> scripts_;
  // Observers (loggers): an immutable list swapped whole, so that a logger
  // can be detached while another thread ticks (src/node/status_observers.cpp).
  std::atomic<const detail::ObserverList*> observers_{nullptr};
};

//---------------------------------------------------------------- templates

template <typename T>
T TreeNode::parseString(const std::string& str) const {
  if constexpr (std::is_enum_v<T> && !std::is_same_v<T, NodeStatus>) {
    if (const auto& enums = configEnums()) {
      auto it = enums->find(str);
      if (it != enums->end()) {
        return detail::enumFromNumber<T>(it->second, str);
      }
    }
    int64_t number = 0;
    if (detail::parseWholeInt(str, number)) {
      return detail::enumFromNumber<T>(number, str);
    }
    return convertFromString<T>(str);
  } else {
    return convertFromString<T>(str);
  }
}

namespace detail {
/// A string entry's conversion to T is kept for the next read only for
/// value types: a cached pointer would give every read the same object,
/// where 4.x parses a fresh one (a node may change what it was given).
template <typename T>
inline constexpr bool kCachesTextConversion =
    std::is_copy_constructible_v<T> && !std::is_pointer_v<T> && !IsSharedPtr<T>::value;

/// `a == b`, with the common case (one type_info object per type) as one
/// inline pointer compare: g++ tends to call an out-of-line copy of
/// type_index's operator== in a large tick(), and type_index::name() tests
/// for a '*' prefix. A std::type_index holds exactly a `const type_info*` in
/// libstdc++, libc++ and MSVC (the static_assert checks its size). Equal
/// addresses always mean one type; two type_info objects of one type (across
/// shared libraries) only cost the standard comparison.
inline bool sameType(const std::type_index& a, const std::type_info& b) noexcept {
  static_assert(sizeof(std::type_index) == sizeof(const std::type_info*));
  const std::type_info* target = nullptr;
  std::memcpy(&target, &a, sizeof target);
  return target == &b || a == std::type_index(b);
}

/// A number held by `value` into `destination` (false: not a plain number,
/// or out of range; the caller takes the general path).
template <typename T>
CANOPY_PORT_INLINE bool readNumberFast(const Any& value, T& destination) {
  if constexpr (std::is_integral_v<T>) {
    return value.kind() == AnyKind::INT64 &&
           fromInt64(value.rawInt64(), destination) == CastError::OK;
  } else {
    if (value.kind() == AnyKind::DOUBLE) {
      return fromDouble(value.rawDouble(), destination) == CastError::OK;
    }
    return value.kind() == AnyKind::INT64 &&
           fromInt64(value.rawInt64(), destination) == CastError::OK;
  }
}

template <typename T>
CANOPY_PORT_INLINE bool readEntryFast(const Blackboard::Entry& entry, T& destination) {
  // Not locked (held by a LockedPtr of this thread): the slow path reports it.
  if constexpr (std::is_same_v<T, std::string>) {
    if (!entry.entry_mutex.lockUnlessHeldHere()) {
      return false;
    }
    std::unique_lock<EntryMutex> lock(entry.entry_mutex, std::adopt_lock);
    if (entry.value.isString()) {
      destination = entry.value.rawString();  // reuses the destination's capacity
      return true;
    }
    return false;
  } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    if (!entry.entry_mutex.lockUnlessHeldHere()) {
      return false;
    }
    std::unique_lock<EntryMutex> lock(entry.entry_mutex, std::adopt_lock);
    return readNumberFast(entry.value, destination);
  } else {
    return false;
  }
}
// setOutput()'s fast path: same declared type, same representation, so the
// value is overwritten in place (for strings reusing the entry's capacity:
// nothing is allocated). False: the general assignment must decide.
template <typename T>
CANOPY_PORT_INLINE bool assignEntryFast(Blackboard::Entry& entry, const T& value) {
  constexpr bool is_string = std::is_same_v<T, std::string>;
  constexpr bool is_int = std::is_integral_v<T> && !std::is_same_v<T, uint64_t> &&
                          !std::is_same_v<T, unsigned long long>;
  constexpr bool is_real = std::is_floating_point_v<T>;
  if constexpr (!is_string && !is_int && !is_real) {
    return false;
  } else {
    std::unique_lock<EntryMutex> lock(entry.entry_mutex);
    if constexpr (is_string) {
      if (!entry.value.isString() || !sameType(entry.info.type(), typeid(std::string))) {
        return false;
      }
      entry.value.rawString() = value;
    } else if constexpr (is_int) {
      if (entry.value.kind() != AnyKind::INT64 ||
          !sameType(entry.info.type(), typeid(T)) ||
          !sameType(entry.value.type(), typeid(T))) {
        return false;
      }
      entry.value.setRawInt64(static_cast<int64_t>(value));
    } else {
      if (entry.value.kind() != AnyKind::DOUBLE ||
          !sameType(entry.info.type(), typeid(T)) ||
          !sameType(entry.value.type(), typeid(T))) {
        return false;
      }
      entry.value.setRawDouble(static_cast<double>(value));
    }
    entry.sequence_id++;
    entry.stamp = writeStamp();
    return true;
  }
}
}  // namespace detail

template <typename T>
CANOPY_PORT_INLINE bool TreeNode::readResolvedFast(StringView key, T& destination) const {
  const detail::PortSlot* slot = findSlot(key);
  if (slot == nullptr) {
    return false;
  }
  if (slot->entry_input && slot->ref.current()) {
    return detail::readEntryFast(*slot->ref.entry, destination);
  }
  if (!slot->is_input) {
    return false;
  }
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    // A literal converted when the tree was built (or at the first read).
    if (slot->mode == detail::PortSlot::Mode::LITERAL &&
        detail::sameType(slot->literal.cache_type, typeid(T))) {
      if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        if (detail::readNumberFast(slot->literal.cache, destination)) {
          return true;
        }
      }
      return slot->literal.cache.convertTo(destination) == detail::CastError::OK;
    }
  }
  return false;
}

template <typename T>
Expected<T> TreeNode::parsePortText(StringView text, const PortInfo* info) const {
  try {
    if constexpr (std::is_same_v<T, Any>) {
      return Any(std::string(text));
    } else if constexpr (std::is_same_v<T, std::string>) {
      return std::string(text);
    } else {
      if (info != nullptr && info->converter()) {
        return info->converter()(text).template cast<T>();
      }
      return parseString<T>(std::string(text));
    }
  } catch (std::exception& err) {
    return nonstd::make_unexpected(StrCat("getInput(): ", err.what()));
  }
}

template <typename T>
Expected<Timestamp> TreeNode::readEntryInto(
    const Blackboard::Entry& entry, const PortInfo* info, StringView key, StringView bb_key,
    T& destination, std::unique_ptr<detail::PortSlot::TextConversion>* conversion) const {
  std::unique_lock<EntryMutex> lock(entry.entry_mutex);
  const Timestamp stamp{entry.sequence_id, entry.stamp};
  if constexpr (std::is_same_v<T, Any>) {
    destination = entry.value;
    return stamp;
  } else {
    if (entry.value.empty()) {
      return nonstd::make_unexpected(
          StrCat("getInput() failed because it was unable to find the key [", key,
                 "] remapped to [", bb_key, "]"));
    }
    if constexpr (!std::is_same_v<T, std::string>) {
      if (entry.value.isString()) {
        const std::string& text = entry.value.rawString();
        if constexpr (detail::kCachesTextConversion<T>) {
          if (conversion != nullptr && *conversion &&
              detail::sameType((*conversion)->type, typeid(T)) && (*conversion)->text == text &&
              (*conversion)->value.convertTo(destination) == detail::CastError::OK) {
            return stamp;
          }
        }
        auto parsed = parsePortText<T>(text, info);
        if (!parsed) {
          return nonstd::make_unexpected(std::move(parsed.error()));
        }
        if constexpr (detail::kCachesTextConversion<T>) {
          if (conversion != nullptr) {
            if (!*conversion) {
              *conversion = std::make_unique<detail::PortSlot::TextConversion>();
            }
            // Marked empty while it changes: if a copy throws, no later
            // read pairs one text with another text's value.
            detail::PortSlot::TextConversion& cache = **conversion;
            cache.type = typeid(void);
            cache.value = Any(*parsed);
            cache.text = text;  // reuses the capacity of the last text
            cache.type = typeid(T);
          }
        }
        destination = std::move(*parsed);
        return stamp;
      }
    }
    const detail::CastError err = entry.value.convertTo(destination);
    if (err == detail::CastError::OK) {
      return stamp;
    }
    if constexpr (detail::IsSharedPtr<T>::value) {
      const auto& bb = configBlackboard();
      if (bb) {
        Any cast = detail::polymorphicCast(bb->polymorphicCastRegistryPtr(), entry.value,
                                           typeid(T));
        if (!cast.empty()) {
          destination = *cast.template castPtr<T>();
          return stamp;
        }
        return nonstd::make_unexpected(detail::polymorphicCastFailure(
            bb->polymorphicCastRegistryPtr(), err, entry.value, typeid(T)));
      }
    }
    return nonstd::make_unexpected(
        detail::castErrorMessage(err, entry.value.type(), typeid(T), entry.value));
  }
}

template <typename T>
Expected<Timestamp> TreeNode::getInputStamped(StringView key, T& destination) const {
  // Fast path: the port was resolved when the tree was built.
  if (const detail::PortSlot* slot = findSlot(key); slot != nullptr && slot->is_input) {
    if (slot->entryValid()) {
      // 04 §3 step 3: what the entry's value throws as it is copied,
      // converted or cast (a user type's copy) is the error, as on the
      // general path; locking an entry this thread holds stays a throw.
      try {
        return readEntryInto(*slot->ref.entry, slot->info, key, slot->key, destination,
                             &slot->ref.converted);
      } catch (const detail::EntryHeldHereError&) {
        throw;
      } catch (std::exception& err) {
        return nonstd::make_unexpected(std::string(err.what()));
      }
    }
    // Step 2 for a literal (also a default given as text): what the parsed
    // value's copy throws is the error, as its parse's; a default value of
    // another type is step 1, whose failing copy throws.
    try {
      if constexpr (!detail::kCachesTextConversion<T>) {
        if (slot->mode == detail::PortSlot::Mode::LITERAL) {
          // A pointer parsed from the literal: a fresh object on every read,
          // as 4.x parses it on every read (the one converted at the build
          // only checked the text; handing it out, every read shared it).
          auto parsed = parsePortText<T>(slot->raw, slot->info);
          if (parsed) {
            destination = std::move(*parsed);
            return Timestamp{};
          }
          // A default text the converter cannot read: the build kept the
          // port's default value itself, which every read gets (as before).
          if (!detail::sameType(slot->literal.cache_type, typeid(T)) ||
              slot->literal.cache.convertTo(destination) != detail::CastError::OK) {
            return nonstd::make_unexpected(std::move(parsed.error()));
          }
          return Timestamp{};
        }
      }
      if (slot->mode != detail::PortSlot::Mode::ENTRY) {
        detail::PortSlot::Literal& literal = slot->literal;
        if (literal.cache_type != typeid(T)) {
          if (slot->mode == detail::PortSlot::Mode::DEFAULT_VALUE) {
            // Step 1: a default of another type is cast, and a failing cast
            // throws out of getInput, as on the general path (it was an
            // error here, a throw for the same node built by hand).
            destination = literal.cache.cast<T>();
            return Timestamp{};
          }
          auto parsed = parsePortText<T>(slot->raw, slot->info);
          if (!parsed) {
            return nonstd::make_unexpected(std::move(parsed.error()));
          }
          if constexpr (std::is_copy_constructible_v<T>) {
            literal.cache = Any(*parsed);
            literal.cache_type = typeid(T);
          }
          destination = std::move(*parsed);
          return Timestamp{};
        }
        if (literal.cache.convertTo(destination) == detail::CastError::OK) {
          return Timestamp{};
        }
      }
    } catch (std::exception& err) {
      if (slot->mode != detail::PortSlot::Mode::LITERAL) {
        throw;
      }
      return nonstd::make_unexpected(StrCat("getInput(): ", err.what()));
    }
  }

  // General path, for nodes built by hand and ports read in constructors.
  const Any* default_any = nullptr;
  auto raw = rawInputText(key, &default_any);
  if (!raw) {
    return nonstd::make_unexpected(std::move(raw.error()));
  }
  const PortInfo* info = nullptr;
  if (const TreeNodeManifest* manifest = configManifest()) {
    auto it = manifest->ports.find(std::string(key));
    if (it != manifest->ports.end()) {
      info = &it->second;
    }
  }
  if (default_any != nullptr) {
    destination = default_any->cast<T>();
    return Timestamp{};
  }
  StringView remapped;
  // "=" too is the port's own entry, as on the resolved path above.
  if (!detail::remappedKey(key, *raw, remapped)) {
    auto parsed = parsePortText<T>(*raw, info);
    if (!parsed) {
      return nonstd::make_unexpected(std::move(parsed.error()));
    }
    try {
      destination = std::move(*parsed);
    } catch (std::exception& err) {
      return nonstd::make_unexpected(StrCat("getInput(): ", err.what()));
    }
    return Timestamp{};
  }
  auto bb_key = getRemappedKey(key, *raw);
  if (!configBlackboard()) {
    return nonstd::make_unexpected(
        std::string("getInput(): trying to access an invalid Blackboard"));
  }
  try {
    auto entry = lookupEntry(key, *bb_key);
    if (!entry) {
      return nonstd::make_unexpected(
          StrCat("getInput() failed because it was unable to find the key [", key,
                 "] remapped to [", *bb_key, "]"));
    }
    return readEntryInto(*entry, info, key, *bb_key, destination);
  } catch (const detail::EntryHeldHereError&) {
    throw;
  } catch (std::exception& err) {
    return nonstd::make_unexpected(std::string(err.what()));
  }
}

template <typename T>
Result TreeNode::setOutput(StringView key, const T& value) {
  if constexpr (std::is_same_v<T, Any>) {
    checkSetOutputOfAny(key);
  }
  const detail::PortSlot* slot = findSlot(key);
  if (slot != nullptr && slot->entry_output && slot->ref.current()) {
    Blackboard::Entry& entry = *slot->ref.entry;
    if (detail::assignEntryFast(entry, value)) {
      return {};
    }
    // Locks the entry again rather than being handed the fast path's lock:
    // the lock's address, taken by a call, would keep it on the stack in
    // every node's tick (6 instructions on port_int/1).
    assignSlow(entry, slot->key, value);
    return {};
  }
  return writeUnresolvedSlow(key, value);
}

template <typename T>
Result TreeNode::readInputSlow(StringView key, T& destination) const {
  auto res = getInputStamped(key, destination);
  if (!res) {
    return nonstd::make_unexpected(std::move(res.error()));
  }
  return {};
}

template <typename T>
void TreeNode::readInputSlow(StringView key, Expected<T>& result) const {
  auto res = getInputStamped(key, *result);
  if (!res) {
    result = nonstd::make_unexpected(std::move(res.error()));
  }
}

template <typename T>
TreeNode::BoxedOutput TreeNode::boxOutput(const T& value) {
  if constexpr (std::is_same_v<T, Any>) {
    return {Any(value), value.type(), detail::WriteOrigin::ANY, &makeInfoFor<Any>};
  } else if constexpr (std::is_constructible_v<StringView, T>) {
    return {Any(std::string(StringView(value))), typeid(std::string),
            detail::textOrigin<T>(), &makeInfoFor<std::string>};
  } else if constexpr (std::is_arithmetic_v<T>) {
    return {Any(value), typeid(T), detail::WriteOrigin::ARITHMETIC, &makeInfoFor<T>};
  } else {
    return {Any(value), typeid(T), detail::WriteOrigin::OTHER, &makeInfoFor<T>};
  }
}

template <typename T>
void TreeNode::assignSlow(Blackboard::Entry& entry, StringView bb_key,
                          const T& value) const {
  BoxedOutput out = boxOutput(value);
  std::unique_lock<EntryMutex> lock(entry.entry_mutex);
  // A type conflict prints the node's blackboard, as its set() does (04 §6.4).
  Blackboard::assignToEntry(lock, *configBlackboard(), entry, std::string(bb_key),
                            std::move(out.value), out.type, out.origin, out.make_info);
}

template <typename T>
Result TreeNode::writeUnresolvedSlow(StringView key, const T& value) {
  BoxedOutput out = boxOutput(value);
  return writeOutputSlow(key, std::move(out.value), out.type, out.origin, out.make_info,
                         std::is_same_v<T, Any>);
}

/// Fills `config` with "{=}" for every port of T (for nodes built by hand).
template <typename T>
inline void assignDefaultRemapping(NodeConfig& config) {
  for (const auto& it : getProvidedPorts<T>()) {
    const auto& port_name = it.first;
    const auto direction = it.second.direction();
    if (direction != PortDirection::OUTPUT) {
      config.input_ports[port_name] = "{=}";
    }
    if (direction != PortDirection::INPUT) {
      config.output_ports[port_name] = "{=}";
    }
  }
}

}  // namespace BT
