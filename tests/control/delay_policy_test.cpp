// What each DMPC method plans with (docs/method.md 2.6), from one mailbox.
#include "control/delay_policy.h"

#include <gtest/gtest.h>

namespace tandem::control {
namespace {

Message Sent(int step) { return {step, 0.0, 25.0, {0, 0, 0, 0, 0}, {0, 1, 1, 1, 1}, std::nullopt}; }

// A follower at k = 20 that holds messages sent at 14 and 18.
Mailbox Holding() {
  Mailbox mailbox(CommonInitialKnowledge(0.0, 25.0, 5, 0.3));
  mailbox.Receive(Sent(14));
  mailbox.Receive(Sent(18));
  return mailbox;
}

TEST(DelayPolicy, LatestUsesTheNewestAtItsTrueAgeAndTheWorstCaseAfter) {
  DelayPolicy latest(SpecOf(Method::kLatest).information, 5, 4);
  const InformationUsed used = latest.Choose(20, Holding(), nullptr);
  EXPECT_EQ(used.message->sent_step, 18);
  EXPECT_EQ(used.ages, (std::vector<int>{2, 3, 4, 4, 4}));
  EXPECT_FALSE(used.prediction_failed);
  EXPECT_FALSE(SpecOf(Method::kLatest).runs_stage2);
  EXPECT_EQ(DelayPolicy::OutgoingDelay(SpecOf(Method::kLatest).commitment, CodesignCommitment::kLikely, nullptr, 4), 0);
}

TEST(DelayPolicy, LatestCountsAnAgeBeyondTheWorstCase) {
  DelayPolicy latest(SpecOf(Method::kLatest).information, 5, 4);
  const InformationUsed used = latest.Choose(25, Holding(), nullptr);
  EXPECT_EQ(used.ages, (std::vector<int>{7, 4, 4, 4, 4}));
  EXPECT_TRUE(used.prediction_failed);
}

TEST(DelayPolicy, WorstCaseUsesTheNewestDeliveredOneAsOldAsTheWorstCase) {
  DelayPolicy worst(SpecOf(Method::kWorstCase).information, 5, 4);
  const InformationUsed used = worst.Choose(20, Holding(), nullptr);
  EXPECT_EQ(used.message->sent_step, 14) << "sent at 16 was never delivered: the newest older one";
  EXPECT_EQ(used.ages, (std::vector<int>{6, 6, 6, 6, 6}));
}

TEST(DelayPolicy, PredictedUsesTheNewestAndThePublishedAges) {
  DelayPolicy predicted(SpecOf(Method::kPredicted).information, 5, 4);
  DelayPrediction prediction{2, {2, 1, 2, 3, 1}, std::nullopt};
  const InformationUsed used = predicted.Choose(20, Holding(), &prediction);
  EXPECT_EQ(used.message->sent_step, 18);
  EXPECT_EQ(used.ages, (std::vector<int>{2, 1, 2, 3, 1}));
  EXPECT_EQ(
      DelayPolicy::OutgoingDelay(SpecOf(Method::kPredicted).commitment, CodesignCommitment::kLikely, &prediction, 4),
      2);
}

TEST(DelayPolicy, RejectsTheCaccMethods) {
  EXPECT_THROW(DelayPolicy(SpecOf(Method::kCacc).information, 5, 4), std::invalid_argument);
}

// A mailbox that lets go of what no question from a step on can need gives
// every such question the same answer as one that kept everything, also for
// a message that arrives late, after newer ones.
TEST(Mailbox, ForgettingKeepsEveryAnswerFromItsStepOn) {
  Mailbox kept(CommonInitialKnowledge(0.0, 25.0, 5, 0.3));
  Mailbox pruned(CommonInitialKnowledge(0.0, 25.0, 5, 0.3));
  auto message = [](int sent) { return Message{sent, 10.0 * sent, 25.0, {0.1 * sent}, {0.0}, std::nullopt}; };
  int checked = 0;
  for (int k = 0; k < 60; ++k) {
    // Messages sent at k - 2 arrive, and every fifth one late, at k + 3.
    if (k >= 2 && (k - 2) % 5 != 0) {
      kept.Receive(message(k - 2));
      pruned.Receive(message(k - 2));
    }
    if (k >= 5 && (k - 5) % 5 == 0) {
      kept.Receive(message(k - 5));
      pruned.Receive(message(k - 5));
    }
    pruned.ForgetBefore(k + 1 - 4);
    for (int step = k + 1 - 4; step <= k + 1; ++step) {
      EXPECT_EQ(pruned.NewestSentBy(step).sent_step, kept.NewestSentBy(step).sent_step) << k << " " << step;
      ++checked;
    }
    EXPECT_EQ(pruned.Newest().sent_step, kept.Newest().sent_step);
  }
  EXPECT_EQ(checked, 300);
  EXPECT_GE(kept.NewestSentBy(100).sent_step, 50);
}

}  // namespace
}  // namespace tandem::control
