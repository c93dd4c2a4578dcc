// The bracket bookkeeping of a manually exposed camera (capture/bracket_slots.h), driven as a camera with several
// requests in flight drives it: requests complete in an order of the camera's choosing, with or without the exposure
// the sensor reports.
#include "capture/src/bracket_slots.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

constexpr double kShort = 0.0025, kLong = 0.02;  // a 3-stop bracket

// A frame whose bytes say which request took it.
camera::RawFrame frameOf(std::uint64_t request) {
    camera::RawFrame frame;
    frame.bytes = {static_cast<std::uint8_t>(request)};
    return frame;
}

TEST(BracketSlots, QueuedRequestsCycleThroughTheBracket) {
    capture::BracketSlots bracket({kShort, kLong});
    EXPECT_EQ(bracket.queue(1), kShort);
    EXPECT_EQ(bracket.queue(2), kLong);
    EXPECT_EQ(bracket.queue(3), kShort);
    EXPECT_EQ(bracket.queue(4), kLong);
}

TEST(BracketSlots, AFrameWithoutAReportedExposureTakesItsOwnRequestsExposure) {
    // Four buffers, all queued before the first completes (as at start): what the last queued request asked for
    // (kLong) is not what the first one did.
    capture::BracketSlots bracket({kShort, kLong});
    for (std::uint64_t request = 1; request <= 4; ++request) bracket.queue(request);

    // The camera finishes them out of order, and each is requeued at once.
    const std::uint64_t completions[] = {3, 1, 2, 4};
    for (const std::uint64_t request : completions) {
        const std::optional<std::size_t> slot = bracket.complete(request, frameOf(request), std::nullopt);
        const std::size_t asked = request % 2 == 1 ? 0 : 1;  // odd requests asked for the short exposure
        ASSERT_TRUE(slot) << "request " << request << " was dropped";
        EXPECT_EQ(*slot, asked) << "request " << request << " filed under the other exposure";
        bracket.queue(request);
    }
    ASSERT_TRUE(bracket.full());
    const std::vector<camera::RawFrame> frames = bracket.take();
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].exposureSeconds, kShort);
    EXPECT_EQ(frames[1].exposureSeconds, kLong);
    // The newest frame of each slot: request 1 finished after 3, request 4 after 2.
    EXPECT_EQ(frames[0].bytes[0], 1);
    EXPECT_EQ(frames[1].bytes[0], 4);
    EXPECT_FALSE(bracket.full()) << "take() left frames behind";

    // Requeued in the order they completed (3, 1, 2, 4), they asked for the bracket in turn again; request 1 now
    // holds the long exposure.
    EXPECT_EQ(bracket.complete(1, frameOf(1), std::nullopt), std::optional<std::size_t>(1));
    EXPECT_EQ(bracket.complete(2, frameOf(2), std::nullopt), std::optional<std::size_t>(0));
}

TEST(BracketSlots, AReportedExposureDecidesTheSlotAndIsKept) {
    capture::BracketSlots bracket({kShort, kLong});
    bracket.queue(1);
    bracket.queue(2);
    // Request 2 asked for the long exposure, but the sensor had not applied it yet.
    EXPECT_EQ(bracket.complete(2, frameOf(2), kShort * 1.1), std::optional<std::size_t>(0));
    // Between the two (a factor of 2.8 from each): the sensor still settling, dropped.
    EXPECT_EQ(bracket.complete(1, frameOf(1), 0.007), std::nullopt);
    EXPECT_FALSE(bracket.full());
    bracket.queue(3);
    EXPECT_EQ(bracket.complete(3, frameOf(3), kLong / 1.2), std::optional<std::size_t>(1));
    ASSERT_TRUE(bracket.full());
    const std::vector<camera::RawFrame> frames = bracket.take();
    EXPECT_DOUBLE_EQ(frames[0].exposureSeconds, kShort * 1.1);
    EXPECT_DOUBLE_EQ(frames[1].exposureSeconds, kLong / 1.2);
}

TEST(BracketSlots, ARequestNeverQueuedOrCompletedTwiceIsDropped) {
    capture::BracketSlots bracket({kShort, kLong});
    EXPECT_EQ(bracket.complete(7, frameOf(7), std::nullopt), std::nullopt);
    bracket.queue(1);
    EXPECT_EQ(bracket.complete(1, frameOf(1), std::nullopt), std::optional<std::size_t>(0));
    EXPECT_EQ(bracket.complete(1, frameOf(1), std::nullopt), std::nullopt);
}

}  // namespace
}  // namespace glint
