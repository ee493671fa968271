// A plan made ready for a synchronized start in AMASE: every vehicle of the
// start holds (loiters) at its entry long enough to be circling steadily
// when AMASE's command releases it, the critical vehicle included, so that
// all of them come back over their entries half a loiter circle after one
// common release (docs/uxas.md, "Synchronized starts in AMASE").
#pragma once

#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::flight {

// The hold a vehicle needs before a synchronized start, s: 1.5 loiter
// circles to settle on the circle, then half a circle from the release to
// the pass back over the point: 4 pi R / v at the nominal speed v and the
// turn radius R (nominal speed, max bank), the loiter spaplan writes.
double sync_hold_needed(const mission::Vehicle& v);

struct SyncHoldResult {
  schedule::Plan plan;
  // Per synchronized instant that had to move: "529.3 s -> 606.7 s (+77.4 s: vehicle 500 held 0.0 s)".
  std::vector<std::string> moved;
};

// Delays each synchronized start of `plan` (render::sync_instants, in time
// order) by the largest shortfall of its vehicles' holds against
// sync_hold_needed, and with it every objective that starts from that
// instant on, on every vehicle (each waits the delay at the entry of its
// first such objective), so the timing among them is kept; what the spec
// relates across the instant (a window, a bounded `~`) may break, which
// the caller's verification finds. The result is no longer optimal (status feasible,
// method "<method>+sync-holds"), with its cost recomputed; the caller
// verifies it.
SyncHoldResult with_sync_holds(const schedule::Problem& p, const schedule::Plan& plan);

}  // namespace spaplan::flight
