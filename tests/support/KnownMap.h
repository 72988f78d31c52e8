// The known map of the baselines' checker tests (WorldValidityChecker, FootprintMotionValidator): one box and a thin
// post, with the SE(2) space information that checks states and motions in it.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_KNOWN_MAP_
#define OMPL_FRTREE_TESTS_SUPPORT_KNOWN_MAP_

#include <gtest/gtest.h>

#include <memory>
#include <utility>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/baselines/FootprintMotionValidator.h"
#include "ompl_frtree/baselines/WorldValidityChecker.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    namespace testing
    {
        namespace ob = ompl::base;

        /** \brief A 6 m x 4 m world with one box obstacle x in [3, 4], y in [1, 3] and a thin post at (1, 2), radius
           0.01, with a WorldValidityChecker and a FootprintMotionValidator (5 mm) for a 0.6 m x 0.4 m box robot. */
        struct KnownMap
        {
            KnownMap()
            {
                World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
                w.addObstacle(BoxObstacle{{3.5, 2.0}, {1.0, 2.0}, 0.0});
                w.addObstacle(CircleObstacle{{1.0, 2.0}, 0.01});
                world = std::make_shared<const World>(w);
                si = std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(world->bounds()));
                checker = std::make_shared<WorldValidityChecker>(si, world, Footprint::box(0.6, 0.4));
                si->setStateValidityChecker(checker);
                si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, Footprint::box(0.6, 0.4), 0.005));
                si->setup();
            }

            bool valid(const Pose2 &p) const
            {
                ob::State *s = si->allocState();
                poseToState(p, s);
                const bool v = si->isValid(s);
                si->freeState(s);
                return v;
            }

            bool motion(const Pose2 &a, const Pose2 &b, double *lastT = nullptr) const
            {
                ob::State *s1 = si->allocState(), *s2 = si->allocState(), *last = si->allocState();
                poseToState(a, s1);
                poseToState(b, s2);
                std::pair<ob::State *, double> lv(last, -1.0);
                const bool ok = si->getMotionValidator()->checkMotion(s1, s2, lv);
                if (!ok && lastT != nullptr)
                {
                    *lastT = lv.second;
                    EXPECT_TRUE(si->isValid(last)) << "the last valid state of a rejected motion must be valid";
                }
                si->freeState(s1);
                si->freeState(s2);
                si->freeState(last);
                return ok;
            }

            std::shared_ptr<const World> world;
            ob::SpaceInformationPtr si;
            std::shared_ptr<WorldValidityChecker> checker;
        };
    }  // namespace testing
}  // namespace ompl_frtree

#endif
