#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::control {

// The control methods Tandem runs side by side (docs/method.md 2.6): the
// paper's DMPC with R-PNC's predicted delays, its worst-case-delay
// baseline, a zero-delay bound, the newest delivered message without
// prediction (latest), and the linear CACCs that Plexe ships as
// familiar references: the PATH CACC and Ploeg's, each over the scenario's
// network or over Plexe's ideal one, and the PATH CACC with same-step
// (acausal) information; and Tandem's own extension of the paper's method,
// codesign (docs/method.md 2.6a).
//
// A method is one row of the table in method.cpp (MethodSpec). Code that
// asks a question about a method reads its row, or switches over one of the
// enums below without `default:`, so that a new value is a compile error
// wherever it must be handled (docs/architecture.md "How to add a method").
enum class Method {
  kPredicted,
  kWorstCase,
  kZeroDelay,
  kLatest,
  kCacc,
  kCaccIdeal,
  kCaccOracle,
  kPloeg,
  kPloegIdeal,
  kCodesign,
};

// The controller a follower runs.
enum class Controller {
  kDmpc,      // the two-stage robust DMPC (docs/method.md 2)
  kPathCacc,  // the PATH CACC, constant gap
  kPloeg,     // Ploeg's CACC, time headway
};

// What a follower knows of its predecessor when it decides, and how it
// counts on it (docs/method.md 2.6).
enum class Information {
  kPredicted,     // the newest delivered message, with R-PNC's predicted ages
  kWorstCase,     // the newest message at least tau_bar old, as through a constant-delay buffer
  kLatest,        // the newest delivered message at its true age, then min(a + l, tau_wc)
  kSameStep,      // the predecessor's message of this very step (a bound, acausal)
  kNewestBeacon,  // a CACC's newest delivered beacon
  kPlexeIdeal,    // Plexe's ideal network: the speed of now, the acceleration of the last step
};

// The network a method's messages cross (sim/net builds it).
enum class NetworkKind {
  kCell,                 // the scenario's R-PNC cell
  kCellAndSameStepLink,  // the cell runs and is recorded, but the follower is handed the same-step message
  kIdeal,                // Plexe's ideal network: every beacon at the end of its step, never lost
  kSameStepLink,         // nothing but the same-step link
};

// What a vehicle commits to with zero boxes in stage 2, the steps
// l <= tau_out of docs/method.md 2.5 (its commitment, docs/method.md 2.6).
enum class Commitment {
  kNone,      // tau_out = 0
  kReliable,  // the paper's: R-PNC's phi-reliable tau_k, tau_bar if none
  kCodesign,  // Tandem's extension: as control.codesign.commitment says (docs/method.md 2.6a)
};

struct MethodSpec {
  Method method;
  std::string_view name;         // as on the command line and in every output
  std::string_view description;  // the information in a few words, for tables
  Controller controller;
  Information information;
  bool runs_stage2;  // the DMPC's stage 2 (docs/method.md 2.5); false for the CACCs
  NetworkKind network;
  Commitment commitment;
};

// The row of `method`.
const MethodSpec& SpecOf(Method method);
// Every row, in the order of AllMethods().
const std::vector<MethodSpec>& MethodTable();

std::string MethodName(Method method);
std::optional<Method> ParseMethod(const std::string& name);
std::vector<Method> AllMethods();
std::vector<std::string> MethodNames();
bool IsDmpc(Method method);
// Whether the method's messages cross the scenario's R-PNC cell.
bool UsesCell(Method method);
// What information the method's controllers have, in a few words.
std::string MethodInformation(Method method);
// Whether a follower must wait for its predecessor's decision of the same
// step, so that the vehicles of a step decide in turn.
bool DecidesInTurn(Information information);
// Whether a follower reads its predecessor's and leader's speed of now
// rather than the one their beacon carried: Plexe's ideal network, as its
// CC model's auto-feeding reads the other vehicles (docs/method.md 2.6).
bool ReadsSpeedOfNow(Information information);
// Whether a vehicle's promise must nest the one it made last step: wherever
// a follower may still hold an old promise (docs/method.md 2.6).
bool NestsPromises(Information information);

}  // namespace tandem::control
