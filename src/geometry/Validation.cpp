#include "ompl_frtree/geometry/Validation.h"

#include <cmath>

namespace ompl_frtree
{
    void requirePositive(double value, const std::string &what)
    {
        require(value > 0.0 && std::isfinite(value), what, "must be positive and finite", value);
    }

    void requireNonNegative(double value, const std::string &what)
    {
        require(value >= 0.0 && std::isfinite(value), what, "must be finite and >= 0", value);
    }
}  // namespace ompl_frtree
