// Start headings at and beyond the ends of OMPL's SO(2) range [-pi, pi), and the shipped scenario they are driven
// in: forest_sparse reversed (start at its goal end, goal at its start end), so that a heading of pi faces the goal,
// as a robot facing back along x does. Shared by the FRTree, navigate and benchmark tests (issue 19).
#ifndef OMPL_FRTREE_TESTS_SUPPORT_YAW_CASES_
#define OMPL_FRTREE_TESTS_SUPPORT_YAW_CASES_

#include <cmath>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief +-pi (what math.pi and quaternion-to-yaw conversions give), just inside both ends, and headings
            one or more turns outside the range. */
        inline std::vector<double> awkwardYaws()
        {
            return {M_PI, -M_PI, M_PI - 1e-15, -M_PI + 1e-15, 2.0 * M_PI, -3.0 * M_PI, 7.0};
        }

        /** \brief True iff \e yaw lies in OMPL's SO2StateSpace bounds [-pi, pi). */
        inline bool inSo2Range(double yaw)
        {
            return yaw >= -M_PI && yaw < M_PI;
        }

        /** \brief The shipped scenario the yaw cases are driven in. */
        inline std::string yawScenarioFile()
        {
            return FRTREE_SOURCE_DIR "/scenarios/forest_sparse.yaml";
        }

        /** \brief The reversed start pose (heading \e yaw) and goal in that scenario. */
        inline Pose2 yawCaseStart(double yaw)
        {
            return {14.5, 1.41, yaw};
        }
        inline Eigen::Vector2d yawCaseGoal()
        {
            return {0.5, 1.40};
        }

        /** \brief The shipped scenario's text, named \e name, with the reversed start facing \e yaw (written with
            17 digits, so it reads back as the same double) and the robot \e model. */
        inline std::string yawScenarioText(const std::string &name, double yaw, const std::string &model)
        {
            std::ifstream in(yawScenarioFile());
            std::stringstream text;
            text << in.rdbuf();
            const Pose2 start = yawCaseStart(yaw);
            std::ostringstream startLine, goalLine;
            startLine << std::setprecision(17) << "start: [" << start.x << ", " << start.y << ", " << yaw << "]";
            goalLine << "goal: [" << yawCaseGoal().x() << ", " << yawCaseGoal().y() << "]";
            std::string s = text.str();
            s = std::regex_replace(s, std::regex("\nname: [^\n]*"), "\nname: " + name);
            s = std::regex_replace(s, std::regex("\nstart: [^\n]*"), "\n" + startLine.str());
            s = std::regex_replace(s, std::regex("\ngoal: [^\n]*"), "\n" + goalLine.str());
            return std::regex_replace(s, std::regex("model: omnidirectional"), "model: " + model);
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
