// How long a lift-off follows the stator: one number that control (which
// fades the following out over it, mvip::control::LockApproach) and the mode
// manager (whose LEVITATE goal waits for the fade to end) must agree on.
// Derivation: docs/algorithms/control.md, "Lift-off from a moving stator".
#pragma once

namespace mvip::core {

// Released following a moving stator (weight 1), the floater's following fades
// to 0 over this time (a raised cosine). At the paper's worst case (0.1 g,
// 3 Hz: 2.76 mm, 52 mm/s) a 3 s fade adds ~0.1 mm to the 2.99 mm the free
// floater then swings relative to the stator (2 s: 0.4 mm; an abrupt release
// 11 mm), well inside the 4 mm near-stroke guard.
inline constexpr double kLiftOffFollowFadeS = 3.0;

}  // namespace mvip::core
