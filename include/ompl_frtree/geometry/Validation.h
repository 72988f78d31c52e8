#ifndef OMPL_FRTREE_GEOMETRY_VALIDATION_
#define OMPL_FRTREE_GEOMETRY_VALIDATION_

#include <string>

namespace ompl_frtree
{
    /** \brief The parameter checks of the modules' validate() functions, with one wording for each: throws
        std::invalid_argument "<what> must be positive and finite (got <value>)" unless \e value is finite and > 0.
        \e what names the field with its owner, e.g. "DecompositionParams::halfWidth". */
    void requirePositive(double value, const std::string &what);

    /** \brief Throws std::invalid_argument "<what> must be finite and >= 0 (got <value>)" unless \e value is
        finite and >= 0. */
    void requireNonNegative(double value, const std::string &what);
}  // namespace ompl_frtree

#endif
