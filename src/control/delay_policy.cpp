#include "control/delay_policy.h"

#include <algorithm>
#include <stdexcept>

namespace tandem::control {
namespace {

bool PlansWithMessages(Information information) {
  switch (information) {
    case Information::kPredicted:
    case Information::kWorstCase:
    case Information::kLatest:
    case Information::kSameStep: return true;
    case Information::kNewestBeacon:
    case Information::kPlexeIdeal: return false;
  }
  return false;
}

}  // namespace

DelayPolicy::DelayPolicy(Information information, int horizon_steps, int worst_case_age_steps)
    : information_(information), horizon_steps_(horizon_steps), worst_case_age_steps_(worst_case_age_steps) {
  if (!PlansWithMessages(information)) {
    throw std::invalid_argument("delay policy: expected the information of a DMPC method, got a CACC's");
  }
  if (horizon_steps < 1) throw std::invalid_argument("delay policy horizon: expected >= 1 step");
}

InformationUsed DelayPolicy::Choose(int k, const Mailbox& mailbox, const DelayPrediction* prediction) {
  const auto h = static_cast<std::size_t>(horizon_steps_);
  const int newest = mailbox.Newest().sent_step;
  InformationUsed used;
  used.newest_age = k - newest;
  switch (information_) {
    case Information::kSameStep:
      // The predecessor's message of this very step, over an ideal link.
      used.message = &mailbox.Newest();
      used.ages.assign(h, 0);
      break;
    case Information::kWorstCase: {
      // As through a constant-delay buffer: the newest information sent the
      // worst case ago.
      const int wanted = k - worst_case_age_steps_;
      used.message = &mailbox.NewestSentBy(std::min(newest, wanted));
      used.prediction_failed = newest < wanted;
      used.ages.assign(h, std::max(worst_case_age_steps_, k - used.message->sent_step));
      break;
    }
    case Information::kLatest: {
      // The newest delivered message at its true age a; for step k + l the
      // worst case that needs no prediction, min(a + l, tau_wc): what using
      // fresh packets is worth without R-PNC's forecast (docs/method.md 2.6).
      used.message = &mailbox.Newest();
      const int age = k - newest;
      used.prediction_failed = age > worst_case_age_steps_;
      for (std::size_t l = 0; l < h; ++l) {
        used.ages.push_back(l == 0 ? age : std::min(age + static_cast<int>(l), worst_case_age_steps_));
      }
      break;
    }
    case Information::kPredicted:
      used.message = &mailbox.Newest();
      used.ages.assign(h, k - newest);
      if (prediction) {
        const auto& ages = prediction->age_steps;
        for (std::size_t l = 1; l < h && l < ages.size(); ++l) used.ages[l] = ages[l];
      }
      break;
    case Information::kNewestBeacon:
    case Information::kPlexeIdeal: throw std::logic_error("delay policy: a CACC's information");  // refused above
  }
  used.ages[0] = k - used.message->sent_step;
  if (information_ == Information::kPredicted) {
    // A realised age above the one it planned with last step: the plan it
    // made then counted on information that has not come.
    used.prediction_failed = counted_age_ && used.ages[0] > *counted_age_;
    counted_age_ = h > 1 ? std::optional<int>(used.ages[1]) : std::nullopt;
  }
  return used;
}

int DelayPolicy::OutgoingDelay(Commitment commitment, CodesignCommitment codesign, const DelayPrediction* outgoing,
                               int tau_bar_steps) {
  const int reliable = outgoing && outgoing->tau_steps ? *outgoing->tau_steps : tau_bar_steps;
  switch (commitment) {
    case Commitment::kNone: return 0;
    case Commitment::kReliable: return reliable;
    case Commitment::kCodesign: break;
  }
  switch (codesign) {
    case CodesignCommitment::kNone: return 0;
    case CodesignCommitment::kReliable: return reliable;
    case CodesignCommitment::kLikely:
      // Never longer than the reliable one; a pinned or forced packet's
      // delay is certain, and is its own likely delay.
      return outgoing && outgoing->likely_tau_steps ? std::min(*outgoing->likely_tau_steps, reliable) : reliable;
  }
  return reliable;
}

}  // namespace tandem::control
