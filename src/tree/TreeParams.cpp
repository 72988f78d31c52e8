#include "ompl_frtree/tree/TreeParams.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    void TreeParams::validate() const
    {
        requirePositive(backwardAngle, "TreeParams: backwardAngle");
        if (backwardAngle > M_PI)
            throw std::invalid_argument("TreeParams: backwardAngle must be at most pi, got " +
                                        std::to_string(backwardAngle));
        requireNonNegative(siblingMergeAngle, "TreeParams: siblingMergeAngle");
        if (maxGuides < 1)
            throw std::invalid_argument("TreeParams: maxGuides must be at least 1, got " + std::to_string(maxGuides));
        requirePositive(visitedSeedHalfSize, "TreeParams: visitedSeedHalfSize");
        requirePositive(deadSeedHalfSize, "TreeParams: deadSeedHalfSize");
        requireNonNegative(areaSafetyFactor, "TreeParams: areaSafetyFactor");
        requireNonNegative(passageClearance, "TreeParams: passageClearance");
        requirePositive(boundarySpacing, "TreeParams: boundarySpacing");
        requireNonNegative(beamGapShare, "TreeParams: beamGapShare");
        requireNonNegative(boundaryTolerance, "TreeParams: boundaryTolerance");
    }
}  // namespace ompl_frtree
