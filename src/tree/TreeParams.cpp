#include "ompl_frtree/tree/TreeParams.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_frtree
{
    namespace
    {
        void requireNonNegative(double value, const char *field)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw std::invalid_argument(std::string("TreeParams: ") + field +
                                            " must be finite and non-negative, got " + std::to_string(value));
        }

        void requirePositive(double value, const char *field)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw std::invalid_argument(std::string("TreeParams: ") + field + " must be finite and positive, got " +
                                            std::to_string(value));
        }
    }  // namespace

    void TreeParams::validate() const
    {
        requirePositive(backwardAngle, "backwardAngle");
        if (backwardAngle > M_PI)
            throw std::invalid_argument("TreeParams: backwardAngle must be at most pi, got " +
                                        std::to_string(backwardAngle));
        requireNonNegative(siblingMergeAngle, "siblingMergeAngle");
        requirePositive(visitedSeedHalfSize, "visitedSeedHalfSize");
        requirePositive(deadSeedHalfSize, "deadSeedHalfSize");
        requireNonNegative(areaSafetyFactor, "areaSafetyFactor");
        requireNonNegative(passageClearance, "passageClearance");
        requirePositive(boundarySpacing, "boundarySpacing");
        requireNonNegative(boundaryTolerance, "boundaryTolerance");
    }
}  // namespace ompl_frtree
