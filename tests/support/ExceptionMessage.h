// The message of the exception a call throws, for the tests of exact error messages.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_EXCEPTION_MESSAGE_
#define OMPL_FRTREE_TESTS_SUPPORT_EXCEPTION_MESSAGE_

#include <exception>
#include <functional>
#include <string>

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief What \e f throws (std::exception::what()), or "no exception". */
        inline std::string messageOf(const std::function<void()> &f)
        {
            try
            {
                f();
            }
            catch (const std::exception &e)
            {
                return e.what();
            }
            return "no exception";
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
