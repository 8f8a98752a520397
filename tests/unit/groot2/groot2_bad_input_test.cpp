// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Groot2Publisher robustness: malformed headers and payloads get the error
// replies of the protocol, clients that vanish, raw TCP garbage and
// oversized messages are survived, and the server keeps serving after each.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>

#include "groot2_client.h"
#include "util/utf8.h"

using BT::NodeStatus;
using canopy_test::mainTree;
using namespace groot2_test;

namespace {

class Groot2BadInput : public Groot2Fixture {
 protected:
  void SetUp() override {
    load(mainTree(R"(
  <Fallback>
    <SyncAction name="primary"/>
    <SyncAction name="backup"/>
  </Fallback>)"));
  }

  /// The server still answers a valid request (on a fresh client if given).
  void expectStillServing(Client* other = nullptr) {
    Client& c = other != nullptr ? *other : *client;
    const Parts reply = c.request('S');
    ASSERT_EQ(reply.size(), 2u) << "the server stopped serving";
    EXPECT_EQ(reply[0].size(), 22u);
    EXPECT_EQ(reply[0][1], 'S');
    EXPECT_EQ(readU32(reply[0], 2), c.lastId());
    EXPECT_EQ(reply[1].size(), 3u * 3u);
  }

  void expectError(const Parts& reply, const std::string& message) {
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0], "error");
    EXPECT_EQ(reply[1], message);
  }

  std::string hook(const std::string& body) { return "{" + body + "}"; }
};

}  // namespace

TEST_F(Groot2BadInput, WrongHeaderSize_ErrorWrongRequestHeader) {
  for (const std::string& bad :
       {std::string("\x02S\x01", 3), std::string("\x02S\x01\x02\x03\x04\x05", 7),
        std::string(), std::string(22, 'T')}) {
    SCOPED_TRACE(bad.size());
    expectError(client->send({bad}), "wrong request header");
    // Also with a payload part.
    expectError(client->send({bad, "Main"}), "wrong request header");
    ASSERT_NO_FATAL_FAILURE(expectStillServing());
  }
}

TEST_F(Groot2BadInput, UnknownTypeLetter_ErrorRequestNotRecognized) {
  for (char type : {'Z', 's', 'N', '\0', '\xFF'}) {
    SCOPED_TRACE(int(type));
    expectError(client->request(type), "Request not recognized");
    expectError(client->request(type, "payload"), "Request not recognized");
    ASSERT_NO_FATAL_FAILURE(expectStillServing());
  }
}

TEST_F(Groot2BadInput, ProtocolByteNotChecked_ReplyStillUsesProtocol2) {
  const Parts reply = client->send({requestHeader('S', 77, 1)});
  ASSERT_EQ(reply.size(), 2u);
  EXPECT_EQ(byteAt(reply[0], 0), 2);
  EXPECT_EQ(readU32(reply[0], 2), 77u);
}

TEST_F(Groot2BadInput, PayloadTypesWithoutPayload_ErrorMustBeTwoParts) {
  for (char type : {'B', 'I', 'R', 'U', 'r'}) {
    SCOPED_TRACE(type);
    expectError(client->request(type), "must be 2 parts message");
    // Three parts is not two either.
    expectError(client->send({requestHeader(type, 1), "a", "b"}),
                "must be 2 parts message");
    ASSERT_NO_FATAL_FAILURE(expectStillServing());
  }
  // Surplus parts on a type without payload are ignored.
  const Parts reply = client->send({requestHeader('S', 5), "ignored", "also ignored"});
  ASSERT_EQ(reply.size(), 2u);
  EXPECT_EQ(reply[0][1], 'S');
}

TEST_F(Groot2BadInput, MalformedJson_ErrorIsTheParseErrorText) {
  for (char type : {'I', 'R', 'U'}) {
    for (const std::string& json : {std::string("{"), std::string("not json"),
                                    std::string(""), std::string("{\"uid\":}")}) {
      SCOPED_TRACE(std::string(1, type) + " " + json);
      const Parts reply = client->request(type, json);
      ASSERT_EQ(reply.size(), 2u);
      EXPECT_EQ(reply[0], "error");
      EXPECT_EQ(reply[1].rfind("[json.exception.parse_error", 0), 0u) << reply[1];
    }
  }
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
  EXPECT_EQ(client->request('D').at(1), "[]");
}

TEST_F(Groot2BadInput, HookWithMissingOrWrongFields_ErrorAndNothingInserted) {
  const std::string rest =
      R"("position":0,"mode":1,"enabled":true,"once":false,"desired_status":"FAILURE")";
  const Parts no_uid = client->request('I', hook(rest));
  ASSERT_EQ(no_uid.size(), 2u);
  EXPECT_EQ(no_uid[0], "error");
  EXPECT_NE(no_uid[1].find("key 'uid' not found"), std::string::npos) << no_uid[1];
  EXPECT_EQ(no_uid[1].rfind("[json.exception.out_of_range.403]", 0), 0u) << no_uid[1];

  expectError(client->request('I', hookJson(2, kPre, kReplace, "MAYBE")),
              "Cannot convert this to NodeStatus: MAYBE");
  expectError(client->request('I', hookJson(2, kPre, kReplace, "success")),
              "Cannot convert this to NodeStatus: success");

  // A wrong JSON type.
  const Parts wrong_type = client->request(
      'I', R"({"uid":"two","position":0,"mode":1,"enabled":true,"once":false,)"
           R"("desired_status":"FAILURE"})");
  ASSERT_EQ(wrong_type.size(), 2u);
  EXPECT_EQ(wrong_type[0], "error");
  EXPECT_EQ(wrong_type[1].rfind("[json.exception.type_error", 0), 0u) << wrong_type[1];

  // Not an object at all.
  const Parts scalar = client->request('I', "42");
  ASSERT_EQ(scalar.size(), 2u);
  EXPECT_EQ(scalar[0], "error");

  EXPECT_EQ(client->request('D').at(1), "[]");
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
  // The tree was not touched.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks, 1);
}

TEST_F(Groot2BadInput, HookNumbersThatAreNotIntegersInRange_ErrorAndNothingInserted) {
  const auto with_uid = [](const std::string& uid) {
    return R"({"uid":)" + uid +
           R"(,"position":0,"mode":1,"enabled":true,"once":false,"desired_status":"FAILURE"})";
  };
  // 1e30 as a double was cast to an integer unchecked (undefined behaviour);
  // 2.5 silently became 2.
  for (const char* bad : {"2.5", "1e30", "-1e30", "-1", "65536", "-0.5"}) {
    SCOPED_TRACE(bad);
    const Parts reply = client->request('I', with_uid(bad));
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0], "error");
    EXPECT_EQ(reply[1].rfind("hook uid must be an integer from 0 to 65535, not ", 0), 0u)
        << reply[1];
  }
  const Parts boolean = client->request('I', with_uid("true"));
  ASSERT_EQ(boolean.size(), 2u);
  EXPECT_EQ(boolean[1], "[json.exception.type_error.302] type must be number, but is boolean");
  expectError(client->request('I', R"({"uid":2,"position":0.5,"mode":1,"enabled":true,)"
                                   R"("once":false,"desired_status":"FAILURE"})"),
              "hook position must be 0 (pre) or 1 (post), not 0.5");
  expectError(client->request('R', R"({"uid":1e300,"position":0})"),
              "hook uid must be an integer from 0 to 65535, not 1e+300");
  EXPECT_EQ(client->request('D').at(1), "[]");

  // A number without a fraction is the integer it spells.
  const Parts whole = client->request('I', with_uid("2.0"));
  ASSERT_EQ(whole.size(), 1u) << whole.at(1);
  EXPECT_EQ(client->request('D').at(1),
            R"([{"desired_status":"FAILURE","enabled":true,"mode":1,"once":false,)"
            R"("position":0,"uid":2}])");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks, 0);
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
}

TEST_F(Groot2BadInput, HookArrayWithOneBadElement_ErrorAndNoneInserted) {
  // The first element is valid, the second is not: 4.10 installed the first.
  const std::string array = "[" + hookJson(2, kPre, kReplace, "FAILURE") + "," +
                            hookJson(3, kPre, kReplace, "BROKEN") + "]";
  expectError(client->request('I', array), "Cannot convert this to NodeStatus: BROKEN");
  EXPECT_EQ(client->request('D').at(1), "[]");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks, 1);

  // The same array made valid installs both.
  const std::string fixed = "[" + hookJson(2, kPre, kReplace, "FAILURE") + "," +
                            hookJson(3, kPre, kReplace, "FAILURE") + "]";
  ASSERT_EQ(client->request('I', fixed).size(), 1u);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks, 1);
}

TEST_F(Groot2BadInput, HookForUnknownNode_SuccessReplyAndNothingStored) {
  for (uint16_t uid : {uint16_t(0), uint16_t(99), uint16_t(65535)}) {
    SCOPED_TRACE(uid);
    const Parts reply = client->request('I', hookJson(uid, kPre, kBreakpoint, "FAILURE"));
    ASSERT_EQ(reply.size(), 1u);  // header only
    EXPECT_EQ(reply[0].size(), 22u);
    EXPECT_EQ(reply[0][1], 'I');
  }
  EXPECT_EQ(client->request('D').at(1), "[]");
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
}

TEST_F(Groot2BadInput, RemoveOrUnlockMissingHook_ErrorNodeIdNotFound) {
  // UID 2 exists but has no hook; 99 does not exist.
  for (uint16_t uid : {uint16_t(2), uint16_t(99)}) {
    SCOPED_TRACE(uid);
    const std::string id = std::to_string(uid);
    expectError(client->request('R', R"({"uid":)" + id + R"(,"position":0})"),
                "Node ID not found");
    expectError(client->request('U', R"({"uid":)" + id +
                                         R"(,"desired_status":"SUCCESS","position":0,)"
                                         R"("remove_when_done":false})"),
                "Node ID not found");
  }
  // A PRE hook does not answer for POST.
  ASSERT_EQ(client->request('I', hookJson(2, kPre, kReplace, "FAILURE")).size(), 1u);
  expectError(client->request('R', R"({"uid":2,"position":1})"), "Node ID not found");
  ASSERT_EQ(client->request('R', R"({"uid":2,"position":0})").size(), 1u);
  expectError(client->request('R', R"({"uid":2,"position":0})"), "Node ID not found");
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
}

TEST_F(Groot2BadInput, RecordingWithUnknownCommand_EmptySuccessReply) {
  const Parts reply = client->request('r', "pause");
  ASSERT_EQ(reply.size(), 1u);
  EXPECT_EQ(reply[0][1], 'r');
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(client->request('t').at(1), "");  // recording did not start
}

TEST_F(Groot2BadInput, BlackboardWithEmptyOrOddNames_NilReply) {
  for (const std::string& names :
       {std::string(""), std::string(";;;"), std::string("main")}) {
    SCOPED_TRACE(names);
    const Parts reply = client->request('B', names);
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[1], std::string(1, '\xC0'));
  }
}

// A name given many times, or millions of empty names, is the request of
// the name once (one string per name made a 15 MiB request of ';' cost
// about 640 MB).
TEST_F(Groot2BadInput, BlackboardWithNamesRepeatedOrEmpty_SameReplyAsTheNameOnce) {
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  const Parts once = client->request('B', "Main");
  ASSERT_EQ(once.size(), 2u);
  ASSERT_NE(once[1], std::string(1, '\xC0'));  // Main's blackboard, not nil
  std::string repeated = std::string(1 << 20, ';') + "Main";
  for (int i = 0; i < 1000; i++) {
    repeated += ";Main;;nonexistent";
  }
  const Parts many = client->request('B', repeated);
  ASSERT_EQ(many.size(), 2u);
  EXPECT_EQ(many[1], once[1]);
  expectStillServing();
}

// An error reply quotes at most about a kilobyte of its reason, cut where a
// character starts: nlohmann's parse error quotes the token it read, and a
// 100 kB unterminated string came back whole.
TEST_F(Groot2BadInput, ErrorReplyForAHugeBadPayload_IsCutOnACharacterBoundary) {
  for (const std::string& lead : {std::string("\""), std::string("\"a")}) {
    std::string payload = lead;
    for (int i = 0; i < 20000; i++) {  // 40 kB, under the hook request bound
      payload += "\xC3\xA9";  // é
    }
    const Parts reply = client->request('I', payload);
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0], "error");
    const std::string& text = reply[1];
    EXPECT_EQ(text.rfind("[json.exception.parse_error", 0), 0u) << text.substr(0, 80);
    EXPECT_LE(text.size(), 1100u);
    const size_t dots = text.rfind("... (");
    ASSERT_NE(dots, std::string::npos) << text.substr(text.size() - 40);
    EXPECT_EQ(text.substr(text.size() - 12), " more bytes)");
    // Every byte before the cut belongs to a whole character.
    for (size_t at = 0; at < dots;) {
      const auto byte = static_cast<unsigned char>(text[at]);
      const size_t length = byte < 0x80 ? 1 : BT::detail::utf8SequenceLength(text, at);
      ASSERT_NE(length, 0u) << "not UTF-8 at byte " << at;
      ASSERT_LE(at + length, dots) << "a character cut at byte " << at;
      at += length;
    }
  }
  expectStillServing();
}

// A hook request larger than the tree's hooks could fill, or nested deeper
// than any hook, is refused before it is parsed: 15 MiB of '[' held the
// server thread for seconds (about 2 GB under ASan), every other client
// waited and the heartbeat released a live client's breakpoints. The server
// answers at once and goes on serving; a valid array of hooks still works.
TEST_F(Groot2BadInput, HookRequestsTooLargeOrTooDeep_RefusedBeforeParsing) {
  for (const char type : {'I', 'R', 'U'}) {
    const Parts large = client->request(type, std::string(5 << 20, '['));
    expectError(large,
                "hook request of 5242880 bytes refused: at most 65536 for this tree");
    const Parts deep = client->request(type, std::string(17, '[') + std::string(17, ']'));
    expectError(deep, "hook request refused: nested deeper than 16 levels at byte 17");
  }
  // Brackets inside a string are not nesting: nlohmann reads it (and the
  // hook is refused for what it is).
  const Parts quoted = client->request('I', "\"" + std::string(100, '[') + "\"");
  ASSERT_EQ(quoted.size(), 2u);
  EXPECT_EQ(quoted[1].rfind("[json.exception.type_error", 0), 0u) << quoted[1];
  const std::string one =
      hook(R"("uid":2,"position":0,"mode":1,"enabled":true,"once":false,)"
           R"("desired_status":"FAILURE")");
  const Parts array = client->request('I', "[" + one + "," + one + "]");
  ASSERT_EQ(array.size(), 1u);
  EXPECT_EQ(array[0][1], 'I');
  expectStillServing();
}

// The reply's message is UTF-8 (12 §9.3): nlohmann's parse error quotes the
// byte it stopped at, and a payload that is not UTF-8 came back in it raw.
TEST_F(Groot2BadInput, ErrorReplyQuotingBytesThatAreNotUtf8_IsUtf8) {
  for (const std::string& payload :
       {std::string("\"\xFF\xFE"), std::string("{\"uid\xC3\"")}) {
    const Parts reply = client->request('I', payload);
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0], "error");
    const std::string& text = reply[1];
    EXPECT_EQ(text.rfind("[json.exception.parse_error", 0), 0u) << text;
    EXPECT_NE(text.find("\xEF\xBF\xBD"), std::string::npos) << text;  // U+FFFD
    for (size_t at = 0; at < text.size();) {
      const auto byte = static_cast<unsigned char>(text[at]);
      const size_t length = byte < 0x80 ? 1 : BT::detail::utf8SequenceLength(text, at);
      ASSERT_NE(length, 0u) << "not UTF-8 at byte " << at << ": " << text;
      at += length;
    }
  }
  expectStillServing();
}

// Requests made of random pieces: every type letter (and others), zero to
// three parts, payloads that are valid hook objects with one field changed,
// cut short, or random bytes. Every request gets a reply of the protocol (the
// header of its type, or "error" and a non-empty text), and afterwards the
// server and the tree work as before. Fixed seed: a failure reproduces.
TEST_F(Groot2BadInput, RandomRequests_EachAnsweredAndServerUnharmed) {
  std::mt19937 random(20261222);
  const auto pick = [&random](size_t n) { return static_cast<size_t>(random() % n); };
  const std::string letters("TSBIRUDAXrtN?\0\xFF", 15);
  const std::vector<std::string> fields{"uid", "position", "mode", "enabled", "once",
                                        "desired_status", "remove_when_done"};
  const std::vector<std::string> values{
      "0",     "1",    "2",      "3",     "65535", "65536", "-1",   "2.5",   "1e30",
      "true",  "null", "\"x\"",  "[]",    "{}",    "\"SUCCESS\"", "\"FAILURE\"",
      "\"SKIPPED\"", "\"RUNNING\"", "1e-300", "18446744073709551615"};
  const auto hook_object = [&] {
    std::string out = "{";
    for (size_t i = 0; i < fields.size(); i++) {
      if (pick(8) == 0) {
        continue;  // a missing field
      }
      std::string value;
      if (pick(3) == 0) {
        value = values[pick(values.size())];
      } else if (fields[i] == "desired_status") {
        value = "\"FAILURE\"";
      } else if (fields[i] == "enabled" || fields[i] == "once" ||
                 fields[i] == "remove_when_done") {
        value = pick(2) ? "true" : "false";
      } else if (fields[i] == "uid") {
        value = std::to_string(pick(5));
      } else if (fields[i] == "mode") {
        value = "1";  // mostly replace hooks (a random value may still be 0)
      } else {
        value = std::to_string(pick(2));
      }
      out += (out.size() > 1 ? "," : "") + ("\"" + fields[i] + "\":" + value);
    }
    return out + "}";
  };
  const auto payload = [&]() -> std::string {
    switch (pick(5)) {
      case 0: {
        std::string bytes(pick(64), '\0');
        for (char& c : bytes) {
          c = static_cast<char>(random());
        }
        return bytes;
      }
      case 1: {
        const std::string object = hook_object();
        return object.substr(0, pick(object.size() + 1));  // cut short
      }
      case 2:
        return "[" + hook_object() + "," + hook_object() + "]";
      case 3:
        return pick(2) ? "start" : "stop";
      default:
        return hook_object();
    }
  };

  int errors = 0;
  int successes = 0;
  for (int i = 0; i < 300; i++) {
    const char type = letters[pick(letters.size())];
    Parts request{requestHeader(type, static_cast<uint32_t>(i))};
    const size_t extra = pick(4);
    for (size_t p = 0; p < extra; p++) {
      request.push_back(payload());
    }
    SCOPED_TRACE("request " + std::to_string(i) + ", type " + std::to_string(int(type)) +
                 ", " + std::to_string(request.size()) + " parts" +
                 (request.size() > 1 ? ", first payload " + request[1] : std::string()));
    const Parts reply = client->send(request);
    ASSERT_FALSE(reply.empty()) << "no reply";
    if (reply[0] == "error") {
      ASSERT_EQ(reply.size(), 2u);
      EXPECT_FALSE(reply[1].empty());
      errors++;
    } else {
      ASSERT_EQ(reply[0].size(), 22u);
      EXPECT_EQ(reply[0][1], type);
      EXPECT_EQ(readU32(reply[0], 2), static_cast<uint32_t>(i));
      successes++;
    }
  }
  // Both kinds occurred: the generator reaches the handlers, not only the
  // header check.
  EXPECT_GT(errors, 30);
  EXPECT_GT(successes, 30);

  // Whatever hooks were valid go with 'A' (a breakpoint among them would
  // block a tick), and the tree ticks as if nothing had happened.
  ASSERT_EQ(client->request('A').size(), 1u);
  EXPECT_EQ(client->request('D').at(1), "[]");
  client->request('r', "stop");
  const int before = canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(canopy_test::findNode<canopy_test::SyncAction>(tree, "primary")->ticks,
            before + 1);
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
}

TEST_F(Groot2BadInput, ClientDisconnectsBeforeReply_NextClientServed) {
  for (int i = 0; i < 5; i++) {
    Client quitter(port);
    // Not waiting for the reply: send by hand, then close at once.
    zmq::socket_t socket(clientContext(), zmq::socket_type::req);
    socket.set(zmq::sockopt::linger, 0);
    socket.connect("tcp://127.0.0.1:" + std::to_string(port));
    ASSERT_TRUE(socket.send(zmq::buffer(requestHeader('T', i)), zmq::send_flags::none));
    socket.close();
    // The same with a client that had a conversation before.
    ASSERT_EQ(quitter.request('S').size(), 2u);
    quitter.close();
  }
  Client fresh(port);
  ASSERT_NO_FATAL_FAILURE(expectStillServing(&fresh));
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
}

TEST_F(Groot2BadInput, RawTcpGarbage_ZeroMqClientStillServed) {
  // Random bytes not starting with 0xFF are taken for a ZMTP 1.0 peer, whose
  // "messages" reach the request socket after the peer is gone: this once made
  // the server lose its next reply. Several rounds, as that depends on timing.
  std::mt19937 random(1234);
  const std::vector<size_t> sizes{1, 10, 64, 300, 4096, 20000};
  for (int round = 0; round < 24; round++) {
    const size_t size = sizes[round % sizes.size()];
    SCOPED_TRACE("round " + std::to_string(round) + ", " + std::to_string(size) +
                 " bytes");
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    std::string garbage(size, '\0');
    for (char& c : garbage) {
      c = static_cast<char>(random());
    }
    if (size == 64) {
      // A valid ZMTP 3 signature followed by nonsense.
      garbage.replace(0, 10, std::string("\xFF\0\0\0\0\0\0\0\x01\x7F", 10));
    }
    // The server may close the connection early: a short write is fine.
    EXPECT_GT(::send(fd, garbage.data(), garbage.size(), MSG_NOSIGNAL), 0);
    ::close(fd);
    ASSERT_NO_FATAL_FAILURE(expectStillServing());
  }
  Client fresh(port);
  ASSERT_NO_FATAL_FAILURE(expectStillServing(&fresh));
}

TEST_F(Groot2BadInput, DealerWithoutDelimiter_DroppedAndNextClientServed) {
  // A DEALER is served like a REQ when it frames the request the same way.
  zmq::socket_t dealer(clientContext(), zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  dealer.set(zmq::sockopt::rcvtimeo, 5000);
  dealer.connect("tcp://127.0.0.1:" + std::to_string(port));
  const std::string header = requestHeader('S', 42);
  ASSERT_TRUE(dealer.send(zmq::str_buffer(""), zmq::send_flags::sndmore));
  ASSERT_TRUE(dealer.send(zmq::buffer(header), zmq::send_flags::none));
  std::vector<zmq::message_t> reply;
  ASSERT_TRUE(zmq::recv_multipart(dealer, std::back_inserter(reply)));
  ASSERT_EQ(reply.size(), 3u);
  EXPECT_EQ(reply[0].size(), 0u);
  EXPECT_EQ(reply[1].size(), 22u);
  EXPECT_EQ(reply[2].size(), 9u);

  // Without the empty delimiter: no reply, and nothing else is disturbed.
  for (int i = 0; i < 5; i++) {
    zmq::socket_t rude(clientContext(), zmq::socket_type::dealer);
    rude.set(zmq::sockopt::linger, 200);
    rude.connect("tcp://127.0.0.1:" + std::to_string(port));
    ASSERT_TRUE(rude.send(zmq::buffer(header), zmq::send_flags::sndmore));
    ASSERT_TRUE(rude.send(zmq::str_buffer("x"), zmq::send_flags::none));
    rude.close();
    ASSERT_NO_FATAL_FAILURE(expectStillServing());
  }
  ASSERT_TRUE(dealer.send(zmq::str_buffer(""), zmq::send_flags::sndmore));
  ASSERT_TRUE(dealer.send(zmq::buffer(header), zmq::send_flags::none));
  reply.clear();
  ASSERT_TRUE(zmq::recv_multipart(dealer, std::back_inserter(reply)));
  EXPECT_EQ(reply.size(), 3u);
}

TEST_F(Groot2BadInput, OversizedMessage_DroppedAndServerKeepsServing) {
  // Above the 16 MiB limit: ZeroMQ drops it and disconnects the sender; no
  // reply ever comes (a short timeout keeps the test fast).
  Client big(port, 300);
  const std::string payload(16 * 1024 * 1024 + 1024, 'x');
  EXPECT_TRUE(big.request('B', payload).empty());
  big.close();
  ASSERT_NO_FATAL_FAILURE(expectStillServing());
  Client fresh(port);
  ASSERT_NO_FATAL_FAILURE(expectStillServing(&fresh));
  // Just under the limit is served.
  Client large(port);
  const Parts reply = large.request('B', std::string(16 * 1024 * 1024 - 1024, 'x'));
  ASSERT_EQ(reply.size(), 2u);
  EXPECT_EQ(reply[1], std::string(1, '\xC0'));
}

// A port outside 1..65534 (the publisher takes the next one too) is refused
// before any socket is bound; 4.10 let the socket cut 70000 to 4464.
TEST(Groot2PublisherPorts, RefusesAPortThatIsNotATcpPort) {
  BT::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(canopy_test::mainTree("<AlwaysSuccess/>"));
  for (unsigned port : {0u, 65535u, 70000u}) {
    try {
      BT::Groot2Publisher publisher(tree, port);
      FAIL() << "port " << port << " accepted";
    } catch (const BT::LogicError& error) {
      EXPECT_NE(std::string(error.what()).find("port " + std::to_string(port) + " cannot be used"),
                std::string::npos)
          << error.what();
    }
  }
}
