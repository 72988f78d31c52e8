#include "ompl_frtree/geometry/Validation.h"

#include <cmath>
#include <stdexcept>

namespace ompl_frtree
{
    void requirePositive(double value, const std::string &what)
    {
        if (!(value > 0.0) || !std::isfinite(value))
            throw std::invalid_argument(what + " must be positive and finite (got " + std::to_string(value) + ")");
    }

    void requireNonNegative(double value, const std::string &what)
    {
        if (!(value >= 0.0) || !std::isfinite(value))
            throw std::invalid_argument(what + " must be finite and >= 0 (got " + std::to_string(value) + ")");
    }
}  // namespace ompl_frtree
