#pragma once

#include <optional>
#include <vector>

#include "control/mailbox.h"
#include "control/method.h"
#include "core/message.h"

namespace tandem::control {

// How codesign sizes its commitment (docs/method.md 2.6a): the steps it
// promises with zero boxes.
enum class CodesignCommitment {
  kLikely,    // the likely delay of its packet, R-PNC's likely_tau_steps
  kReliable,  // the phi-reliable delay, as the paper's predicted (an ablation)
  kNone,      // none: tau_out = 0, as latest (an ablation)
};

// What a follower plans with at step k: one message from its mailbox and
// the information ages at k + l, l = 0..H-1, that it may count on (the
// sparsity of its feedback follows them, docs/method.md 2.4).
struct InformationUsed {
  const Message* message{nullptr};  // points into the mailbox
  std::vector<int> ages;            // ages[0] = k - message->sent_step
  // It holds older information than the method counts on at k: for
  // predicted, an age above the one it planned with at k - 1; for
  // worst-case, nothing delivered as new as the worst case (docs/method.md 2.5a).
  bool prediction_failed{false};
  int newest_age{};  // k minus the sending step of the newest message held
};

// How one method turns a follower's mailbox and the network's prediction
// for its incoming flow into the message and ages it plans with, and what it
// counts on for its own outgoing message (docs/method.md 2.6). One policy per
// follower: predicted remembers what it counted on for the next step.
class DelayPolicy {
 public:
  // worst_case_age_steps: the flow's worst case, tau_bar for a scheduled
  // flow and the fixed delay for a pinned one.
  // Throws std::invalid_argument for a CACC's information.
  DelayPolicy(Information information, int horizon_steps, int worst_case_age_steps);

  // `prediction`: what the network published at k for the incoming flow,
  // or nullptr where there is none.
  InformationUsed Choose(int k, const Mailbox& mailbox, const DelayPrediction* prediction);

  // tau_out: the steps l <= tau_out of its own message that stage 2
  // commits with zero boxes (docs/method.md 2.5, 2.6a): R-PNC's tau_k, or
  // tau_bar where the packet has no predicted arrival, for the paper's
  // commitment; 0 for none; codesign's as `codesign` says.
  static int OutgoingDelay(Commitment commitment, CodesignCommitment codesign, const DelayPrediction* outgoing,
                           int tau_bar_steps);

 private:
  Information information_;
  int horizon_steps_;
  int worst_case_age_steps_;
  std::optional<int> counted_age_;  // d_{k|k-1}: what it counted on for this step
};

}  // namespace tandem::control
