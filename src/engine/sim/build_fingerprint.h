// What built this forage and where it runs, read from the binary and the CPU rather than
// assumed: stored with every experiment, and compared by replay and verify
// (docs/determinism.md).
//
// By design only three of its fields can change result bits: the engine version, ODE, and
// the math library. Compiler, flags, CPU and glibc are recorded so that a difference can be
// traced, and the determinism tests prove they do not matter.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace forage {

struct FingerprintField {
  std::string name;   // "engine", "compiler", ...
  std::string value;  // "3", "GCC 12.2.0", ...
};

// This build on this machine, field by field, in a fixed order.
const std::vector<FingerprintField>& ThisBuild();

// One line: "forage 0.1.0; engine 3; ode 0.16.2 (...); math ...; compiler ...; ...".
std::string BuildFingerprint();

// Splits a stored fingerprint into fields (older stores' fingerprints parse too).
std::vector<FingerprintField> ParseFingerprint(const std::string& text);

struct FingerprintComparison {
  std::vector<std::string> differing;  // names of fields whose values differ, in order
  bool results_may_differ = false;     // the engine, ODE or math library differs
  bool same() const { return differing.empty(); }
};
FingerprintComparison CompareFingerprints(const std::string& stored, const std::string& here);

// "" when `stored` equals this build's fingerprint; otherwise a note for replay and verify
// that names what differs and what that means, with both fingerprints.
std::string FingerprintNote(const std::string& stored);

}  // namespace forage
