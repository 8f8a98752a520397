// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Groot2Publisher: sockets, threads and request dispatch. The hooks live in
// hook_registry.cpp, the blackboard request in blackboard_dump.cpp.
#include "behaviortree_cpp/loggers/groot2_publisher.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <iterator>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <zmq.hpp>

#include "behaviortree_cpp/utils/entry_mutex.h"
#include "behaviortree_cpp/xml_parsing.h"
#include "groot2/blackboard_dump.h"
#include "groot2/hook_registry.h"
#include "json/json_depth.h"
#include "loggers/btlog_format.h"
#include "node/tree_context.h"
#include "util/start_thread.h"
#include "util/strings.h"
#include "util/utf8.h"

namespace BT {

namespace {

constexpr size_t kMaxRecordedTransitions = 1000;

// A zmq::error_t, as 4.x threw for a port in use (callers catch it and try
// another port, by num()), whose what() says what failed: ZeroMQ's own text
// is only "Address already in use" or "Too many open files".
class NamedZmqError : public zmq::error_t {
 public:
  NamedZmqError(int error, std::string message)
      : zmq::error_t(error), message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

void bindToPort(zmq::socket_t& socket, unsigned port, const char* role) {
  try {
    socket.bind("tcp://*:" + std::to_string(port));
  } catch (const zmq::error_t& err) {
    throw NamedZmqError(err.num(), StrCat("Groot2Publisher: cannot bind its ", role,
                                          " socket to TCP port ", std::to_string(port),
                                          ": ", err.what()));
  }
}
// Larger requests are dropped by ZeroMQ itself (the peer is disconnected).
constexpr int64_t kMaxRequestBytes = 16 * 1024 * 1024;
constexpr int64_t kMaxSubscriptionBytes = 256;

// A hook request (I, R, U) is a hook object or an array of them, a few
// hundred bytes each. One that is larger than the tree's hooks could fill, or
// nested deeper than any hook, is refused before nlohmann builds it (≈75
// bytes of memory per byte of `[[[...`: a 15 MiB request held the server
// thread for seconds, every other client waited, and the heartbeat, which
// hears no request meanwhile, released the breakpoints of a live client).
constexpr size_t kHookRequestBytesPerHook = 1024;
constexpr size_t kMinHookRequestLimit = 64 * 1024;
constexpr int kMaxHookRequestNesting = 16;

// How long a `B` request waits, in all, for entries another thread holds
// locked. The tick thread may hold one for as long as it stays at a
// breakpoint (a LockedPtr kept across a child's tick): waiting for it, the
// server answered no `U` that would release it.
constexpr std::chrono::milliseconds kBlackboardLockWait(100);

// The heartbeat takes the client for alive while the server answers a
// request, for at most this long: no handler should wait for the tick
// thread, but one that did (a user's JSON converter taking a lock a node
// holds at a breakpoint) would otherwise hold the breakpoint for good.
constexpr int64_t kLongestRequestMs = 60 * 1000;

nlohmann::json parseHookRequest(const std::string& text, size_t uid_slots) {
  // Two positions (pre, post) per node.
  const size_t limit =
      std::max(kMinHookRequestLimit, 2 * uid_slots * kHookRequestBytesPerHook);
  if (text.size() > limit) {
    throw std::runtime_error(StrCat("hook request of ", std::to_string(text.size()),
                                    " bytes refused: at most ", std::to_string(limit),
                                    " for this tree"));
  }
  if (const auto at = detail::firstJsonNestingBeyond(text, kMaxHookRequestNesting)) {
    throw std::runtime_error(StrCat("hook request refused: nested deeper than ",
                                    std::to_string(kMaxHookRequestNesting),
                                    " levels at byte ", std::to_string(*at + 1)));
  }
  return nlohmann::json::parse(text);
}

using Parts = std::vector<std::string>;

int64_t steadyNowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int64_t toMicroseconds(Duration d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
}

// A reason quotes what it refuses (nlohmann's parse error quotes what it read
// of the token): a 15 MB unterminated JSON string came back whole. The text is
// cut on a character boundary.
constexpr size_t kMaxErrorReplyBytes = 1024;

// The message is UTF-8 (12 §9.3), even where it quotes the request's bytes
// (nlohmann's parse error shows the bad byte itself: "last read: '"\xff'").
Parts errorReply(const std::string& raw_message) {
  const std::string message = detail::withValidUtf8(raw_message);
  if (message.size() <= kMaxErrorReplyBytes) {
    return {"error", message};
  }
  size_t cut = kMaxErrorReplyBytes;
  while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) {
    cut--;  // a UTF-8 continuation byte: the character starts before it
  }
  return {"error", message.substr(0, cut) + "... (" +
                       std::to_string(message.size() - cut) + " more bytes)"};
}

// A signal handled on a thread interrupts its ZeroMQ send or receive with
// EINTR before the frame is taken (a send keeps its message), so the call
// is made again: a program's timer signal or SIGCHLD lost a reply (the
// client waited for its timeout) or let a tick pass a hook.
template <typename Call>
auto retryInterrupted(Call&& call) -> decltype(call()) {
  while (true) {
    try {
      return call();
    } catch (const zmq::error_t& err) {
      if (err.num() != EINTR) {
        throw;
      }
    }
  }
}

// A ZeroMQ context whose termination must not be waited for when a socket's
// creation failed inside libzmq: a std::bad_alloc thrown through zmq_socket()
// leaves a socket half registered that nothing can close, and zmq_ctx_term()
// waits for every socket to close, so the failed constructor hung for good.
// Such a context is leaked instead (its reaper thread stays, idle).
struct AbandonableContext {
  std::unique_ptr<zmq::context_t> context = std::make_unique<zmq::context_t>();
  bool abandoned = false;

  AbandonableContext() = default;
  AbandonableContext(const AbandonableContext&) = delete;
  AbandonableContext& operator=(const AbandonableContext&) = delete;
  ~AbandonableContext() {
    if (abandoned) {
      static_cast<void>(
          context.release());  // NOLINT(bugprone-unused-return-value): leaked
    }
  }

  zmq::socket_t openSocket(zmq::socket_type type) {
    errno = 0;  // as for the context (see the constructor): no stale code
    try {
      return zmq::socket_t(*context, type);
    } catch (const std::bad_alloc&) {
      abandoned = true;
      throw;
    }
  }
};

// One whole message. False when its first frame did not come within the
// receive timeout (ZeroMQ delivers the frames of a message together, so a
// later frame never times out). Unlike zmq::recv_multipart, an EINTR on a
// later frame does not leave the rest to be read as another message.
bool receiveMessage(zmq::socket_t& socket, std::vector<zmq::message_t>& message) {
  message.clear();
  while (true) {
    zmq::message_t frame;
    if (!retryInterrupted([&] { return socket.recv(frame, zmq::recv_flags::none); })) {
      return false;
    }
    const bool more = frame.more();
    try {
      message.push_back(std::move(frame));
    } catch (const std::bad_alloc&) {
      // The rest of this message is read and dropped: left in the socket,
      // its frames were taken for the next message.
      for (bool rest = more; rest;) {
        zmq::message_t dropped;
        if (!retryInterrupted(
                [&] { return socket.recv(dropped, zmq::recv_flags::none); })) {
          break;
        }
        rest = dropped.more();
      }
      throw;
    }
    if (!more) {
      return true;
    }
  }
}

struct RecordedTransition {
  int64_t time_us;
  uint16_t uid;
  NodeStatus status;
};

}  // namespace

struct Groot2Publisher::PImpl {
  std::string tree_xml;
  Monitor::TreeUniqueUUID tree_uuid{};

  // Status buffer (3 bytes per node) and the transition recorder, written by
  // the tick thread, read by the server thread.
  EntryMutex status_mutex;
  std::string status_buffer;
  std::vector<int32_t> status_offset_by_uid;  // -1: not in the buffer
  bool recording = false;
  int64_t record_start_us = 0;
  std::vector<RecordedTransition> recorded;  // a ring of kMaxRecordedTransitions
  size_t recorded_next = 0;

  // Nodes by UID, for hooks; a destroyed node is forgotten.
  std::mutex nodes_mutex;
  std::vector<TreeNode*> node_by_uid;

  detail::NamedBlackboards blackboards;
  std::shared_ptr<detail::HookRegistry> hooks;

  // The context outlives the sockets; one that a socket's creation left
  // unusable is never terminated (see AbandonableContext).
  AbandonableContext zmq_context;
  zmq::socket_t server = zmq_context.openSocket(zmq::socket_type::router);
  zmq::socket_t publisher = zmq_context.openSocket(zmq::socket_type::pub);
  std::mutex publisher_mutex;

  std::atomic<int64_t> last_request_ms{steadyNowMs()};
  // When the server thread started answering the request it is on, or -1.
  std::atomic<int64_t> handling_since_ms{-1};
  std::atomic<int64_t> max_heartbeat_ms{5000};
  std::mutex heartbeat_mutex;
  std::condition_variable heartbeat_cv;
  bool stopping = false;
  std::thread server_thread;
  std::thread heartbeat_thread;
  /// Stops and joins the threads (those that were started) and closes the
  /// sockets: the destructor, or a constructor that failed half way.
  void stop();

  // On the publisher's time line, which the transitions' stamps are on: the
  // tree's clock now, or after Tree::setClock() the new one, shifted.
  const Groot2Publisher* owner = nullptr;
  int64_t nowUs() const {
    return toMicroseconds(owner->currentTime().time_since_epoch());
  }

  bool announceBreakpoint(uint16_t uid) {
    const Monitor::RequestHeader header(Monitor::BREAKPOINT_REACHED);
    const std::string head = Monitor::SerializeHeader(header);
    const std::string body = std::to_string(uid);
    std::lock_guard<std::mutex> lock(publisher_mutex);
    try {
      if (!retryInterrupted([&] {
            return publisher.send(zmq::buffer(head), zmq::send_flags::sndmore);
          })) {
        return false;
      }
      return retryInterrupted(
                 [&] { return publisher.send(zmq::buffer(body), zmq::send_flags::none); })
          .has_value();
    } catch (const zmq::error_t&) {
      return false;
    }
  }

  bool withNode(uint16_t uid, const std::function<void(TreeNode&)>& action) {
    std::lock_guard<std::mutex> lock(nodes_mutex);
    if (uid >= node_by_uid.size() || node_by_uid[uid] == nullptr) {
      return false;
    }
    action(*node_by_uid[uid]);
    return true;
  }

  std::string takeTransitions() {
    std::string out;
    std::lock_guard<EntryMutex> lock(status_mutex);
    const size_t count = std::min(recorded.size(), kMaxRecordedTransitions);
    out.resize(count * detail::kTransitionRecordSize);
    // Oldest first: when the ring is full, the oldest is at recorded_next.
    const size_t first = recorded.size() < kMaxRecordedTransitions ? 0 : recorded_next;
    for (size_t i = 0; i < count; i++) {
      const RecordedTransition& t = recorded[(first + i) % count];
      detail::writeTransitionRecord(
          reinterpret_cast<unsigned char*>(&out[i * detail::kTransitionRecordSize]),
          static_cast<uint64_t>(std::max<int64_t>(t.time_us, 0)), t.uid, t.status);
    }
    recorded.clear();
    recorded_next = 0;
    return out;
  }

  Parts toggleRecording(const std::string& command, const Parts& reply_head) {
    if (command == "start") {
      {
        std::lock_guard<EntryMutex> lock(status_mutex);
        record_start_us = nowUs();
        recorded.clear();
        recorded_next = 0;
        recording = true;
      }
      const auto wall_us =
          toMicroseconds(std::chrono::system_clock::now().time_since_epoch());
      return {reply_head[0], std::to_string(wall_us)};
    }
    if (command == "stop") {
      std::lock_guard<EntryMutex> lock(status_mutex);
      recording = false;
    }
    return reply_head;
  }

  Parts handle(const std::vector<zmq::message_t>& request) {
    if (request[0].size() != Monitor::RequestHeader::size()) {
      return errorReply("wrong request header");
    }
    // The protocol byte is not checked: 4.x clients may send anything there.
    const Monitor::RequestHeader header =
        Monitor::DeserializeRequestHeader(request[0].to_string());
    Monitor::ReplyHeader reply_header;
    reply_header.request = header;
    reply_header.request.protocol = Monitor::kProtocolID;
    reply_header.tree_id = tree_uuid;
    const Parts head{Monitor::SerializeHeader(reply_header)};

    const auto payload = [&request]() -> std::string {
      if (request.size() != 2) {
        throw std::runtime_error("must be 2 parts message");
      }
      return request[1].to_string();
    };

    try {
      switch (header.type) {
        case Monitor::FULLTREE:
          return {head[0], tree_xml};
        case Monitor::STATUS: {
          std::lock_guard<EntryMutex> lock(status_mutex);
          return {head[0], status_buffer};
        }
        case Monitor::BLACKBOARD: {
          const auto doc =
              detail::dumpBlackboards(payload(), blackboards, kBlackboardLockWait);
          const std::vector<uint8_t> packed = nlohmann::json::to_msgpack(doc);
          return {head[0], std::string(packed.begin(), packed.end())};
        }
        case Monitor::HOOK_INSERT:
          hooks->insert(parseHookRequest(payload(), status_offset_by_uid.size()));
          return head;
        case Monitor::HOOK_REMOVE:
          hooks->remove(parseHookRequest(payload(), status_offset_by_uid.size()));
          return head;
        case Monitor::BREAKPOINT_UNLOCK:
          hooks->unlock(parseHookRequest(payload(), status_offset_by_uid.size()));
          return head;
        case Monitor::HOOKS_DUMP:
          return {head[0], hooks->dump().dump()};
        case Monitor::REMOVE_ALL_HOOKS:
          hooks->removeAll();
          return head;
        case Monitor::DISABLE_ALL_HOOKS:
          hooks->disableAll();
          return head;
        case Monitor::TOGGLE_RECORDING:
          return toggleRecording(payload(), head);
        case Monitor::GET_TRANSITIONS:
          return {head[0], takeTransitions()};
        default:
          return errorReply("Request not recognized");
      }
    } catch (const std::exception& err) {
      return errorReply(err.what());
    }
  }

  // While this scope lives, the heartbeat takes the client for alive (up to
  // kLongestRequestMs); its delay counts from the end. The stamp is stored
  // before the start is cleared, and the heartbeat reads them in the other
  // order: it never sees neither.
  class BusyScope {
   public:
    explicit BusyScope(PImpl& impl) : impl_(impl) {
      impl_.handling_since_ms.store(steadyNowMs());
    }
    ~BusyScope() {
      impl_.last_request_ms.store(steadyNowMs());
      impl_.handling_since_ms.store(-1);
    }
    BusyScope(const BusyScope&) = delete;
    BusyScope& operator=(const BusyScope&) = delete;

   private:
    PImpl& impl_;
  };

  // The request socket is a ROUTER doing the REP envelope by hand: a libzmq
  // REP socket loses its next reply after a request without an empty
  // delimiter from a peer that is already gone (raw TCP garbage is taken for
  // a ZMTP 1.0 peer and delivers such messages). Same wire format for REQ.
  void serve() {
    // Kept across requests: its room is reused (no allocation per request).
    std::vector<zmq::message_t> message;
    while (true) {
      // The envelope's frames (up to the empty delimiter), once found.
      size_t envelope_frames = 0;
      try {
        if (!receiveMessage(server, message)) {
          continue;  // receive timeout: check again
        }
        // [routing id, more envelope frames..., empty delimiter, request...]
        const auto delimiter =
            std::find_if(message.begin(), message.end(),
                         [](const zmq::message_t& frame) { return frame.size() == 0; });
        if (delimiter == message.begin() || delimiter == message.end()) {
          continue;  // not from a REQ socket: dropped (as REP does)
        }
        envelope_frames =
            static_cast<size_t>(std::distance(message.begin(), delimiter)) + 1;
        std::vector<zmq::message_t> request;
        for (auto it = std::next(delimiter); it != message.end(); ++it) {
          request.push_back(std::move(*it));
        }
        message.erase(std::next(delimiter), message.end());
        last_request_ms.store(steadyNowMs());
        if (request.empty()) {
          continue;
        }
        // The requests that queue up meanwhile are not heard: the client
        // counts as alive while a request is answered (a `B` of a large
        // blackboard takes seconds), and the delay runs from the reply.
        const BusyScope busy(*this);
        sendReply(message, handle(request));
      } catch (const zmq::error_t& err) {
        if (err.num() == ETERM) {
          return;  // the context is shutting down
        }
        if (err.num() == ENOMEM && envelope_frames > 0 &&
            envelope_frames <= message.size()) {
          sendOutOfMemoryReply(message,
                               envelope_frames);  // ZeroMQ's own allocation failed
        }
      } catch (const std::exception&) {
        // Out of memory for a request: it costs that request, answered with
        // an error when its envelope is known (a REQ client waits for a
        // reply); an escape from this thread ended the program.
        if (envelope_frames > 0 && envelope_frames <= message.size()) {
          sendOutOfMemoryReply(message, envelope_frames);
        }
      }
    }
  }

  // Static frames: nothing to allocate but ZeroMQ's own small messages.
  void sendOutOfMemoryReply(std::vector<zmq::message_t>& message,
                            size_t envelope_frames) noexcept {
    if (message.empty() || message[0].size() == 0) {
      return;  // the envelope went out with a reply already (a send empties a frame)
    }
    try {
      for (size_t i = 0; i < envelope_frames; i++) {
        retryInterrupted(
            [&] { return server.send(message[i], zmq::send_flags::sndmore); });
      }
      static constexpr char kError[] = "error";
      static constexpr char kReason[] = "out of memory";
      retryInterrupted([&] {
        return server.send(zmq::const_buffer(kError, sizeof(kError) - 1),
                           zmq::send_flags::sndmore);
      });
      retryInterrupted([&] {
        return server.send(zmq::const_buffer(kReason, sizeof(kReason) - 1),
                           zmq::send_flags::none);
      });
    } catch (...) {  // NOLINT(bugprone-empty-catch): the client's timeout covers it
    }
  }

  // A ROUTER drops a reply to a peer that is gone; it does not block. The
  // reply's frames are made before the first is sent: out of memory for one
  // (a large tree or blackboard), nothing has gone out and the request gets
  // the out-of-memory reply. A send that fails once frames went out ends the
  // message with an empty frame: left open, the next reply's frames were
  // appended to it, for the wrong client.
  void sendReply(std::vector<zmq::message_t>& envelope, const Parts& parts) {
    std::vector<zmq::message_t> frames;
    frames.reserve(parts.size());
    for (const std::string& part : parts) {
      frames.emplace_back(part.data(), part.size());
    }
    bool open = false;
    try {
      for (zmq::message_t& frame : envelope) {
        retryInterrupted([&] { return server.send(frame, zmq::send_flags::sndmore); });
        open = true;
      }
      for (size_t i = 0; i < frames.size(); i++) {
        const bool last = i + 1 == frames.size();
        retryInterrupted([&] {
          return server.send(frames[i],
                             last ? zmq::send_flags::none : zmq::send_flags::sndmore);
        });
        open = !last;
      }
    } catch (...) {
      if (open) {
        try {
          zmq::message_t end;
          retryInterrupted([&] { return server.send(end, zmq::send_flags::none); });
        } catch (...) {  // NOLINT(bugprone-empty-catch): nothing else can close it
        }
      }
      throw;
    }
  }

  void heartbeat() {
    bool alive = true;
    std::unique_lock<std::mutex> lock(heartbeat_mutex);
    while (!stopping) {
      heartbeat_cv.wait_for(lock, std::chrono::milliseconds(10));
      const auto client_alive = [this] {
        // A delay of 0 disables every hook, also during a request. `since`
        // is read before the stamp (see BusyScope).
        const int64_t delay = max_heartbeat_ms.load();
        const int64_t since = handling_since_ms.load();
        const int64_t now = steadyNowMs();
        return (since >= 0 && delay > 0 && now - since < kLongestRequestMs) ||
               now - last_request_ms.load() < delay;
      };
      const bool now_alive = client_alive();
      // While the client is gone, every period: a hook inserted meanwhile
      // (a request, then silence longer than the delay; or any request when
      // the delay is 0) is disabled too. Acting only on the change, such a
      // breakpoint paused the tree for good.
      // The registry asks again under its lock: an `I` arriving after the
      // check above was disabled for one period.
      if (now_alive != alive || !now_alive) {
        alive = hooks->setClientAlive(client_alive);
      }
    }
  }
};

Groot2Publisher::Groot2Publisher(const BT::Tree& tree, unsigned server_port)
    : _p([] {
        // The PImpl makes the ZeroMQ context and the two sockets. errno is
        // what a failed zmq_ctx_new() leaves (see below): cleared, it cannot
        // be a stale code of earlier work ("Resource temporarily unavailable").
        errno = 0;
        try {
          return std::make_unique<PImpl>();
        } catch (const zmq::error_t& error) {
          // A zmq_ctx_new() whose allocation failed sets no errno: its
          // error_t read "Success".
          const int code = error.num() != 0 ? error.num() : ENOMEM;
          throw NamedZmqError(code, StrCat("Groot2Publisher: cannot create its ZeroMQ "
                                           "context and sockets: ",
                                           zmq_strerror(code)));
        }
      }()) {
  // The server takes server_port and the publisher the next one: both must
  // be TCP ports (a larger value was silently cut to 16 bits by the socket).
  if (server_port == 0 || server_port > 65534) {
    throw LogicError("Groot2Publisher: port ", std::to_string(server_port),
                     " cannot be used: it and the next one must be TCP ports (1 to 65535)");
  }
  _p->tree_xml = detail::writeTreeXmlForObservers(tree);
  _p->owner = this;

  uint16_t max_uid = 0;
  tree.applyVisitor(
      [&max_uid](const TreeNode* node) { max_uid = std::max(max_uid, node->UID()); });
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      max_uid = std::max(max_uid, node->UID());
    }
  }
  _p->status_offset_by_uid.assign(size_t(max_uid) + 1, -1);
  _p->node_by_uid.assign(size_t(max_uid) + 1, nullptr);
  for (const auto& subtree : tree.subtrees) {
    for (const auto& node : subtree->nodes) {
      const uint16_t uid = node->UID();
      _p->status_offset_by_uid[uid] = static_cast<int32_t>(_p->status_buffer.size());
      _p->status_buffer.push_back(static_cast<char>(uid & 0xFF));
      _p->status_buffer.push_back(static_cast<char>(uid >> 8));
      _p->status_buffer.push_back(0);
      _p->node_by_uid[uid] = node.get();
    }
    const std::string& name =
        subtree->instance_name.empty() ? subtree->tree_ID : subtree->instance_name;
    _p->blackboards.emplace_back(name, subtree->blackboard);
  }
  _p->recorded.reserve(kMaxRecordedTransitions);

  PImpl* impl = _p.get();
  _p->hooks = std::make_shared<detail::HookRegistry>(
      [impl](uint16_t uid, const std::function<void(TreeNode&)>& action) {
        return impl->withNode(uid, action);
      },
      [impl](uint16_t uid) { return impl->announceBreakpoint(uid); });

  for (zmq::socket_t* socket : {&_p->server, &_p->publisher}) {
    socket->set(zmq::sockopt::linger, 0);
    socket->set(zmq::sockopt::rcvtimeo, 100);
    socket->set(zmq::sockopt::sndtimeo, 1000);
  }
  _p->server.set(zmq::sockopt::maxmsgsize, kMaxRequestBytes);
  // What a PUB socket receives is subscriptions (Groot2 sends one, empty;
  // the limit is on a frame: a topic and its one-byte prefix),
  // processed inside the tick thread's send of a breakpoint: unbounded, one
  // peer's 17 MB subscription took seconds of that tick and a GB of memory.
  _p->publisher.set(zmq::sockopt::maxmsgsize, kMaxSubscriptionBytes);
  // A port in use throws zmq::error_t (EADDRINUSE), as in 4.x: callers
  // catch it to try another port.
  bindToPort(_p->server, server_port, "server (request/reply)");
  bindToPort(_p->publisher, server_port + 1, "publisher");

  _p->tree_uuid = Monitor::CreateRandomUUID();
  try {
    _p->server_thread =
        detail::startThread("Groot2Publisher", "server", [impl] { impl->serve(); });
    _p->heartbeat_thread = detail::startThread("Groot2Publisher", "heartbeat",
                                               [impl] { impl->heartbeat(); });
    enableTransitionToIdle(true);
    subscribeToTreeChanges(tree.rootNode());
  } catch (...) {
    // No destructor runs for a publisher whose constructor threw: the
    // server thread left running in its std::thread ended the program
    // (std::terminate) when the heartbeat's could not be started.
    _p->stop();
    unsubscribeFromTreeChanges();
    throw;
  }
}

void Groot2Publisher::PImpl::stop() {
  // Releases a blocked breakpoint and waits for running hooks first: the
  // tick thread must not be left waiting on a publisher that is gone.
  hooks->close();
  {
    std::lock_guard<std::mutex> lock(heartbeat_mutex);
    stopping = true;
  }
  heartbeat_cv.notify_all();
  if (heartbeat_thread.joinable()) {
    heartbeat_thread.join();
  }
  zmq_context.context->shutdown();  // the server's recv returns ETERM
  if (server_thread.joinable()) {
    server_thread.join();
  }
  server.close();
  publisher.close();
}

Groot2Publisher::~Groot2Publisher() {
  unsubscribeFromTreeChanges();
  _p->stop();
}

void Groot2Publisher::setMaxHeartbeatDelay(std::chrono::milliseconds delay) {
  _p->max_heartbeat_ms.store(delay.count());
}

std::chrono::milliseconds Groot2Publisher::maxHeartbeatDelay() const {
  return std::chrono::milliseconds(_p->max_heartbeat_ms.load());
}

void Groot2Publisher::callback(Duration timestamp, const TreeNode& node,
                               NodeStatus prev_status, NodeStatus status) {
  const uint16_t uid = node.UID();
  std::lock_guard<EntryMutex> lock(_p->status_mutex);
  if (uid < _p->status_offset_by_uid.size() && _p->status_offset_by_uid[uid] >= 0) {
    // IDLE is sent as 10 + the previous status, so Groot2 can show what a
    // node did last (11 = halted while RUNNING).
    const int code = status == NodeStatus::IDLE ? 10 + static_cast<int>(prev_status)
                                                : static_cast<int>(status);
    _p->status_buffer[size_t(_p->status_offset_by_uid[uid]) + 2] =
        static_cast<char>(code);
  }
  if (_p->recording) {
    RecordedTransition t{toMicroseconds(timestamp) - _p->record_start_us, uid, status};
    if (_p->recorded.size() < kMaxRecordedTransitions) {
      _p->recorded.push_back(t);
    } else {
      _p->recorded[_p->recorded_next] = t;  // drop the oldest
    }
    _p->recorded_next = (_p->recorded_next + 1) % kMaxRecordedTransitions;
  }
}

void Groot2Publisher::flush() {}

void Groot2Publisher::nodeDestroyed(const TreeNode& node) {
  std::lock_guard<std::mutex> lock(_p->nodes_mutex);
  for (TreeNode*& entry : _p->node_by_uid) {
    if (entry == &node) {
      entry = nullptr;
    }
  }
}

}  // namespace BT
