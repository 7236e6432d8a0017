// The navigation part of a study's risk analysis (endurance/README.md §11): the mission the
// study names flown once on the truth by the full closed loop, its true track recorded at
// every controller tick, and the worlds replayed over it (endurance/navigation_risk.h).
#pragma once

#include "endurance/navigation_risk.h"

namespace simauv {

/// Reads u.mission and its vehicle (the mission's controller overrides applied), flies it with
/// `navigation_solution: truth` (the mission's sensors, aids and recovery point kept for the
/// replay), and runs the worlds on `threads` threads (0: all cores).
/// A flight that fails is in the result (flight_ok false, no scenarios).
/// @throws InputError for bad input files
endurance::NavigationRisk RunStudyNavigation(const endurance::NavigationUncertainty& u, int threads = 0);

}  // namespace simauv
