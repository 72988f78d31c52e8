#ifndef OMPL_FRTREE_GEOMETRY_VALIDATION_
#define OMPL_FRTREE_GEOMETRY_VALIDATION_

#include <sstream>
#include <stdexcept>
#include <string>

namespace ompl_frtree
{
    /** \brief The one wording of every parameter check of the modules' validate() functions and constructors:
        throws std::invalid_argument "<what> <rule> (got <value>)" unless \e ok. \e what names the field with its
        owner, e.g. "DecompositionParams::halfWidth"; \e value is printed as a stream prints it (0.1, 3, inf). */
    template <typename T>
    void require(bool ok, const std::string &what, const std::string &rule, const T &value)
    {
        if (ok)
            return;
        std::ostringstream s;
        s << what << " " << rule << " (got " << value << ")";
        throw std::invalid_argument(s.str());
    }

    /** \brief require() that \e value is finite and > 0: "<what> must be positive and finite (got <value>)". */
    void requirePositive(double value, const std::string &what);

    /** \brief require() that \e value is finite and >= 0: "<what> must be finite and >= 0 (got <value>)". */
    void requireNonNegative(double value, const std::string &what);
}  // namespace ompl_frtree

#endif
