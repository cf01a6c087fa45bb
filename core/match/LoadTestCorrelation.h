#pragma once
//! \file LoadTestCorrelation.h
//! The correlation scheme of Ch. III.1 applied to a matched blow: R_d from a field load test at the
//! blow's maximum dynamic top displacement, with the bounds of (3.4).

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"
#include "statics/CorrelationResult.h"
#include "statics/LoadTestCurve.h"

namespace dm {

//! R_d and (3.4) for one blow. max d_A is the largest measured top displacement after impact (the
//! integrated velocity, relative to impact); L and EA are those of the pile below the gauges (EA of the
//! top segment); R_o is the solution's capacity; q_1 is the quake of the shallowest element carrying
//! shear (the thesis's q_1, element 1 of its model being the first resistance). Throws
//! std::invalid_argument when the load test is invalid or the solution has no shear.
CorrelationResult correlateWithLoadTest(const MatchReport& report, const BlowSignals& blow,
                                        const LoadTestCurve& loadTest);

//! max d_A of a blow: the largest top displacement at t >= 0 relative to the displacement at impact.
double maxDynamicTopDisplacement(const BlowSignals& blow);

}  // namespace dm
