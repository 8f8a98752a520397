// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Groot2Publisher out of memory: a request its server thread cannot
// allocate for costs that request (answered with an error), not the
// program. The binary's operator new is counting_allocator's, which can
// fail every allocation of the other threads.
#include <gtest/gtest.h>

#include "counting_allocator.h"
#include "groot2_client.h"

using canopy_test::mainTree;
using namespace groot2_test;

namespace {
class Groot2OutOfMemory : public Groot2Fixture {};
}  // namespace

// The bad_alloc escaped the server thread: std::terminate.
TEST_F(Groot2OutOfMemory, ARequestTheServerCannotAllocateForIsAnsweredWithAnError) {
  load(mainTree(R"(<Sequence><SyncAction name="a"/></Sequence>)"));
  ASSERT_FALSE(ok('T').empty());  // the server's buffers have their room
  Parts reply;
  {
    canopy_test::OtherThreadsOutOfMemory no_memory;
    reply = client->request('T');
    EXPECT_GT(canopy_test::OtherThreadsOutOfMemory::failures(), 0u);
  }
  EXPECT_EQ(reply, (Parts{"error", "out of memory"}));
  // With memory again, the next requests are answered as before.
  const Parts tree_xml = ok('T');
  ASSERT_EQ(tree_xml.size(), 1u);
  EXPECT_NE(tree_xml[0].find("SyncAction"), std::string::npos);
  EXPECT_EQ(ok('S').size(), 1u);
}
